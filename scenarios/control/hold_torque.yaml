# The block starts tipped to -0.5 rad on its left bottom edge, inside the goal
# tolerance, and the torque controller holds it there against gravity.
name: hold_torque
duration_s: 30.0
block:
  angle_rad: -0.5
robots:
  - name: robot1
    x_m: -1.08
    heading_rad: 3.141592653589793
    tracker: {type: torque}
  - name: robot2
    x_m: 0.74
    tracker: {type: torque}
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
