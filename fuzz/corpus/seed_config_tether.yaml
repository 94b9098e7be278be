# The tether model shared by every tether of a scenario.
tether:
  construction: multibody     # multibody (Featherstone chain) | rigid_chain (rigid bodies + point-to-point)
  links: 20                   # rigid links in the chain
  mass_kg: 0.01               # whole tether
  radius_m: 0.004             # collision radius of a link
  ground_mu: 0.3              # effective tether-ground friction coefficient
  collide_with_ground: false  # on: links rest on the ground (slow and jittery with the multibody chain; see docs)
  damping_1_s: 1.0            # mass-proportional drag on each link (air, internal losses)
  link_inertia_scale: 1.0     # times each link's rotational inertia (not its mass)
  stable_tension_N: 0.25      # light and short links' rotational inertia raised so that at this tension ...
  stable_mode_phase_rad: 0.5  # ... their fastest mode turns at most this per step (docs, light and long tethers)
  spring:                     # optional stiff spring in series at the block end (thesis set-up 2)
    enabled: false
    stiffness_N_m: 2000.0
    damping_N_s_m: 2.0
    rest_length_m: 0.01
  winch:                      # the defaults of every winch end (end.type winch); tethers[].end.winch overrides each
    drum_radius_m: 0.01       # the tether's radius on the drum: 1 rad reels in 1 cm
    rotor_inertia_kg_m2: 1.0e-5   # drum and motor rotor (through the gearing) about the drum axis
    max_torque_N_m: 0.05      # the motor's torque limit (5 N on the tether at 1 cm)
    max_speed_rad_s: 20.0     # no-load speed (0.2 m/s of tether): torque mode falls linearly to 0 torque at it; speed mode's cap
    friction_N_m: 0.0005      # Coulomb friction of bearings and gearing (0.05 N on the tether)
    brake_torque_N_m: 0.05    # the brake's slipping torque while on
    brake: false              # the brake is on from the start
    ratchet: false            # a pawl: reels in freely, never pays out
    reel_in_max_m: 0.2        # the straight rope from the chain to the drum at the start: it reels in until the chain meets the drum
    mode: speed               # open-loop command: torque | speed
    torque_N_m: 0.0           # torque mode: motor torque, reel-in positive
    speed_rad_s: 0.0          # speed mode: drum speed, reel-in positive (0: the motor holds the drum)
    mount_mass_kg: 0.02       # a drum on a robot (end.winch_robot): housing, drum and motor, welded at the hitch
