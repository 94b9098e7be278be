parameters:
  - key: block.mass_kg
    range: {start: 0.1, stop: 0.2, count: 2, scale: [log]}
