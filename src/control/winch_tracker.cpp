#include "tethersim/control/winch_tracker.h"

#include <algorithm>
#include <cmath>

namespace tethersim {

WinchTracker::WinchTracker(const WinchTrackerConfig& cfg, const WinchConfig& winch, double dt_s)
    : cfg_(cfg), winch_(winch), dt_s_(dt_s) {}

WinchCommand WinchTracker::Update(double desired_N, double measured_N) {
  if (!started_) {
    filtered_ = measured_N;
    started_ = true;
  } else {
    const double a = cfg_.error_filter_s > 0 ? dt_s_ / (cfg_.error_filter_s + dt_s_) : 1.0;
    filtered_ += a * (measured_N - filtered_);
  }
  const double e = desired_N - filtered_;
  WinchCommand c;
  const double r = winch_.drum_radius_m;
  if (cfg_.type == WinchTrackerType::kTorque) {
    integral_N_ = std::clamp(integral_N_ + cfg_.ki_1_s * e * dt_s_, -cfg_.integral_limit_N, cfg_.integral_limit_N);
    const double pull = desired_N + cfg_.kp * e + integral_N_;
    c.torque = true;
    c.value = std::clamp(pull * r, -winch_.max_torque_N_m, winch_.max_torque_N_m);
  } else {
    const double target = std::clamp(cfg_.speed_gain_rad_s_N * e, -winch_.max_speed_rad_s, winch_.max_speed_rad_s);
    const double step = cfg_.max_accel_rad_s2 * dt_s_;
    speed_rad_s_ = std::clamp(target, speed_rad_s_ - step, speed_rad_s_ + step);
    c.torque = false;
    c.value = speed_rad_s_;
  }
  return c;
}

double WinchPull_N(const WinchConfig& w) {
  return std::max(0.0, w.max_torque_N_m - w.friction_N_m) / w.drum_radius_m;
}

}  // namespace tethersim
