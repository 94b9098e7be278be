name: a
name: b
parameters:
  - key: block.mass_kg
    values: [0.1]
