// One robot's tension tracker (thesis ch. 3.2, "Robot Controllers"): from its
// own tether's desired and measured tension to a wheel command. Each robot has
// its own and knows nothing of the others. Forward (away from the block) raises
// the tension.
#pragma once

#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct WheelCommand {
  bool torque = false;   // false: value is a wheel speed target [rad/s]; true: a wheel torque [N m]
  double value = 0.0;
};

class TensionTracker {
 public:
  TensionTracker(const TrackerConfig& cfg, const RobotModel& robot, double dt_s);

  // Called at the control rate with the latest measured tension and the
  // robot's own forward speed [m/s] (from its wheels; forward raises tension).
  WheelCommand Update(double desired_N, double measured_N, double speed_m_s = 0.0);

  double filtered_N() const { return filtered_; }

 private:
  TrackerConfig cfg_;
  double wheel_radius_m_, max_speed_, max_torque_;
  double dt_s_;
  bool started_ = false;
  double filtered_ = 0.0;
};

}  // namespace tethersim
