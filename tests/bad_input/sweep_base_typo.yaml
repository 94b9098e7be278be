scenario: typo_key.yaml
parameters:
  - key: block.mass_kg
    values: [0.1]
