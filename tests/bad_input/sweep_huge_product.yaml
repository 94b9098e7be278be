parameters:
  - key: block.mass_kg
    range: {start: 0.1, stop: 0.2, count: 100000}
  - key: block.ground_mu
    range: {start: 0.1, stop: 0.9, count: 100000}
