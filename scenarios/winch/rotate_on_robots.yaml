# Thesis section 4.2, -0.5 rad and 0.0 m, with a winch on each robot
# (end.winch_robot): the paper scene's robots stand where they start, wheels
# held at zero speed, and their drums pull with the winches' torque tracker.
# The allocation bounds each tether by the smaller of the winch's pull and its
# robot's traction with the winch on board (docs/winches.md).
name: rotate_on_robots
duration_s: 120.0                # as the fixed-winch scenes: it settles in under 25 s at the tightened tolerances
robots:
  - name: robot1
    x_m: -0.75
    heading_rad: 3.141592653589793
  - name: robot2
    x_m: 0.80
tethers:
  - name: tether1
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: winch, winch_robot: robot1, winch: {reel_in_max_m: 0.3}}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]
    end: {type: winch, winch_robot: robot2, winch: {reel_in_max_m: 0.36}}
control:
  enabled: true
  target_angle_rad: -0.5
  target_dx_m: 0.0
  winch_tracker: {type: torque}
  x_integral_N_m_s: 0.5       # as the fixed winch scenes (docs/winches.md)
  integral_window_m: 0.5
