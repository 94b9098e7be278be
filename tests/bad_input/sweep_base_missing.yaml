scenario: no_such_scenario.yaml
parameters:
  - key: block.mass_kg
    values: [0.1]
