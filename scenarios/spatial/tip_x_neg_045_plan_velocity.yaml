# Spatial, planned: three velocity-tracked robots tip the 0.1 kg block to
# -0.45 rad onto its -x bottom edge, 0.09 rad before its balance angle (0.540
# rad), and hold it: the task battery's tilt task (scenarios/battery/). The
# tethers and robots here are the naive set, which `tethersim
# plan-attachments` replaces (plan.robots 3); the planner keeps only a grasp
# that can bring the block back from control.tip_guard_rad beyond the far
# edge of its angle tolerance. The spatial test plans it and runs the plan;
# tip_x_neg_topples_velocity is the grasp chosen before that check.
name: tip_x_neg_045_plan_velocity
duration_s: 60.0
robots:
  - {name: robot1, x_m: 0.80, y_m: 0.0, heading_rad: 0.0, tracker: {type: velocity}}
  - {name: robot2, x_m: -0.80, y_m: 0.0, heading_rad: 3.141592653589793, tracker: {type: velocity}}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.15, 0.0, 0.0], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [-0.15, 0.0, 0.0], end: {type: robot, robot: robot2}}
control:
  enabled: true
  tilt_axis: x
  x_reference: pivot
  target_angle_rad: -0.45
  x_integral_N_m_s: 1.0
plan: {robots: 3}
