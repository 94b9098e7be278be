robots:
  - {name: "robot\n1", x_m: -0.75, heading_rad: 3.14159}
  - {name: robot2, x_m: 0.8}
tethers:
  - {name: tether1, length_m: 0.7419, block_point_m: [-0.15, 0, 0.25], end: {type: robot, robot: "robot\n1"}}
  - {name: tether2, length_m: 0.5527, block_point_m: [0.15, 0, -0.25], end: {type: robot, robot: robot2}}
