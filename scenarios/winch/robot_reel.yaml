# A drum on a robot (end.winch_robot) reels the robot in toward a block too
# heavy to move. The chain lies straight on frictionless ground and the hitch
# is lowered to it, so the rope is level: on free wheels the robot accelerates
# as (tau / r) / (robot + housing + wheels' rolling inertia + J / r^2), and
# the rope carries tau / r less the rotor's share (docs/winches.md).
name: robot_reel
duration_s: 0.3
block:
  mass_kg: 100.0
robot:
  hitch_m: [-0.10, 0.0, -0.021]
tether:
  ground_mu: 0.0
  collide_with_ground: true
robots:
  - name: carrier
    x_m: 0.80
    drive: {mode: torque, wheel_torque_N_m: 0.0}
tethers:
  - name: line
    length_m: 0.55
    block_point_m: [0.15, 0.0, -0.246]
    end:
      type: winch
      winch_robot: carrier
      winch: {mode: torque, torque_N_m: 0.005, friction_N_m: 0.0, max_speed_rad_s: 1000.0}
