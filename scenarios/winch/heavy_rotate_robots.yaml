# The task of heavy_rotate_winches.yaml (a 1 kg block to -0.5 rad) given to
# the paper scene's two robots: their traction (0.9 x 1.0 x 0.16 kg x g =
# 1.4 N each) cannot tip it. With the refusal off the run goes ahead to show
# it: the block does not move (docs/winches.md).
name: heavy_rotate_robots
duration_s: 200.0
block:
  mass_kg: 1.0
tether:
  mass_kg: 0.05              # a twentieth of the block, as the default 10 g of the 0.1 kg block (a 10 g tether tears under 8 N; docs/winches.md)
robots:
  - name: robot1
    x_m: -0.75
    heading_rad: 3.141592653589793
    tracker: {type: velocity, step_gain_m_N: 0.02}
  - name: robot2
    x_m: 0.80
    tracker: {type: velocity, step_gain_m_N: 0.02}
tethers:
  - name: tether1
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: robot, robot: robot1}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]
    end: {type: robot, robot: robot2}
control:
  enabled: true
  target_angle_rad: -0.5
  target_dx_m: 0.0
  max_tension_N: 8.0
  refuse_infeasible: false
