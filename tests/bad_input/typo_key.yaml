block:
  mass_kgg: 1
