name: ok_sweep
set: ["duration_s=0.01"]
parameters:
  - key: block.mass_kg
    values: [0.1]
