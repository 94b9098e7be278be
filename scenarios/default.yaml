# The embedded default: the report's headline experiment (section 4.2), the
# block tipped to -0.5 rad and moved 0.3 m by the two robots with the grasp
# controller and velocity trackers, as scenarios/paper/rotate_translate_05_velocity.yaml,
# but ending once the block has been held inside the tolerances for 5 s.
# The thesis's set-up (ch. 4.1, original-setup.md): robot 1 on the left with
# tether 1 to the block's upper left edge, robot 2 on the right with tether 2
# to its lower right edge. The same scene without control: scenarios/passive.yaml.
name: thesis_default
duration_s: 200.0
robots:
  - name: robot1
    x_m: -0.75
    heading_rad: 3.141592653589793   # faces -x, away from the block
    tracker: {type: velocity, step_gain_m_N: 0.02}
  - name: robot2
    x_m: 0.80
    heading_rad: 0.0
    tracker: {type: velocity, step_gain_m_N: 0.02}
tethers:
  - name: tether1
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]   # upper left edge, in the block frame
    end: {type: robot, robot: robot1}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]   # lower right edge
    end: {type: robot, robot: robot2}
control:
  enabled: true
  x_integral_N_m_s: 1.0        # static friction holds: without it the slides stop short of 0.3 m (docs/control.md)
  target_angle_rad: -0.5
  target_dx_m: 0.3
  stop_after_settled_s: 5.0
