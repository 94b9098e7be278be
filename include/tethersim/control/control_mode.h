// The grasp controller's modes: take-up (every tether taut once before any
// manipulation), the waypoint being steered to, translate-first sequencing
// (slide at the sliding tilt, then turn), and holding with hysteresis (it
// begins once the errors are within settle_fraction of the tolerances and ends
// when either leaves its tolerance). Pure logic; errors in rad and m, times
// in s.
#pragma once

#include <vector>

#include "tethersim/control/pose_target.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct ModeState {
  bool engaged = false;        // every tether has carried the pretension
  bool holding = false;        // inside the tolerances of the current waypoint
  bool sliding_first = false;  // translate_first: still sliding at the tilt
  int waypoint = 0;            // index of the target being steered to
  double holding_since_s = -1.0;
  std::vector<double> reached_s;  // per waypoint: when holding first began there (-1: not yet)
};

class ControlMode {
 public:
  ControlMode(const ControlConfig& c, int num_waypoints);

  // At time t with the error toward the current waypoint's final pose and
  // whether every tether carries the pretension.
  const ModeState& Update(double t_s, const PoseError& to_target, bool all_taut, double waypoint_hold_s);
  const ModeState& state() const { return s_; }
  bool last_waypoint() const { return s_.waypoint + 1 >= n_; }

 private:
  ControlConfig cfg_;
  int n_;
  bool sequence_;
  ModeState s_;
};

}  // namespace tethersim
