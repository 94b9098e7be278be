name: key_grammar
parameters:
  - key: block..mass_kg
    values: [0.1, 0.2]
