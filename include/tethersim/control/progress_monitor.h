// Notices when the block stops getting closer to its target and says which
// limit binds: the pose error, in units of the band the block must enter (1:
// its edge; the caller scales), must fall by a fraction over a window while
// the controller is not holding and is outside the band. Pure logic.
#pragma once

#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace tethersim {

struct StepLimits {
  bool infeasible = false;      // the allocation could not meet the wrench
  double residual_N = 0.0;      // its unmet force
  int tether_at_limit = -1;     // a controlled tether asked for its upper bound (-1: none)
  bool at_traction = false;     // that bound is its robot's or winch's pull, not control.max_tension_N
  std::string pull_limit;       // what bounds it, for the reason ("its winch's motor torque"; empty: its robot's)
};

class ProgressMonitor {
 public:
  // pull_limit names what bounds a robot's pull in the reason ("traction", "motor torque").
  ProgressMonitor(double window_s, double progress, std::string pull_limit = "traction")
      : window_s_(window_s), progress_(progress), pull_limit_(std::move(pull_limit)) {}

  // scaled_error: the pose error over the band to enter (> 1: outside it).
  // names: the controlled tethers' names, for the reason.
  void Update(double t_s, double scaled_error, bool holding, const StepLimits& limits,
              const std::vector<std::string>& names);

  bool stalled() const { return stalled_; }          // stalled now
  double first_stall_s() const { return first_s_; }  // -1: never
  const std::string& reason() const { return reason_; }  // why, at the first stall
  long stalled_steps() const { return stalled_steps_; }

 private:
  double window_s_, progress_;
  std::string pull_limit_;
  std::string last_pull_limit_;
  std::deque<std::pair<double, double>> history_;   // (t, scaled error)
  long steps_ = 0, infeasible_ = 0, limit_steps_ = 0, traction_steps_ = 0;
  std::string last_limit_;
  double residual_max_ = 0.0;
  bool stalled_ = false;
  double first_s_ = -1.0;
  std::string reason_;
  long stalled_steps_ = 0;
};

}  // namespace tethersim
