#include "tethersim/control/tension_tracker.h"

#include <algorithm>
#include <cmath>

namespace tethersim {

TensionTracker::TensionTracker(const TrackerConfig& cfg, const RobotModel& robot, double dt_s)
    : cfg_(cfg),
      wheel_radius_m_(robot.wheel_radius_m),
      max_speed_(robot.max_wheel_speed_rad_s),
      max_torque_(robot.max_wheel_torque_N_m),
      dt_s_(dt_s) {}

WheelCommand TensionTracker::Update(double desired_N, double measured_N, double speed_m_s) {
  const double previous = filtered_;
  const bool first = !started_;
  if (first) {
    filtered_ = measured_N;
    started_ = true;
  } else {
    const double a = cfg_.error_filter_s > 0 ? dt_s_ / (cfg_.error_filter_s + dt_s_) : 1.0;
    filtered_ += a * (measured_N - filtered_);
  }
  const double e = desired_N - filtered_;
  // The D term acts on the measurement only (minus its rate), so that a step
  // in the desired tension does not kick the wheels.
  const double de = first ? 0.0 : -(filtered_ - previous) / dt_s_;
  const bool inside = std::abs(e) <= cfg_.tension_tolerance_N;

  WheelCommand c;
  if (cfg_.type == TrackerType::kVelocity) {
    // step = K e (scaled when the tension is too high); speed = P x step.
    double step = inside ? 0.0 : cfg_.step_gain_m_N * e;
    if (e < 0) step *= cfg_.overshoot_scale;
    const double chassis_m_s = cfg_.position_gain_1_s * step;
    c.torque = false;
    c.value = std::clamp(chassis_m_s / wheel_radius_m_, -max_speed_, max_speed_);
  } else {
    const double hold = cfg_.feedforward * desired_N * wheel_radius_m_ / 4.0;
    const double damping = cfg_.speed_damping_N_s_m * speed_m_s * wheel_radius_m_ / 4.0;
    const double tq = hold + (inside ? 0.0 : cfg_.kp_N_m_N * e) + cfg_.kd_N_m_s_N * de - damping;
    c.torque = true;
    c.value = std::clamp(tq, -max_torque_, max_torque_);
  }
  return c;
}

}  // namespace tethersim
