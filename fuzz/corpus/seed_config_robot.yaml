# The robot model: a four-wheeled skid-steer car standing in for the Summit XL.
robot:
  chassis_size_m: [0.14, 0.10, 0.03]   # length (x forward), width, height
  chassis_mass_kg: 0.12
  wheel_mass_kg: 0.01                  # each of four; total robot mass 0.16 kg
  wheel_radius_m: 0.025
  wheel_width_m: 0.015
  wheelbase_m: 0.09                    # front to rear axle
  track_m: 0.13                        # left to right wheel centres
  wheel_ground_mu: 1.0                 # effective wheel-ground friction coefficient
  hitch_m: [-0.10, 0.0, 0.0]           # tether attachment in the robot frame, from the chassis centre
  max_wheel_torque_N_m: 0.05
  max_wheel_speed_rad_s: 8.0           # 0.2 m/s on 25 mm wheels
  max_wheel_accel_rad_s2: 20.0         # 0.5 m/s^2
