# Thesis Example 1 with unequal angles: the left tether 20 degrees from
# vertical, the right 45 degrees. The block tilts until the torques balance.
name: suspended_asymmetric
duration_s: 8.0
block:
  z_m: 1.0
tethers:
  - name: left
    length_m: 0.5
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: fixed, point_m: [-0.32101007166283433, 0.0, 1.9698463103929542]}   # corner + 0.5 (-sin 20, cos 20)
  - name: right
    length_m: 0.5
    block_point_m: [0.15, 0.0, 0.25]
    end: {type: fixed, point_m: [0.5035533905932737, 0.0, 1.8535533905932737]}     # corner + 0.5 (sin 45, cos 45)
