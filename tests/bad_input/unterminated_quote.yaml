name: "unterminated
block: {mass_kg: -5}
