# Task battery, planar tasks: a turn about z of up to +-pi with a slide of up
# to 0.5 m along x and y (up to 0.71 m), by 2 to 5 robots with either tracker,
# a 0.05-1 kg block, block-ground mu 0.3-0.7, wheel-ground mu 0.6-1.2; seeded.
name: battery_planar
scenario: task.yaml
parameters:
  - zip:
      - key: plan.robots
        values: [2, 3, 4, 5, 2, 3, 4, 5]
      - key: control.tracker.type
        values: [velocity, velocity, velocity, velocity, torque, torque, torque, torque]
  - random:
      count: 6
      seed: 29
      keys:
        - {key: control.target_yaw_rad, low: -3.14159, high: 3.14159}
        - {key: control.target_dx_m, low: -0.5, high: 0.5}
        - {key: control.target_dy_m, low: -0.5, high: 0.5}
        - {key: block.mass_kg, low: 0.05, high: 1.0, scale: log}
        - {key: block.ground_mu, low: 0.3, high: 0.7}
        - {key: robot.wheel_ground_mu, low: 0.6, high: 1.2}
