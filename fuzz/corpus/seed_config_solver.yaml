# Bullet's constraint solver. See docs/tether-construction.md for how these were chosen.
solver:
  time_step_s: 0.001          # fixed physics step
  iterations: 50              # solver iterations per step (at most)
  residual_threshold: 0.0     # stop early below this squared residual (0: always all iterations)
  type: sequential_impulse    # sequential_impulse | nncg | dantzig | lemke | pgs
  split_impulse: true         # position correction that adds no energy
  erp: 0.2                    # error reduction parameter for joints and contacts
  contact_erp: 0.2            # error reduction for penetrating contacts
  warmstarting_factor: 0.85   # share of last step's impulse a contact starts from (Bullet's default)
  articulated_warmstarting: false  # warm-start multibody rows too (docs/tether-construction.md: static friction)
  isotropic_friction: true    # one step for both friction rows of a multibody contact (docs/control.md: ground friction)
