# Control: the quasi-static grasp controller (thesis ch. 3.2, Example 4) and the
# per-robot tension trackers. Numbers from original-setup.md where it gives them.
control:
  enabled: false
  rate_hz: 100.0              # grasp controller and tracker update rate
  target_angle_rad: 0.0       # as block_angle_rad: negative tips the top toward -x
  target_dx_m: 0.0            # translation of the reference point from its start
  x_reference: pivot          # pivot (the bottom edge the block tips on) | centre
  accel_time_s: 0.5           # T: alpha = 4 dtheta / T^2, a = 4 dx / T^2 (the thesis: 15 s; see docs/control.md)
  angle_tolerance_rad: 0.1
  x_tolerance_m: 0.05
  min_tension_N: 0.1          # a tether is never asked for less (nor to push); the torque is kept
  pretension_N: 0.1           # take up slack first: no manipulation until every tether carries this
  hold_pose: false            # holding: true also resists drift from where holding began (false: gravity only, the thesis)
  measured_tension: mean      # mean (of the two end sensors, the thesis) | block_end
  max_tension_N: 3.0
  max_condition: 1.0e6        # cond(G) above this: singular, hold the last tensions
  friction_feedforward: 1.0   # translating: the pivot slides with friction this x block.ground_mu (0: frictionless pivot, the thesis)
  angle_damping_N_m_s_rad: 0.2   # damping on the block's rotation (0: the thesis's rule alone)
  x_damping_N_s_m: 0.0           # damping on the reference point's x motion
  angle_integral_N_m_rad_s: 0.0   # integral action on the angle error (0: the thesis's rule alone; see docs/control.md)
  x_integral_N_m_s: 0.0           # integral action on the x error
  integral_torque_limit_N_m: 0.1
  integral_force_limit_N: 0.5
  tracker:                    # defaults for every robot; robots[].tracker overrides
    type: velocity            # velocity | torque
    step_gain_m_N: 0.02       # velocity: step = K x tension error (thesis: 0.02 robot 1, 0.2 robot 2)
    overshoot_scale: 0.2      # velocity: step scale when the tension is too high
    position_gain_1_s: 30.0   # velocity: chassis speed = gain x step
    kp_N_m_N: 0.02            # torque: wheel torque per N of tension error
    kd_N_m_s_N: 0.002         # torque: wheel torque per N/s of tension-error rate
    feedforward: 1.0          # torque: fraction of t_des x wheel radius / 4 fed forward per wheel
    tension_tolerance_N: 0.02 # no adjustment inside this error (the thesis: 0.05 N)
    error_filter_s: 0.05      # low-pass time constant on the measured tension
