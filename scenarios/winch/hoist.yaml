# A winch 0.75 m above the block's top reels it up at a constant speed: after
# the start, the drum-end sensor reads the weight of block and tether and the
# block-end sensor the block's (docs/winches.md).
name: hoist
duration_s: 4.0
block:
  z_m: 0.5
tethers:
  - name: line
    length_m: 0.75
    block_point_m: [0.0, 0.0, 0.25]
    end:
      type: winch
      point_m: [0.0, 0.0, 1.75]
      winch: {mode: speed, speed_rad_s: 5.0, reel_in_max_m: 0.4}
