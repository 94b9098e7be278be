name: first
---
block: {mass_kg: -5}
