#include "tethersim/control/station_keeping.h"

#include <algorithm>
#include <cmath>

namespace tethersim {

StationKeeper::StationKeeper(const StationKeepingConfig& cfg, const RobotModel& robot, const Eigen::Vector2d& home_m,
                             double home_heading_rad)
    : cfg_(cfg),
      wheel_radius_m_(robot.wheel_radius_m),
      half_track_m_(0.5 * robot.track_m),
      max_speed_rad_s_(robot.max_wheel_speed_rad_s),
      home_m_(home_m),
      home_heading_rad_(home_heading_rad) {}

WheelCommand StationKeeper::Update(const RobotState& robot) const {
  const Eigen::Vector2d forward(std::cos(robot.heading_rad), std::sin(robot.heading_rad));
  const double along_m = (robot.p_m.head<2>() - home_m_).dot(forward);
  const double heading_error_rad = std::remainder(home_heading_rad_ - robot.heading_rad, 2.0 * M_PI);
  const double v_m_s = -cfg_.gain_1_s * along_m;
  const double yaw_rate_rad_s = cfg_.steer_gain_1_s * heading_error_rad;
  WheelCommand w;
  w.torque = false;
  w.value = std::clamp(v_m_s / wheel_radius_m_, -max_speed_rad_s_, max_speed_rad_s_);
  const double steer = yaw_rate_rad_s * half_track_m_ / wheel_radius_m_;
  w.left = std::clamp(w.value - steer, -max_speed_rad_s_, max_speed_rad_s_);
  w.right = std::clamp(w.value + steer, -max_speed_rad_s_, max_speed_rad_s_);
  return w;
}

}  // namespace tethersim
