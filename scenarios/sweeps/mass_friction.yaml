# Block mass against block-ground friction for the (-0.5 rad, 0.3 m) case:
# where do two 0.16 kg robots stop being able to move the block?
name: mass_friction
scenario: ../paper/rotate_translate_05_velocity.yaml
set: ["duration_s=60"]
parameters:
  - key: block.mass_kg
    range: {start: 0.05, stop: 0.4, count: 4, scale: log}
  - key: block.ground_mu
    values: [0.2, 0.5, 0.8]
