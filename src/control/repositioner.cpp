#include "tethersim/control/repositioner.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tethersim {

double TetherBearing(const Eigen::Vector3d& p_attach_W, const Eigen::Vector3d& p_hitch_W) {
  const Eigen::Vector2d d = (p_hitch_W - p_attach_W).head<2>();
  return std::atan2(d.y(), d.x());
}

bool EndRepositions(const Scenario& s, const TetherEnd& e) {
  return e.type == TetherEndType::kRobot && e.robot_index >= 0 &&
         s.robots[static_cast<std::size_t>(e.robot_index)].tracker.type == TrackerType::kVelocity;
}

Repositioner::Repositioner(const RepositionConfig& cfg, std::vector<bool> moves)
    : cfg_(cfg), moves_(std::move(moves)), started_(moves_.size(), false), station_B_rad_(moves_.size(), 0.0) {}

BearingCommand Repositioner::Update(int k, double object_yaw_rad, const Eigen::Vector3d& p_attach_W,
                                    const Eigen::Vector3d& p_hitch_W) {
  BearingCommand c;
  const std::size_t i = static_cast<std::size_t>(k);
  if (!cfg_.enabled || !moves_[i]) return c;
  const double bearing = TetherBearing(p_attach_W, p_hitch_W);
  if (!started_[i]) {
    station_B_rad_[i] = bearing - object_yaw_rad;
    started_[i] = true;
  }
  c.error_rad = std::remainder(station_B_rad_[i] + object_yaw_rad - bearing, 2.0 * M_PI);
  largest_error_rad_ = std::max(largest_error_rad_, std::abs(c.error_rad));
  const double beyond = std::max(0.0, std::abs(c.error_rad) - cfg_.deadband_rad);
  if (beyond <= 0.0) return c;
  const double sign = c.error_rad > 0 ? 1.0 : -1.0;
  c.reach_m = (p_hitch_W - p_attach_W).head<2>().norm();
  c.tangential_m_s = sign * std::min(cfg_.max_speed_m_s, cfg_.bearing_gain_1_s * c.reach_m * beyond);
  return c;
}

double Repositioner::TurnShare() const {
  if (!cfg_.enabled || cfg_.max_lag_rad <= cfg_.deadband_rad) return 1.0;
  const double beyond = std::max(0.0, largest_error_rad_ - cfg_.deadband_rad);
  return std::clamp(1.0 - beyond / (cfg_.max_lag_rad - cfg_.deadband_rad), 0.0, 1.0);
}

}  // namespace tethersim
