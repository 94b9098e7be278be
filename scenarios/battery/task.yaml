# The task battery's base (scripts/task_battery.py): the report's 0.1 kg block
# and two robots with the naive tethers (the middle of the -x and +x faces,
# robots straight out). Each battery run varies the task, the robots' number,
# tracker and grip, the block's mass and friction, and plans the robots'
# attachments and starts before it runs (plan.before_run); the robots take
# their tracker from control.tracker. It ends 10 s after it has converged.
name: task
duration_s: 120.0
robots:
  - {name: robot1, x_m: 0.80, y_m: 0.0, heading_rad: 0.0}
  - {name: robot2, x_m: -0.80, y_m: 0.0, heading_rad: 3.141592653589793}
tethers:
  - {name: tether1, length_m: 0.6, block_point_m: [0.15, 0.0, 0.0], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.6, block_point_m: [-0.15, 0.0, 0.0], end: {type: robot, robot: robot2}}
control:
  enabled: true
  x_reference: centre
  x_integral_N_m_s: 1.0
  stop_after_settled_s: 10.0
plan:
  before_run: true
