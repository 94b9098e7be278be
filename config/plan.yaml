# tethersim plan-attachments: where it may attach the robots' tethers and put
# the robots (docs/planning.md). Nothing here changes a run but plan.before_run.
plan:
  before_run: false           # tethersim run plans first and runs the plan (exit 4 when no set is feasible)
  robots: 0                   # robots to place (0: as many as the scenario's robot-end tethers)
  surface_spacing_m: 0.05     # candidate attachment points on a grid of about this spacing on each face
  min_height_m: 0.02          # attachments at least this high above the object's lowest point at the start
  azimuths: 16                # robot directions tried around each attachment
  robot_distance_min_m: 0.4   # horizontal distance from an attachment to its robot's hitch
  robot_distance_max_m: 0.7
  robot_distance_steps: 2
  clearance_m: 0.05           # robot footprints from the object's and from each other
  tether_clearance_m: 0.01    # a tether's line from the object's surface (plus tether.radius_m), past its attachment
  tether_departure_rad: 0.2618  # and leaves each face near its attachment at least this steeply (15 deg)
  slack: 0.01                 # tether length = straight distance x (1 + slack)
  restarts: 2                 # random starting sets besides the evenly spaced one
  rounds: 6                   # passes over the robots at most, per starting set
  neighbour_spacings: 1.5     # pair moves: attachments within this many grid spacings are neighbours
  lp_solver: glpk             # the search's simplex code (the printed plan: control.lp_solver's)
  path_samples: 3             # poses inside each leg of the task also scored (0: the start and the target only)
  moment_arm_m: 0.0           # a moment counts as a force at this arm (0: half the object's bounding diagonal)
