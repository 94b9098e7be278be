set: ["block.mass_kg=-1"]
parameters:
  - key: block.ground_mu
    values: [0.5]
