# Spatial: two robots asked to turn the block 90 degrees while sliding it
# 0.5 m along +x. The tethers here are the naive choice (the middle of the -x
# and +x faces), which cannot turn the block; `tethersim plan-attachments`
# finds no set of two that can do both either (its best set's slide along +x
# is 0.51 N short of breakaway: exit 4, nothing written), and `run` refuses
# the naive set up front. velocity trackers.
name: turn_slide_two_velocity
duration_s: 120.0
robots:
  - {name: robot1, x_m: 0.80, y_m: 0.0, heading_rad: 0.0, tracker: {type: velocity}}
  - {name: robot2, x_m: -0.80, y_m: 0.0, heading_rad: 3.141592653589793, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.15, 0.0, 0.0], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [-0.15, 0.0, 0.0], end: {type: robot, robot: robot2}}
control:
  enabled: true
  x_reference: centre
  target_yaw_rad: 1.5707963267948966
  target_dx_m: 0.5
