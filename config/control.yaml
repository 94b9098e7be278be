# Control: the quasi-static grasp controller (thesis ch. 3.2, Example 4) and the
# per-robot tension trackers. Numbers from original-setup.md where it gives them.
control:
  enabled: false
  rate_hz: 100.0              # grasp controller and tracker update rate
  target_angle_rad: 0.0       # as block_angle_rad: negative tips the top toward -x
  target_dx_m: 0.0            # translation of the reference point from its start
  target_dy_m: 0.0
  target_yaw_rad: 0.0         # turn about world +z from the start (not wrapped: 6.283 is a full turn)
  max_turn_step_rad: 1.5708   # a target further round than this is steered toward this much at a time
  tilt_axis: x                # x: tilt in the body x-z plane onto the -x or +x bottom edge (the thesis) | y: in the y-z plane
  x_reference: pivot          # pivot (the bottom edge the block tips on) | centre
  accel_time_s: 0.5           # T: alpha = 4 dtheta / T^2, a = 4 dx / T^2 (the thesis: 15 s; see docs/control.md)
  tip_guard_rad: 0.2          # tip guard: within this of the balance angle a slide or turn the tethers cannot pay for is not asked; analyze asks for bring-back from this far past a tolerance that reaches past it (0: off)
  tip_stiffness_ratio: 0.0    # tip guard: the rule's stiffness about the edge at least this x gravity's m g h near the balance angle (0: off; docs/control.md)
  angle_tolerance_rad: 0.1
  x_tolerance_m: 0.05
  min_tension_N: 0.1          # a tether is never asked for less (nor to push); the torque is kept
  pretension_N: 0.1           # take up slack first: no manipulation until every tether carries this
  hold: target                # holding: target (the rule toward the target) | entry (toward where holding began) | gravity (the thesis)
  sequence: translate_first   # translate_first (slide tilted by translate_angle_rad, then rotate) | simultaneous (the thesis)
  translate_angle_rad: -0.08  # the tilt held while sliding first (the thesis's small rotation onto the pivot edge)
  state_filter_s: 0.05        # low-pass on the block's rates (damping) and the tethers' measured directions
  pivot_friction_use: 0.5     # not sliding: the allocation may rely on this fraction of the pivot's friction (0: frictionless, the thesis)
  settle_hold_s: 5.0          # converged: inside both tolerances from settle_time_s to the end, at least this long
  stop_after_settled_s: 0.0  # end the run once converged and held inside the tolerances this long (0: run to duration_s)
  settle_fraction: 0.5        # holding begins inside this fraction of both tolerances, ends outside the tolerances
  max_angle_rate_rad_s: 0.0   # caps the angle error the rule sees so damping alone limits the rate to this (0: no cap)
  max_x_speed_m_s: 0.02       # the same for x (needs x_damping_N_s_m > 0)
  measured_tension: mean      # mean (of the two end sensors, the thesis) | block_end
  max_tension_N: 3.0
  traction_use: 0.9           # a robot's tether is asked for at most this x what its wheels can pull
  friction_facets: 8          # generators of each ground contact's linearised friction cone
  contact_gap_m: 0.002        # ground contact points up to this gap are support
  lp_solver: clp              # the allocation's simplex code: clp | glpk (docs/control.md compares them)
  smooth_weight: 0.05         # allocation: weight of sum |t - t_last| against the total tension
  residual_force_weight: 1000.0   # allocation: weight of an unmet force, per N
  residual_moment_weight: 10000.0 # and of an unmet moment, per N m
  stall_window_s: 20.0        # no progress over this long (while not holding) is reported as a stall (0: off)
  stall_progress: 0.05        # progress: the pose error (in units of the band to enter) falls by this fraction over the window
  refuse_infeasible: true     # refuse up front a target motion the tethers cannot produce (tethersim analyze)
  friction_feedforward: 1.0   # translating: the pivot slides with friction this x block.ground_mu (0: frictionless pivot, the thesis)
  angle_damping_N_m_s_rad: 0.2   # damping on the block's rotation (0: the thesis's rule alone)
  x_damping_N_s_m: 5.0           # damping on the reference point's x motion
  angle_integral_N_m_rad_s: 0.05  # integral action on the angle error (0: the thesis's rule alone; see docs/control.md)
  x_integral_N_m_s: 0.0           # integral action on the x error
  integral_window_rad: 0.3        # the integrals grow only while the angle error is within this
  integral_window_m: 0.05         # and the x error within this
  integral_torque_limit_N_m: 0.1
  integral_force_limit_N: 0.5
  tracker:                    # defaults for every robot; robots[].tracker overrides
    type: velocity            # velocity | torque
    step_gain_m_N: 0.02       # velocity: step = K x tension error (thesis: 0.02 robot 1, 0.2 robot 2)
    overshoot_scale: 0.2      # velocity: step scale when the tension is too high
    position_gain_1_s: 30.0   # velocity: chassis speed = gain x step
    kp_N_m_N: 0.005           # torque: wheel torque per N of tension error
    kd_N_m_s_N: 0.0005        # torque: wheel torque per N/s of the measured tension's rate (minus)
    ki_N_m_N_s: 0.005         # torque: wheel torque per N s of integrated tension error, outside the tolerance (0: the PD tracker; docs/control.md)
    integral_limit_N: 0.3     # torque: the integral's pull stays within +- this
    integral_speed_m_s: 0.005 # torque: the integral grows only while the robot is slower than this (0: at any speed)
    feedforward: 1.0          # torque: fraction of t_des x wheel radius / 4 fed forward per wheel
    speed_damping_N_s_m: 3.0  # torque: pull reduced by this x the robot's own forward speed
    tension_tolerance_N: 0.02 # no adjustment inside this error (the thesis: 0.05 N)
    error_filter_s: 0.05      # low-pass time constant on the measured tension
    steer_gain_1_s: 2.0       # velocity: turn rate asked per rad of heading error (skid steer)
    steer_kp_N_m_rad: 0.01    # torque: wheel torque difference per rad of heading error
    steer_kd_N_m_s_rad: 0.002 # torque: minus this x the turning rate
  winch_tracker:              # every winch the grasp controller commands (docs/winches.md)
    type: torque              # torque (drum torque = desired tension x drum radius, plus PI) | speed (drum speed from the error)
    kp: 0.0                   # torque: extra pull per N of tension error (0: the direct force source alone; docs/winches.md)
    ki_1_s: 0.0               # torque: extra pull per N s of integrated error
    integral_limit_N: 0.5     # torque: the integral's pull stays within +- this
    speed_gain_rad_s_N: 20.0  # speed: drum speed (reel-in) per N of tension error
    max_accel_rad_s2: 50.0    # speed: the commanded drum speed changes no faster than this (0.5 m/s^2 at 1 cm, as the robots)
    error_filter_s: 0.02      # low-pass time constant on the measured tension
  winch_robot_hold:           # under control, every robot carrying a winch (end.winch_robot) holds where it started
    gain_1_s: 2.0             # forward speed per m of displacement along its heading (0: it keeps robots[].drive)
    steer_gain_1_s: 2.0       # turning rate per rad of heading error
  reposition:                 # velocity-tracked robots drive around the object to keep their tethers' bearings in its yaw frame (docs/control.md)
    enabled: false            # opt-in: a planned grasp scored with fixed robots can fail with it (docs/control.md)
    bearing_gain_1_s: 1.0     # tangential speed per m of horizontal tether and rad of bearing error beyond the dead band
    deadband_rad: 0.05        # bearing errors within this ask for no motion
    max_speed_m_s: 0.1        # the tangential speed asked is at most this
    max_heading_offset_rad: 1.75  # the heading leaves the tether's line by at most this
    tension_band_N: 0.1       # the tangential motion fades to none as the tension rises this far above its desired value
    max_lag_rad: 0.3          # no further turn is asked while a bearing lags its station by this much (0: no limit)
    heading_speed_m_s: 0.02   # heading offset = atan2(tangential, radial speed + this)
