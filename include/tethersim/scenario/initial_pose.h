// Where things start: the block's pose and each tether's end points, from a
// scenario alone (pure geometry, used by the loader's checks and the world).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "tethersim/scenario/scenario.h"

namespace tethersim {

// The block's initial centre and orientation: tilted by block.angle_rad about
// world +y, resting on the bottom edge it tips over.
Eigen::Isometry3d InitialBlockPose(const Scenario& s);
// The robot's initial chassis pose (the chassis centre at wheel-axle height).
Eigen::Isometry3d InitialRobotPose(const Scenario& s, int robot);
Eigen::Vector3d InitialBlockAttachment(const Scenario& s, int tether);
Eigen::Vector3d InitialFarAttachment(const Scenario& s, int tether);

// Joint points of a chain of n equal links of total length L between a and b
// (|a - b| <= L): straight when taut, else sagging with one kink, downward if
// that stays above floor_z, else sideways (horizontal). Returns n + 1 points.
std::vector<Eigen::Vector3d> ChainPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double length_m,
                                         int n, double floor_z);

}  // namespace tethersim
