# Spatial: four robots around the block take it 1.26 m through four
# waypoints, turning it between them: 0.3 m along +x, 0.3 m along +y while
# turning +0.5 rad, back along -x and on along +y to +1.0 rad, and back along
# -y to +0.5 rad; each waypoint is held 2 s. The tethers are attached off the
# block's centre lines (the +-x pair turning it one way, the +-y pair the
# other); the robots drive round their attachments to keep their tethers'
# bearings in the block's frame as it turns (control.reposition), so each leg
# sees the grasp of the start. velocity trackers.
name: path_long_velocity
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
  x_integral_N_m_s: 1.0
  path:
    - {dx_m: 0.3, hold_s: 2.0}
    - {dx_m: 0.3, dy_m: 0.3, yaw_rad: 0.5, hold_s: 2.0}
    - {dx_m: 0.0, dy_m: 0.5, yaw_rad: 1.0, hold_s: 2.0}
    - {dx_m: 0.0, dy_m: 0.2, yaw_rad: 0.5}
