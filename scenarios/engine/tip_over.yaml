# Thesis figure 4.3's test: both robots drive forward open loop until the
# block has tipped onto its side, while the tether tensions are recorded.
# scripts/engine_comparison.py runs it with each of Bullet's solvers.
name: tip_over
duration_s: 12.0
output:
  rate_hz: 1000.0
robots:
  - name: robot1
    x_m: -0.75
    heading_rad: 3.141592653589793
    drive: {mode: velocity, wheel_speed_rad_s: 4.0}
  - name: robot2
    x_m: 0.80
    drive: {mode: velocity, wheel_speed_rad_s: 0.5}
tethers:
  - name: tether1
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: robot, robot: robot1}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]
    end: {type: robot, robot: robot2}
