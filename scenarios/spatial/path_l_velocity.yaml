# Spatial: four robots around the block take it through three waypoints, an L
# with turns: 0.25 m along +x, then 0.25 m along +y while turning +0.3 rad, then
# back to the start's heading in place; each waypoint is held 2 s. The tethers are
# attached off the block's centre lines, the +-x pair turning it one way and the
# +-y pair the other, so that they can turn it both ways. velocity trackers.
name: path_l_velocity
duration_s: 150.0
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
  x_reference: centre
  # Integral action on the position error: with the proportional rule alone
  # the block came to rest 0.026 m short of the middle waypoint, inside its
  # tolerance but outside the settle band it must enter to pass it, static
  # friction holding it (docs/control.md, "Spatial scenes").
  x_integral_N_m_s: 1.0
  path:
    - {dx_m: 0.25, hold_s: 2.0}
    - {dx_m: 0.25, dy_m: 0.25, yaw_rad: 0.3, hold_s: 2.0}
    - {dx_m: 0.25, dy_m: 0.25, yaw_rad: 0.0}
