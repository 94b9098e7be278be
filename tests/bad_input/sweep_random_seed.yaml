parameters:
  - random: {count: 2, seed: -1, keys: [{key: block.mass_kg, low: 0.1, high: 0.2}]}
