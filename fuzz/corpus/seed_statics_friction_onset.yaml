# Thesis Example 2: a horizontal tether from the block's lower right edge,
# its far end pulled by a force that rises slowly from 0 to 1 N over 20 s.
# The block must not slide while the pull is below mu M g (0.49 N) and must
# slide once it is above.
name: friction_onset
duration_s: 14.0
tether:
  collide_with_ground: false   # no friction along the tether: the block end feels the whole pull
tethers:
  - name: pull
    length_m: 0.3
    block_point_m: [0.15, 0.0, -0.25]
    end: {type: force, force_N: [1.0, 0.0, 0.0], ramp_s: 20.0, point_m: [0.45, 0.0, 0.0]}
