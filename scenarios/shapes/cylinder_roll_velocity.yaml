# Other shapes (issue 14): a cylinder lying on its side (axis along the body
# y axis, 0.3 m long, radius 0.3/(pi/2) = 0.19099 m) rolled 0.3 m along +x by a
# quarter turn. Robot 2 on the right pulls the top of the cylinder forward;
# robot 1 on the left holds its back, which rises to the top as it rolls, and
# brakes it. x_reference centre: the controller steers the axis's position
# and the roll angle (tilt about the body y axis, positive rolls toward +x).
# Velocity trackers.
name: cylinder_roll_velocity
duration_s: 120.0
block:
  shape: cylinder
  cylinder_axis: y
  size_m: [0.381972, 0.3, 0.381972]   # diameter, length, diameter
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
    length_m: 0.495
    block_point_m: [-0.190986, 0.0, 0.0]   # the back of the cylinder, at the height of its axis
    end: {type: robot, robot: robot1}
  - name: tether2
    length_m: 0.79
    block_point_m: [0.0, 0.0, 0.190986]    # the top
    end: {type: robot, robot: robot2}
control:
  enabled: true
  x_reference: centre
  sequence: simultaneous      # a rolling body covers the way by turning: it cannot slide first
  target_angle_rad: 1.5707963267948966
  target_dx_m: 0.3
