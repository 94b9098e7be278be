# Spatial: four robots slide a 0.4 kg block 0.5 m along the diagonal (+x, +y).
# The robots' wheels grip at mu 0.6: each can pull at most 0.9 x 0.6 x 0.16 kg x g = 0.85 N,
# against 0.5 x 0.4 kg x g = 1.96 N of friction under the block.
# The outer tethers are attached off the block's centre lines, so that they can also turn it. velocity trackers.
name: slide_diagonal_4_velocity
duration_s: 120.0
block: {mass_kg: 0.4}
robot: {wheel_ground_mu: 0.6}
robots:
  - {name: robot1, x_m: 0.8719, y_m: 0.2166, heading_rad: 0.436332, tracker: {type: velocity}}
  - {name: robot2, x_m: 0.8024, y_m: 0.6068, heading_rad: 0.610865, tracker: {type: velocity}}
  - {name: robot3, x_m: 0.6068, y_m: 0.8024, heading_rad: 0.959931, tracker: {type: velocity}}
  - {name: robot4, x_m: 0.2166, y_m: 0.8719, heading_rad: 1.134464, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.7, block_point_m: [0.1500, -0.1200, -0.2200], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.7, block_point_m: [0.1500, 0.1500, -0.2200], end: {type: robot, robot: robot2}}
  - {name: tether3, length_m: 0.7, block_point_m: [0.1500, 0.1500, -0.2200], end: {type: robot, robot: robot3}}
  - {name: tether4, length_m: 0.7, block_point_m: [-0.1200, 0.1500, -0.2200], end: {type: robot, robot: robot4}}
control:
  enabled: true
  x_reference: centre
  target_dx_m: 0.35355
  target_dy_m: 0.35355
