parameters:
  - key: block.mass_kg
    values: [0.1, -1]
