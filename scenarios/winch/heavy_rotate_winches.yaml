# A 1 kg block, ten times the report's, tipped to -0.5 rad and held by two
# fixed winches where the paper scene's robots hitch. Its side by side,
# heavy_rotate_robots.yaml, gives the same task to the two robots, whose
# traction cannot tip it (tethersim analyze; docs/winches.md).
name: heavy_rotate_winches
duration_s: 200.0
block:
  mass_kg: 1.0
tether:
  mass_kg: 0.05              # a twentieth of the block, as the default 10 g of the 0.1 kg block (a 10 g tether tears under 8 N; docs/winches.md)
  winch: {max_torque_N_m: 0.1}   # 10 N on the tether at the 1 cm drum
tethers:
  - name: tether1
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: winch, point_m: [-0.65, 0.0, 0.025], winch: {reel_in_max_m: 0.3}}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]
    end: {type: winch, point_m: [0.70, 0.0, 0.025], winch: {reel_in_max_m: 0.36}}
control:
  enabled: true
  target_angle_rad: -0.5
  target_dx_m: 0.0
  max_tension_N: 8.0
  winch_tracker: {type: torque}
  x_integral_N_m_s: 0.5       # as the winch scenes (docs/winches.md)
  integral_window_m: 0.5
