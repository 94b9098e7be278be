# Spatial: four robots around the block turn it a full turn (2 pi) in place
# (control.x_reference centre keeps its centre where it is). The tethers are
# attached off the block's centre lines, the +-x pair turning it one way and
# the +-y pair the other, so that the team can hold it wherever it stands; as
# the block turns, each robot drives round its attachment to keep its
# tether's bearing in the block's frame (control.reposition), so the grasp at
# the end is the one at the start. velocity trackers.
name: turn_full_four_velocity
duration_s: 200.0
robots:
  - {name: robot1, x_m: 0.8470, y_m: 0.1000, heading_rad: 0.000000, tracker: {type: velocity}}
  - {name: robot2, x_m: 0.1000, y_m: 0.8470, heading_rad: 1.570796, tracker: {type: velocity}}
  - {name: robot3, x_m: -0.8470, y_m: -0.1000, heading_rad: 3.141593, tracker: {type: velocity}}
  - {name: robot4, x_m: -0.1000, y_m: -0.8470, heading_rad: -1.570796, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.1500, 0.1000, -0.2200], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [0.1000, 0.1500, -0.2200], end: {type: robot, robot: robot2}}
  - {name: tether3, length_m: 0.6, block_point_m: [-0.1500, -0.1000, -0.2200], end: {type: robot, robot: robot3}}
  - {name: tether4, length_m: 0.6, block_point_m: [-0.1000, -0.1500, -0.2200], end: {type: robot, robot: robot4}}
control:
  enabled: true
  reposition: {enabled: true}
  x_reference: centre
  target_yaw_rad: 6.283185307179586
