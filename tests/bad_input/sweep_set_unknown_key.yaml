set: ["duration_s=0.01", "block.mass_kgg=1"]
parameters:
  - key: block.ground_mu
    values: [0.5]
