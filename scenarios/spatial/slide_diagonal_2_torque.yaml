# Spatial: two robots slide a 0.4 kg block 0.5 m along the diagonal (+x, +y).
# The robots' wheels grip at mu 0.6: each can pull at most 0.9 x 0.6 x 0.16 kg x g = 0.85 N,
# against 0.5 x 0.4 kg x g = 1.96 N of friction under the block. Two cannot: the run is refused up front and tethersim analyze says which limit binds.
# The outer tethers are attached off the block's centre lines, so that they can also turn it. torque trackers.
name: slide_diagonal_2_torque
duration_s: 120.0
block: {mass_kg: 0.4}
robot: {wheel_ground_mu: 0.6}
robots:
  - {name: robot1, x_m: 0.8719, y_m: 0.2166, heading_rad: 0.436332, tracker: {type: torque}}
  - {name: robot2, x_m: 0.2166, y_m: 0.8719, heading_rad: 1.134464, tracker: {type: torque}}
tethers:
  - {name: tether1, length_m: 0.7, block_point_m: [0.1500, -0.1200, -0.2200], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.7, block_point_m: [-0.1200, 0.1500, -0.2200], end: {type: robot, robot: robot2}}
control:
  enabled: true
  x_reference: centre
  target_dx_m: 0.35355
  target_dy_m: 0.35355
