# The thesis's set-up (ch. 4.1, original-setup.md): the block at x = 0, robot 1
# on the left with tether 1 to the block's upper left edge, robot 2 on the right
# with tether 2 to its lower right edge. Without control the robots stand still
# with their brakes on (zero wheel speed) and the tethers settle.
name: thesis_default
duration_s: 5.0
robots:
  - name: robot1
    x_m: -0.75
    heading_rad: 3.141592653589793   # faces -x, away from the block
  - name: robot2
    x_m: 0.80
    heading_rad: 0.0
tethers:
  - name: "../tether1"
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]   # upper left edge, in the block frame
    end: {type: robot, robot: robot1}
  - name: tether2
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]   # lower right edge
    end: {type: robot, robot: robot2}
