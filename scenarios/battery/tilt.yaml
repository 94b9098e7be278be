# Task battery, tilts: onto an x or a y bottom edge, either way, to 0.45 rad
# (the balance angle is 0.54 rad), by 3 or 4 robots with either tracker and
# a 0.05-0.3 kg block.
name: battery_tilt
scenario: task.yaml
set: ["control.x_reference=pivot"]
parameters:
  - key: control.tilt_axis
    values: [x, y]
  - key: control.target_angle_rad
    values: [-0.45, 0.45]
  - zip:
      - key: plan.robots
        values: [3, 4, 3, 4]
      - key: control.tracker.type
        values: [velocity, velocity, torque, torque]
      - key: block.mass_kg
        values: [0.1, 0.2, 0.05, 0.3]
