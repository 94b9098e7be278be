# Thesis section 4.2's -0.4 rad and 0.3 m with a mixed team: a fixed winch
# where robot1 hitches its tether in the paper scene (its torque tracker) and
# robot2 with its velocity tracker, as scenarios/paper/rotate_translate_04_velocity.yaml.
name: mixed_rotate_translate_04
duration_s: 120.0                # as the fixed-winch scenes: it settles in under 25 s at the tightened tolerances
robots:
  - name: robot2
    x_m: 0.80
    tracker: {type: velocity, step_gain_m_N: 0.02}
tethers:
  - name: tether1
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: winch, point_m: [-0.65, 0.0, 0.025], winch: {reel_in_max_m: 0.3}}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]
    end: {type: robot, robot: robot2}
control:
  enabled: true
  target_angle_rad: -0.4
  target_dx_m: 0.3
  winch_tracker: {type: torque}
  x_integral_N_m_s: 0.5       # as the winch scenes (docs/winches.md)
  integral_window_m: 0.5
