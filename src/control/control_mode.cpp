#include "tethersim/control/control_mode.h"

namespace tethersim {

ControlMode::ControlMode(const ControlConfig& c, int num_waypoints)
    : cfg_(c), n_(num_waypoints), sequence_(c.sequence == Sequence::kTranslateFirst) {
  s_.sliding_first = sequence_;
  s_.reached_s.assign(static_cast<std::size_t>(num_waypoints), -1.0);
}

const ModeState& ControlMode::Update(double t_s, const PoseError& e, bool all_taut, double waypoint_hold_s) {
  s_.engaged = s_.engaged || all_taut;
  const double rot = e.rotation_W.norm(), pos = e.position_xy.norm();
  // translate_first: the rotation setpoint is the sliding tilt until the
  // position has first come within settle_fraction of its tolerance.
  if (s_.sliding_first && pos <= cfg_.settle_fraction * cfg_.x_tolerance_m) s_.sliding_first = false;
  const double enter = s_.holding ? 1.0 : cfg_.settle_fraction;
  const bool was = s_.holding;
  s_.holding = rot <= enter * cfg_.angle_tolerance_rad && pos <= enter * cfg_.x_tolerance_m;
  if (s_.holding && !was) {
    s_.holding_since_s = t_s;
    double& reached = s_.reached_s[static_cast<std::size_t>(s_.waypoint)];
    if (reached < 0) reached = t_s;
  }
  if (!s_.holding) s_.holding_since_s = -1.0;
  // The next waypoint once this one has been held long enough.
  if (s_.holding && !last_waypoint() && t_s - s_.holding_since_s >= waypoint_hold_s) {
    ++s_.waypoint;
    s_.holding = false;
    s_.holding_since_s = -1.0;
    s_.sliding_first = sequence_;
  }
  return s_;
}

}  // namespace tethersim
