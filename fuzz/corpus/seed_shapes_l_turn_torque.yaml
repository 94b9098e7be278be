# Other shapes (issue 14): an L-shaped body from a mesh (scenarios/meshes/l_block.obj,
# two convex parts, 0.3 m high, 0.1 kg; inertia from the mesh, with a product
# of inertia) turned by +45 degrees of yaw on the ground by three robots
# (control.x_reference centre keeps its centre of mass where it is). Each
# tether is tied low at a convex corner (outer corners of both legs and the
# corner between them) and leaves it counter-clockwise along the tangent of
# the turn: 90 degrees ahead of the line from the centre at the start, 45 at
# the end. Torque trackers.
name: l_turn_torque
duration_s: 120.0
block:
  shape: mesh
  mesh_file: ../meshes/l_block.obj
robots:
  - {name: robot1, x_m: 0.2551, y_m: 0.6790, heading_rad: 1.558966, tracker: {type: torque}}
  - {name: robot2, x_m: -0.7329, y_m: -0.1084, heading_rad: -2.593245, tracker: {type: torque}}
  - {name: robot3, x_m: 0.3313, y_m: -0.6332, heading_rad: -0.785398, tracker: {type: torque}}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.2471, -0.0029, -0.12], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [-0.1509, 0.2471, -0.12], end: {type: robot, robot: robot2}}
  - {name: tether3, length_m: 0.6, block_point_m: [-0.1509, -0.1509, -0.12], end: {type: robot, robot: robot3}}
control:
  enabled: true
  x_reference: centre
  target_yaw_rad: 0.7853981633974483
  # The L rests on many contact points whose share of its weight the
  # allocation cannot know; it may place the weight near the turn's centre
  # and ask too little torque. The integral makes up the rest, so it is let
  # grow over the whole turn (the default 0.3 rad stalled the turn at 0.46 rad).
  integral_window_rad: 0.8
