// scene.json: the geometry a replay needs (block, robots, tethers, target
// pose), written beside summary.json so that a viewer needs no YAML. Poses
// in the world frame W (z up), shapes in the body frame B; metres, radians.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "tethersim/scenario/scenario.h"

namespace tethersim {

// The block pose the controller aims at last (the final waypoint): its
// orientation, its reference point over the target's ground position, its
// lowest vertex on the ground (control/pose_target.h, TargetPlacement).
Eigen::Isometry3d TargetBlockPose(const Scenario& s);

// The text of scene.json for a scenario (pretty JSON, ends with a newline).
std::string SceneJson(const Scenario& s);

}  // namespace tethersim
