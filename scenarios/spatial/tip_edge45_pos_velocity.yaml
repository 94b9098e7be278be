# Spatial: tip_edge45_velocity the other way: three robots tip the block to
# +0.5 rad about its +x bottom edge, turned 45 degrees so that the edge lies
# at 45 degrees to world x, and hold it: the scene mirrored through the
# block's y-z plane (two robots on the top +x edge, one on the lower -x
# edge). velocity trackers.
name: tip_edge45_pos_velocity
duration_s: 60.0
block: {yaw_rad: 0.785398}
robots:
  - {name: robot1, x_m: 0.2976, y_m: 0.7394, heading_rad: 1.134464, tracker: {type: velocity}}
  - {name: robot2, x_m: 0.7394, y_m: 0.2976, heading_rad: 0.436333, tracker: {type: velocity}}
  - {name: robot3, x_m: -0.5656, y_m: -0.5656, heading_rad: -2.356194, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.7419, block_point_m: [0.1500, 0.1000, 0.2500], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.7419, block_point_m: [0.1500, -0.1000, 0.2500], end: {type: robot, robot: robot2}}
  - {name: tether3, length_m: 0.5527, block_point_m: [-0.1500, 0.0000, -0.2500], end: {type: robot, robot: robot3}}
control:
  enabled: true
  target_angle_rad: 0.5
