# Thesis section 4.2: -0.6 rad and 0.3 m with the torque controller.
name: rotate_translate_06_torque
duration_s: 200.0
solver:
  iterations: 100             # at the default 50 the contacts creep (~0.1 mm/s) under load while holding; docs/control.md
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
  target_angle_rad: -0.6
  target_dx_m: 0.3
