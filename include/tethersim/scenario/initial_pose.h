// Where things start: the block's pose and each tether's end points, from a
// scenario alone (pure geometry, used by the loader's checks and the world).
// World frame W (z up, the ground at z = 0), body frame B (origin at the
// centre of mass); metres and radians.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "tethersim/scenario/scenario.h"

namespace tethersim {

// The axis a tilt turns about, in the body frame: x tilts about body +y, y about body -x.
Eigen::Vector3d TiltAxis_B(TiltAxis axis);

// The block's pivot: the midpoint of the bottom edge it tilts about, in the
// block frame (origin at the centre of mass). For any shape: the point on the
// body's centre line, at the height of its lowest vertex, as far out toward
// the pivot side as the lowest vertices reach (a box's bottom edge, a standing
// cylinder's rim, a lying one's contact line). The one definition used by the initial
// pose, the controller and the outputs: the edge of control.tilt_axis whose
// side is the sign of the first non-zero tilt among the control targets (the
// path's, else control.target_angle_rad, else control.translate_angle_rad
// when a translation is asked), else of block.angle_rad or block.angle_y_rad; -x (or -y) at zero.
Eigen::Vector3d PivotPoint_B(const Scenario& s);
// The point whose position the controller steers: the pivot, or the block's
// centre (control.x_reference), in the block frame.
Eigen::Vector3d ReferencePoint_B(const Scenario& s);
// Whether the pivot edge is a y bottom edge (the body -x axis its tilt's):
// under control, control.tilt_axis y; without, a start tilted by block.angle_y_rad.
bool PivotOnAYEdge(const Scenario& s);
// The sign (-1 or +1) of the pivot edge's side.
double PivotSide(const Scenario& s);

// The block's initial centre and orientation: turned by block.yaw_rad about
// world +z, tilted by block.angle_rad about its body y axis (or by
// block.angle_y_rad about its body -x axis), resting on its pivot edge.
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
