name: other_sweep
set: []
parameters:
  - key: block.mass_kg
    values: [0.2]
