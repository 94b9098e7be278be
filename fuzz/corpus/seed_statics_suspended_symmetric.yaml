# Thesis Example 1: the block hangs from two tethers tied to fixed points,
# each 0.5 m long and 30 degrees from vertical, attached at the top corners.
# Exact heavy-chain answer at the block end: 0.5808 N (0.5664 N for massless tethers).
name: suspended_symmetric
duration_s: 6.0
block:
  z_m: 1.0                 # bottom at 1 m, top at 1.5 m
tethers:
  - name: left
    length_m: 0.5
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: fixed, point_m: [-0.4, 0.0, 1.9330127018922193]}   # 0.5 (sin 30, cos 30) from the corner
  - name: right
    length_m: 0.5
    block_point_m: [0.15, 0.0, 0.25]
    end: {type: fixed, point_m: [0.4, 0.0, 1.9330127018922193]}
