# Spatial, a prediction: three velocity-tracked robots asked to tip the 0.1
# kg block to -0.45 rad onto its -x bottom edge (the balance angle is 0.540
# rad) with the grasp `tethersim plan-attachments` chose for it before
# commit 973a9bc (the task battery's tilt run_0000): two tethers on the -x
# face tip it; one on the +y face, 0.15 m above the centre, pulling toward
# +x, is its only way back. It holds at the
# target, but its angle tolerance reaches past the balance angle and from
# there, 0.2 rad on (control.tip_guard_rad), the tethers cannot bring it
# back. analyze refuses it ("bring back from the tolerance's far edge");
# run anyway (control.refuse_infeasible false) it falls onto its side, as it
# did in the battery. The spatial test checks both.
name: tip_x_neg_topples_velocity
duration_s: 30.0
robots:
  - {name: robot1, x_m: -0.5035533905932738, y_m: -0.5035533905932738, heading_rad: -2.356194490192345, tracker: {type: velocity}}
  - {name: robot2, x_m: -0.6119397662556434, y_m: 0.14134171618254493, heading_rad: 2.748893571891069, tracker: {type: velocity}}
  - {name: robot3, x_m: 0.6391036260090294, y_m: 0.4561467458920718, heading_rad: 0.39269908169872414, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.6271969885928982, block_point_m: [-0.15, -0.15, 0.25], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.5537757330363982, block_point_m: [-0.15, -0.05, 0.15], end: {type: robot, robot: robot2}}
  - {name: tether3, length_m: 0.8020601988005638, block_point_m: [-0.1, 0.15, 0.15], end: {type: robot, robot: robot3}}
control:
  enabled: true
  tilt_axis: x
  x_reference: pivot
  target_angle_rad: -0.45
  x_integral_N_m_s: 1.0
