#include "tethersim/control/progress_monitor.h"

#include <algorithm>
#include <cstdio>

namespace tethersim {

void ProgressMonitor::Update(double t_s, double scaled_error, bool holding, const StepLimits& limits,
                             const std::vector<std::string>& names) {
  if (window_s_ <= 0) return;
  if (holding) {
    history_.clear();
    steps_ = infeasible_ = limit_steps_ = traction_steps_ = 0;
    residual_max_ = 0.0;
    stalled_ = false;
    return;
  }
  history_.emplace_back(t_s, scaled_error);
  ++steps_;
  if (limits.infeasible) {
    ++infeasible_;
    residual_max_ = std::max(residual_max_, limits.residual_N);
  }
  if (limits.tether_at_limit >= 0) {
    ++limit_steps_;
    last_limit_ = static_cast<std::size_t>(limits.tether_at_limit) < names.size()
                      ? names[static_cast<std::size_t>(limits.tether_at_limit)]
                      : std::to_string(limits.tether_at_limit);
    if (limits.at_traction) {
      ++traction_steps_;
      last_pull_limit_ = limits.pull_limit.empty() ? "its robot's " + pull_limit_ : limits.pull_limit;
    }
  }
  while (history_.size() > 1 && t_s - history_[1].first >= window_s_) history_.pop_front();
  const auto& [t0, e0] = history_.front();
  stalled_ = t_s - t0 >= window_s_ && e0 > 1.0 && scaled_error > (1.0 - progress_) * e0;
  if (!stalled_) return;
  ++stalled_steps_;
  if (first_s_ >= 0) return;
  first_s_ = t_s;
  char buf[256];
  if (traction_steps_ * 2 > steps_) {
    std::snprintf(buf, sizeof buf, "%s at %s limit in %ld of %ld steps", last_limit_.c_str(), last_pull_limit_.c_str(),
                  traction_steps_, steps_);
  } else if (limit_steps_ * 2 > steps_) {
    std::snprintf(buf, sizeof buf, "%s at control.max_tension_N in %ld of %ld steps", last_limit_.c_str(), limit_steps_, steps_);
  } else if (infeasible_ * 2 > steps_) {
    std::snprintf(buf, sizeof buf, "the wrench is out of the tethers' reach in %ld of %ld steps (unmet force up to %.3g N)",
                  infeasible_, steps_, residual_max_);
  } else {
    std::snprintf(buf, sizeof buf, "the tensions are feasible but the block does not follow (friction, dead band or tracker limits)");
  }
  reason_ = buf;
}

}  // namespace tethersim
