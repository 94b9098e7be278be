name: {first: a}
parameters:
  - key: block.mass_kg
    values: [0.1]
