#include "tethersim/control/tension_tracker.h"

#include <algorithm>
#include <cmath>

namespace tethersim {

TensionTracker::TensionTracker(const TrackerConfig& cfg, const RobotModel& robot, const RepositionConfig& reposition,
                               double dt_s)
    : cfg_(cfg),
      wheel_radius_m_(robot.wheel_radius_m),
      half_track_m_(0.5 * robot.track_m),
      max_speed_(robot.max_wheel_speed_rad_s),
      max_torque_(robot.max_wheel_torque_N_m),
      max_heading_offset_rad_(reposition.max_heading_offset_rad),
      heading_speed_m_s_(reposition.heading_speed_m_s),
      tension_band_N_(reposition.tension_band_N),
      dt_s_(dt_s) {}

WheelCommand TensionTracker::Update(const TrackerInput& in) {
  const double previous = filtered_;
  const bool first = !started_;
  if (first) {
    filtered_ = in.measured_N;
    started_ = true;
  } else {
    const double a = cfg_.error_filter_s > 0 ? dt_s_ / (cfg_.error_filter_s + dt_s_) : 1.0;
    filtered_ += a * (in.measured_N - filtered_);
  }
  const double e = in.desired_N - filtered_;
  // The D term acts on the measurement only (minus its rate), so that a step
  // in the desired tension does not kick the wheels.
  const double de = first ? 0.0 : -(filtered_ - previous) / dt_s_;
  const bool inside = std::abs(e) <= cfg_.tension_tolerance_N;

  WheelCommand c;
  double steer = 0.0;
  // Repositioning yields to the tension: none once the tension is
  // tension_band_N above its desired value and tolerance.
  const double excess_N = std::max(0.0, -e - cfg_.tension_tolerance_N);
  const double yield = std::max(0.0, 1.0 - excess_N / tension_band_N_);
  if (cfg_.type == TrackerType::kVelocity) {
    // step = K e (scaled when the tension is too high); speed = P x step.
    double step = inside ? 0.0 : cfg_.step_gain_m_N * e;
    if (e < 0) step *= cfg_.overshoot_scale;
    double chassis_m_s = cfg_.position_gain_1_s * step;
    double heading_error_rad = in.heading_error_rad;
    double turn_ff_rad_s = 0.0;
    if (in.tangential_m_s != 0.0 && yield > 0.0) {
      // Repositioning: the desired velocity is chassis_m_s along the tether
      // (away from the block) plus the tangential speed across it. The robot
      // heads along it (within the offset limit; fully once the radial part
      // is below heading_speed_m_s, and not at all as the tangential part
      // vanishes) and drives at its projection on the heading it has.
      const double vt = yield * in.tangential_m_s;
      const double fade = std::min(1.0, std::abs(vt) / heading_speed_m_s_);
      const double offset = fade * std::clamp(std::atan2(vt, chassis_m_s + heading_speed_m_s_), -max_heading_offset_rad_,
                                              max_heading_offset_rad_);
      const double alpha = -in.heading_error_rad;   // the heading minus the tether's bearing
      chassis_m_s = chassis_m_s * std::cos(alpha) + vt * std::sin(alpha);
      heading_error_rad = std::remainder(heading_error_rad + offset, 2.0 * M_PI);
      // Going round the attachment turns the tether's line at vt / reach:
      // the heading follows it (fed forward), so the robot stays on its
      // circle instead of leaving it along a tangent and dragging the object.
      if (in.reach_m > 0.0) turn_ff_rad_s = vt / in.reach_m;
    }
    c.torque = false;
    c.value = std::clamp(chassis_m_s / wheel_radius_m_, -max_speed_, max_speed_);
    // A turn rate w needs the sides' speeds to differ by w x track / r.
    steer = (cfg_.steer_gain_1_s * heading_error_rad + turn_ff_rad_s) * half_track_m_ / wheel_radius_m_;
    c.left = std::clamp(c.value - steer, -max_speed_, max_speed_);
    c.right = std::clamp(c.value + steer, -max_speed_, max_speed_);
  } else {
    const double hold = cfg_.feedforward * in.desired_N * wheel_radius_m_ / 4.0;
    const double damping = cfg_.speed_damping_N_s_m * in.speed_m_s * wheel_radius_m_ / 4.0;
    // The integral grows outside the tolerance only (and, with a speed gate,
    // only while the robot all but stands), and its pull (4 ki I / r) stays within the limit.
    const bool still = cfg_.integral_speed_m_s <= 0 || std::abs(in.speed_m_s) < cfg_.integral_speed_m_s;
    if (!inside && still && cfg_.ki_N_m_N_s > 0) {
      const double cap_N_s = cfg_.integral_limit_N * wheel_radius_m_ / (4.0 * cfg_.ki_N_m_N_s);
      integral_N_s_ = std::clamp(integral_N_s_ + e * dt_s_, -cap_N_s, cap_N_s);
    }
    const double tq = hold + (inside ? 0.0 : cfg_.kp_N_m_N * e) + cfg_.ki_N_m_N_s * integral_N_s_ + cfg_.kd_N_m_s_N * de - damping;
    c.torque = true;
    c.value = std::clamp(tq, -max_torque_, max_torque_);
    steer = cfg_.steer_kp_N_m_rad * in.heading_error_rad -
            cfg_.steer_kd_N_m_s_rad * in.yaw_rate_rad_s;
    c.left = std::clamp(c.value - steer, -max_torque_, max_torque_);
    c.right = std::clamp(c.value + steer, -max_torque_, max_torque_);
  }
  return c;
}

double TetherHeadingError(double heading_rad, double attach_x, double attach_y, double hitch_x, double hitch_y) {
  const double dx = hitch_x - attach_x, dy = hitch_y - attach_y;
  if (std::hypot(dx, dy) < 1e-9) return 0.0;
  return std::remainder(std::atan2(dy, dx) - heading_rad, 2.0 * M_PI);
}

}  // namespace tethersim
