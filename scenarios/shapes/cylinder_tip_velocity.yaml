# Other shapes (issue 14): a standing cylinder, 0.3 m across and 0.5 m high
# (the inscribed cylinder of the report's block), tipped onto its rim to
# -0.4 rad and held there by the report's two robots and tethers, with the
# grasp controller and velocity trackers. The tethers hold the rim at the top
# left and the bottom right, as the report's set-up holds the box's edges.
name: cylinder_tip_velocity
duration_s: 120.0
block:
  shape: cylinder
  cylinder_axis: z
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
    block_point_m: [-0.15, 0.0, 0.25]   # the top rim, on the -x side
    end: {type: robot, robot: robot1}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]   # the bottom rim, on the +x side
    end: {type: robot, robot: robot2}
control:
  enabled: true
  target_angle_rad: -0.4
  target_dx_m: 0.0
