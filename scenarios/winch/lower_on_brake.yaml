# The winch's motor is off and its brake on: the block's weight turns the
# drum against the brake and the block is lowered at a constant
# acceleration, (m g - (brake + friction) / r) / (m + J / r^2), with m the
# block's and the tether's mass (docs/winches.md).
name: lower_on_brake
duration_s: 0.6
block:
  z_m: 0.9
tether:
  damping_1_s: 0.0
tethers:
  - name: line
    length_m: 0.5
    block_point_m: [0.0, 0.0, 0.25]
    end:
      type: winch
      point_m: [0.0, 0.0, 1.9]
      winch: {mode: torque, torque_N_m: 0.0, brake: true, brake_torque_N_m: 0.008, reel_in_max_m: 0.2}
