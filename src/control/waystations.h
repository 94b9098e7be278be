// Poses part of the way along the scenario's task (internal to the attachment
// planner, control/attachment_planner.h), each with the task that remains from
// it: plan.path_samples poses inside each leg of the control target, at which
// a set of attachments is scored too. World frame W at the start; metres,
// radians. Pure computation.
#pragma once

#include <string>
#include <vector>

#include "tethersim/scenario/scenario.h"

namespace tethersim::planning {

// A pose part of the way along the task, and the task that remains from it:
// the block's start keys and the control targets to set.
struct Waystation {
  std::string label;           // "1/4 of the way to the target"
  double x_m, y_m, yaw_rad, angle_rad, angle_y_rad;
  double shift_x_m, shift_y_m;   // the reference point's way so far: the robots move by it too
  double turn_rad = 0.0;         // the yaw so far: repositioning robots turn with the block by it
  double ref0_x_m = 0.0, ref0_y_m = 0.0;   // about the reference point's start
  double target_dx_m, target_dy_m, target_yaw_rad, target_angle_rad;
  std::vector<PoseTarget> path;
};

// The scenario from a waystation: the block started there, the task's rest as
// its targets, the robots moved along (search scenarios keep their simplex code).
void Apply(const Waystation& w, Scenario* v);

// plan.path_samples poses evenly inside each leg of the task (linear in the
// reference point's position, the yaw and the tilt), the robots moved as far
// as the reference point, and turned with the block about it where they
// reposition (control.reposition, velocity trackers). None for a body that rolls, whose start pose cannot be tilted.
std::vector<Waystation> Waystations(const Scenario& s);

}  // namespace tethersim::planning
