# Planning: turn the block by 45 degrees of yaw in place with two robots.
# The tethers here are the naive choice, evenly spaced: the middle of the -x and
# +x faces, each robot straight out. Both lines pass through the block's
# vertical axis, so they cannot turn it: `tethersim analyze` refuses the task.
# `tethersim plan-attachments scenarios/plan/turn_two_velocity.yaml --out FILE`
# proposes attachments and robot starts that can, and writes them to FILE.
name: turn_two_velocity
duration_s: 90.0
robots:
  - {name: robot1, x_m: 0.80, y_m: 0.0, heading_rad: 0.0, tracker: {type: velocity}}
  - {name: robot2, x_m: -0.80, y_m: 0.0, heading_rad: 3.141592653589793, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.15, 0.0, 0.0], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [-0.15, 0.0, 0.0], end: {type: robot, robot: robot2}}
control:
  enabled: true
  x_reference: centre
  target_yaw_rad: 0.7853981633974483
