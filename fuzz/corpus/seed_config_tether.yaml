# The tether model shared by every tether of a scenario.
tether:
  construction: multibody     # multibody (Featherstone chain) | rigid_chain (rigid bodies + point-to-point)
  links: 20                   # rigid links in the chain
  mass_kg: 0.01               # whole tether
  radius_m: 0.004             # collision radius of a link
  ground_mu: 0.3              # effective tether-ground friction coefficient
  collide_with_ground: false  # on: links rest on the ground (slow and jittery with the multibody chain; see docs)
  damping_1_s: 1.0            # mass-proportional drag on each link (air, internal losses)
  link_inertia_scale: 1.0     # times each link's rotational inertia (not its mass); light tethers need ~16-20 (docs)
  spring:                     # optional stiff spring in series at the block end (thesis set-up 2)
    enabled: false
    stiffness_N_m: 2000.0
    damping_N_s_m: 2.0
    rest_length_m: 0.01
