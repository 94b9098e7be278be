# Thesis section 4.2: -0.5 rad with the torque controller.
name: rotate_torque
duration_s: 200.0
robots:
  - name: robot1
    x_m: -0.75
    heading_rad: 3.141592653589793
    tracker: {type: torque}
  - name: robot2
    x_m: 0.80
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
  x_integral_N_m_s: 1.0        # as the other paper scenes, which slide: static friction holds (docs/control.md)
  target_angle_rad: -0.5
  target_dx_m: 0.0
