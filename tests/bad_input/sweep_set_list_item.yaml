set: [[duration_s=1]]
parameters:
  - key: block.mass_kg
    values: [0.1]
