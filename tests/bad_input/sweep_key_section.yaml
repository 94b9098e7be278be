parameters:
  - key: block
    values: [1]
