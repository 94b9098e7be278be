# One vertical tether holds the block from a fixed point above the centre of
# its top face. The top sensor reads the weight of block and tether, the
# bottom sensor the weight of the block.
name: hanging
duration_s: 6.0
block:
  z_m: 0.5
tethers:
  - name: line
    length_m: 0.5
    block_point_m: [0.0, 0.0, 0.25]
    end: {type: fixed, point_m: [0.0, 0.0, 1.5]}
