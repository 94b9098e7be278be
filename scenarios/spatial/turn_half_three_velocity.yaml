# Spatial: three robots 120 degrees apart turn the block half a turn (pi) in
# place (control.x_reference centre keeps its centre where it is), with the
# grasp of turn_three_velocity. Kept where they started, the robots run out of
# geometry short of the target (the run stalled at 2.28 rad, and the hold at
# the target is refused up front); with control.reposition each drives round
# its attachment to keep its tether's bearing in the block's frame, and the
# block turns no faster than they follow. velocity trackers.
name: turn_half_three_velocity
duration_s: 60.0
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
  reposition: {enabled: true}
  x_reference: centre
  target_yaw_rad: 3.141592653589793
