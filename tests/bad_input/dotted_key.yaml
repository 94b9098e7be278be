block.mass_kg: -5
