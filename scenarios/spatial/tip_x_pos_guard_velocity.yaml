# Spatial, the tip guard: three velocity-tracked robots tip the 0.1 kg block
# to +0.45 rad onto its +x bottom edge (the balance angle is 0.540 rad) and
# hold it. The robots and attachments are the plan `tethersim
# plan-attachments` made for the task battery's tilt sweep (run_0004 of
# scenarios/battery/tilt.yaml at commit 11d4aa6): two tethers on the +x face
# tip the block, one on the +y face near its top holds it back. Before the
# tip guard (control.tip_guard_rad 0) the block crept past the balance angle
# and fell onto its side; the spatial test runs it with and without.
name: tip_x_pos_guard_velocity
duration_s: 60.0
robots:
  - {name: robot1, x_m: 0.889104, y_m: 0.356147, heading_rad: 0.392699, tracker: {type: velocity}}
  - {name: robot2, x_m: 0.503553, y_m: -0.453553, heading_rad: -0.785398, tracker: {type: velocity}}
  - {name: robot3, x_m: -0.615685, y_m: 0.715685, heading_rad: 2.356194, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.827106, block_point_m: [0.15, 0.05, 0.2], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.589467, block_point_m: [0.15, -0.1, 0.2], end: {type: robot, robot: robot2}}
  - {name: tether3, length_m: 0.854406, block_point_m: [-0.05, 0.15, 0.25], end: {type: robot, robot: robot3}}
control:
  enabled: true
  tilt_axis: x
  x_reference: pivot
  target_angle_rad: 0.45
  x_integral_N_m_s: 1.0
