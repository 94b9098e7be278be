# Spatial: four robots around the block take it through three waypoints, an L
# with turns: 0.25 m along +x, then 0.25 m along +y while turning +0.3 rad, then
# back to the start's heading in place; each waypoint is held 2 s. The tethers are
# attached off the block's centre lines, the +-x pair turning it one way and the
# +-y pair the other, so that they can turn it both ways. torque trackers.
name: path_l_torque
duration_s: 150.0
robots:
  - {name: robot1, x_m: 0.8470, y_m: 0.1000, heading_rad: 0.000000, tracker: {type: torque}}
  - {name: robot2, x_m: 0.1000, y_m: 0.8470, heading_rad: 1.570796, tracker: {type: torque}}
  - {name: robot3, x_m: -0.8470, y_m: -0.1000, heading_rad: 3.141593, tracker: {type: torque}}
  - {name: robot4, x_m: -0.1000, y_m: -0.8470, heading_rad: -1.570796, tracker: {type: torque}}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.1500, 0.1000, -0.2200], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [0.1000, 0.1500, -0.2200], end: {type: robot, robot: robot2}}
  - {name: tether3, length_m: 0.6, block_point_m: [-0.1500, -0.1000, -0.2200], end: {type: robot, robot: robot3}}
  - {name: tether4, length_m: 0.6, block_point_m: [-0.1000, -0.1500, -0.2200], end: {type: robot, robot: robot4}}
control:
  enabled: true
  x_reference: centre
  path:
    - {dx_m: 0.25, hold_s: 2.0}
    - {dx_m: 0.25, dy_m: 0.25, yaw_rad: 0.3, hold_s: 2.0}
    - {dx_m: 0.25, dy_m: 0.25, yaw_rad: 0.0}
