name: view_sweep
set: ["duration_s=0.04", "output.rate_hz=50"]
parameters:
  - key: block.mass_kg
    values: [0.1]
