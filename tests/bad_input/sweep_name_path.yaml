name: ../escaped_sweep
parameters:
  - key: block.mass_kg
    values: [0.1]
