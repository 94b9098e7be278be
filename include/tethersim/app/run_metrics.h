// Running statistics of a run, folded in sample by sample, and the metrics of
// summary.json computed from them. SI units (s, N, m, rad), world frame.
#pragma once

#include <string>
#include <vector>

namespace tethersim {

// Mean, standard deviation and extremes by Welford's method.
class RunningStats {
 public:
  void Add(double x);
  long count() const { return n_; }
  double mean() const { return mean_; }
  double std() const;
  double min() const { return min_; }
  double max() const { return max_; }
  double rms() const;

 private:
  long n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, sum_sq_ = 0.0;
  double min_ = 0.0, max_ = 0.0;
};

struct TetherMetrics {
  std::string name;
  RunningStats tension_N;        // mean of the two end sensors
  RunningStats block_end_N;
  RunningStats far_end_N;
  RunningStats stretch;
  RunningStats tracking_error_N; // measured minus desired, while controlled
  double final_tension_N = 0.0;
};

struct ControlMetrics {
  bool enabled = false;
  bool converged = false;          // inside both tolerances of the final target from settle_time_s to the end, at least control.settle_hold_s
  double settle_time_s = -1.0;     // when the block entered the tolerances for good (converged); -1 if it did not converge
  double final_angle_error_rad = 0.0;   // the tilt part of the rotation error (as control.target_angle_rad)
  double final_x_error_m = 0.0;         // the x part of the position error
  double final_rotation_error_rad[3] = {0, 0, 0};  // log(R_target R^T), world frame
  double final_position_error_m[2] = {0, 0};      // the reference point's target minus its position, x and y
  double final_yaw_error_rad = 0.0;
  double angle_overshoot_rad = 0.0;
  double x_overshoot_m = 0.0;
  long ok_steps = 0;               // control steps whose allocation met the wrench
  long infeasible_steps = 0;       // the wrench was out of reach of the tethers and the ground's whole friction cones
  long within_reach_steps = 0;     // not met as asked, but within reach of the tethers and the whole friction cones
  long failed_steps = 0;           // the solver failed
  long support_held_steps = 0;     // the tip guard held the support (control.tip_guard_rad), whatever the status
  double max_residual_N = 0.0;     // the largest unmet force and moment of any step
  double max_residual_N_m = 0.0;
  double max_wheel_torque_N_m = 0.0;
  std::vector<double> waypoint_reached_s;   // when holding first began at each waypoint (-1: never)
  double stall_s = -1.0;           // when progress first stopped (-1: never)
  std::string stall_reason;
  long stalled_steps = 0;
};

struct RunMetrics {
  RunningStats solver_iterations;  // per step, where counted (World::solver_iterations)
  std::vector<TetherMetrics> tethers;
  ControlMetrics control;
};

}  // namespace tethersim
