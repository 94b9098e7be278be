# Thesis section 4.2, -0.6 rad and 0.3 m, with two fixed winches where the paper
# scene's robots hitch their tethers, and the winches' torque tracker:
# drum torque = desired tension x drum radius (a direct force source). Written by scripts/make_winch_scenes.py.
name: rotate_translate_06_torque
# 120 s, not the paper scenes' 200: the slowest of these settles in 46.2 s
# at the tightened tolerances, and 73 s more show that it stays (docs/winches.md).
duration_s: 120.0
tethers:
  - name: tether1
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: winch, point_m: [-0.6500, 0.0000, 0.0250], winch: {reel_in_max_m: 0.3}}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]
    end: {type: winch, point_m: [0.7000, 0.0000, 0.0250], winch: {reel_in_max_m: 0.36}}
control:
  enabled: true
  target_angle_rad: -0.6
  target_dx_m: 0.3
  winch_tracker: {type: torque}
  # Winches deliver the asked tensions, so nothing but the rule moves the
  # block: integral action on x over a wide window takes it the last way
  # against the friction the allocation's model misses (docs/winches.md).
  x_integral_N_m_s: 0.5
  integral_window_m: 0.5
