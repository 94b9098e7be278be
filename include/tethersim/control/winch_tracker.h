// One winch's tension tracker: from its tether's desired and measured
// tension to a drum command. Torque: the drum's torque is the desired
// tension times the drum's radius (a direct force source, the report's
// ideal), with PI on the error for what the drum's friction and inertia and
// the chain's weight leave; speed: the drum reels in at a
// speed proportional to the error (the winch's velocity tracker). Commands
// are reel-in positive, clamped to the winch's limits.
#pragma once

#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct WinchCommand {
  int tether = -1;
  bool torque = true;   // true: motor torque [N m]; false: drum speed [rad/s]
  double value = 0.0;
};

class WinchTracker {
 public:
  WinchTracker(const WinchTrackerConfig& cfg, const WinchConfig& winch, double dt_s);

  // Called at the control rate.
  WinchCommand Update(double desired_N, double measured_N);

  double filtered_N() const { return filtered_; }

 private:
  WinchTrackerConfig cfg_;
  WinchConfig winch_;
  double dt_s_;
  bool started_ = false;
  double filtered_ = 0.0;
  double integral_N_ = 0.0;   // the integral term's pull
  double speed_rad_s_ = 0.0;  // speed: the last commanded drum speed
};

// What a winch can pull on its tether at rest: its motor's torque less its
// friction, over the drum's radius [N].
double WinchPull_N(const WinchConfig& w);

}  // namespace tethersim
