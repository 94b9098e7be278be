# Spatial: three robots 120 degrees apart turn the block by +90 degrees of yaw in
# place on the ground (control.x_reference centre keeps its centre where it is).
# Each tether is attached low on the block so that its pull turns the block the
# same way for the whole turn (its line passes 135 degrees ahead of the
# attachment at the start, 45 at the end). velocity trackers.
name: turn_three_velocity
duration_s: 120.0
robots:
  - {name: robot1, x_m: 0.5470, y_m: -0.1500, heading_rad: 0.000000, tracker: {type: velocity}}
  - {name: robot2, x_m: -0.1985, y_m: 0.5634, heading_rad: 2.094395, tracker: {type: velocity}}
  - {name: robot3, x_m: -0.3887, y_m: -0.4536, heading_rad: 4.188790, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [-0.1500, -0.1500, -0.2200], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [0.1500, -0.0402, -0.2200], end: {type: robot, robot: robot2}}
  - {name: tether3, length_m: 0.6, block_point_m: [-0.0402, 0.1500, -0.2200], end: {type: robot, robot: robot3}}
control:
  enabled: true
  x_reference: centre
  target_yaw_rad: 1.5707963267948966
