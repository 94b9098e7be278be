# Bullet's constraint solver. See docs/tether-construction.md for how these were chosen.
solver:
  time_step_s: 0.001          # fixed physics step
  iterations: 10              # solver iterations per step (at most; with direct_pins the pins are exact in each)
  residual_threshold: 0.0     # stop early below this squared residual (0: always all iterations)
  force_tolerance_N: 0.0      # stop early once no row's impulse changes by more than this x time_step_s (0: never)
  type: sequential_impulse    # sequential_impulse | nncg | dantzig | lemke | pgs
  split_impulse: true         # position correction that adds no energy
  erp: 0.2                    # error reduction for Bullet's typed joints (wheel hinges, rigid_chain links)
  pin_erp: 0.1                # error reduction for the tethers' end pins (docs/tether-construction.md: direct pins)
  contact_erp: 0.2            # error reduction for penetrating contacts
  warmstarting_factor: 1.0    # share of last step's impulse a row starts from (Bullet's default 0.85 lets held bodies creep; docs/tether-construction.md)
  articulated_warmstarting: true   # warm-start multibody rows too (docs/tether-construction.md: static friction)
  complete_warmstarting: true      # warm-start friction and joint rows too (docs/tether-construction.md: static friction)
  joint_warmstarting_factor: 1.0  # share of last step's impulse a joint row starts from (with complete_warmstarting)
  direct_pins: true           # solve the end pins together, exactly, each iteration (docs/tether-construction.md: direct pins)
  isotropic_friction: true    # one step for both friction rows of a multibody contact (docs/control.md: ground friction)
