scenario: folder_ok
parameters:
  - key: block.mass_kg
    values: [0.1]
