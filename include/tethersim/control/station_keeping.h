// Holds a robot that carries a winch (end.winch_robot) where it started: its
// winch sets the tether's tension, so the robot's own degree of freedom is
// free to anchor the drum. Wheel speed targets from a proportional law on the
// chassis centre's displacement along its heading and on its heading error
// (skid steering). World frame, SI.
#pragma once

#include <Eigen/Core>

#include "tethersim/control/tension_tracker.h"
#include "tethersim/scenario/scenario.h"
#include "tethersim/state/sim_state.h"

namespace tethersim {

class StationKeeper {
 public:
  // home_m: the chassis centre's x, y to hold; home_heading_rad its heading.
  StationKeeper(const StationKeepingConfig& cfg, const RobotModel& robot, const Eigen::Vector2d& home_m,
                double home_heading_rad);

  // Forward speed = -gain x the displacement along the heading, turning rate
  // = steer gain x the heading error, as wheel speeds, each side within the
  // wheels' speed limit.
  WheelCommand Update(const RobotState& robot) const;

 private:
  StationKeepingConfig cfg_;
  double wheel_radius_m_, half_track_m_, max_speed_rad_s_;
  Eigen::Vector2d home_m_;
  double home_heading_rad_;
};

}  // namespace tethersim
