// scene.json: the geometry a replay needs (block, robots, tethers, target
// pose), written beside summary.json so that a viewer needs no YAML.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "tethersim/scenario/scenario.h"

namespace tethersim {

// The block pose the controller aims at: tilted to control.target_angle_rad on
// the bottom edge it rests on, its reference point (pivot or centre) moved by
// control.target_dx_m in x from where it starts.
Eigen::Isometry3d TargetBlockPose(const Scenario& s);

// The text of scene.json for a scenario (pretty JSON, ends with a newline).
std::string SceneJson(const Scenario& s);

}  // namespace tethersim
