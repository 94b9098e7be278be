parameters:
  - key: robots.5.x_m
    values: [1]
