#sweepeter:#sweepeter: [": [
    "duration_s=5.01",
    "block.mass_kg=0.1"
  ],
  "complete": true,
  "steps": 10,
  "time_step_s": 0.001,
  "simulated_s": 0.01,
  "wall_s": 0.006001878,
  "real_time_factor": 1.6661451632305755,
  "tether_construction": "multibody",
  "solver": "sequential_impulse",
  "final_block": {
    "x_m": 2.1897360254617817e-09,
    "y_m": -5.891880921183081e-11,
    "z_m": 0.24999999569137452,
    "angle_rad": -3.388782137811074e-08,
    "pivot_x_m": -0.14999998933830855
  },
  "tethers": [
    {
      "name": "tether1",
      "mean_tension_N": 0.031554187108396,
      "max_tension_1]
