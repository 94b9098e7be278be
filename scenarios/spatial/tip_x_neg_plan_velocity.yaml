# Spatial, planned: three robots tip the block to -0.4 rad onto its -x
# bottom edge (control.tilt_axis x) and hold it. The tethers and robots here
# are the naive set (the middle of the -x and +x faces, robots straight out),
# which `tethersim plan-attachments` replaces: plan.robots 3 places three
# robots, scoring the tilt leg at three poses along the way as well as the
# start and the hold (a leg about a y edge starts the block with
# block.angle_y_rad). The spatial test plans it and runs the plan.
# velocity trackers.
name: tip_x_neg_plan_velocity
duration_s: 60.0
robots:
  - {name: robot1, x_m: 0.80, y_m: 0.0, heading_rad: 0.0, tracker: {type: velocity}}
  - {name: robot2, x_m: -0.80, y_m: 0.0, heading_rad: 3.141592653589793, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.15, 0.0, 0.0], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [-0.15, 0.0, 0.0], end: {type: robot, robot: robot2}}
control:
  enabled: true
  tilt_axis: x
  target_angle_rad: -0.4
plan: {robots: 3}
