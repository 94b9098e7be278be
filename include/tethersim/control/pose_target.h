// Target poses of the block and the errors the controller steers by. A target
// is the block's orientation (a turn about world +z from the start, then a
// tilt about the pivot edge) and the ground position (x, y) of the reference
// point. World frame; radians and metres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct TargetPose {
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector2d p_ref_xy = Eigen::Vector2d::Zero();
  double tilt_rad = 0.0;    // the target's tilt about the pivot edge
  double hold_s = 0.0;      // held inside the tolerances this long before the next waypoint
  double yaw_rad = 0.0;     // the target's turn about world +z, not wrapped: a full turn is 2 pi, not 0
};

// The object's turn about world +z: the twist of R_WB about z (swing-twist
// decomposition), which for R = Rz(yaw) R_tilt with the tilt about a
// horizontal axis is the yaw itself.
double TwistAboutZ(const Eigen::Quaterniond& R_WB);

// The object's turn about world +z followed through time, not wrapped (a
// full turn reads 2 pi): each sample adds the wrapped change of the twist
// about z since the last.
class YawUnwrapper {
 public:
  // start_yaw_rad: the turn the first sample is read near (the scenario's block.yaw_rad).
  explicit YawUnwrapper(double start_yaw_rad) : yaw_rad_(start_yaw_rad) {}
  double Update(const Eigen::Matrix3d& R_WB);
  double yaw_rad() const { return yaw_rad_; }

 private:
  double yaw_rad_;
  double last_twist_rad_ = 0.0;
  bool started_ = false;
};

// The target as the controller steers toward it from an object turned by
// yaw_now_rad (not wrapped): the target's orientation with its turn replaced
// by at most max_turn_rad of what is left to turn, so that a target more than
// half a turn away is approached the way it lies (a full turn is not read as
// none) and its error never meets the pi ambiguity of the rotation's logarithm.
TargetPose NearerTarget(const TargetPose& target, double yaw_now_rad, double max_turn_rad);

struct PoseError {
  // log(R_target R^T): the rotation, about an axis through the pivot, that
  // takes the block to the target orientation [rad] (world frame).
  Eigen::Vector3d rotation_W = Eigen::Vector3d::Zero();
  Eigen::Vector2d position_xy = Eigen::Vector2d::Zero();  // target minus current reference point [m]
  double tilt_rad = 0.0;      // the part of the rotation error about the pivot edge's axis (as the target's tilt)
  double yaw_rad = 0.0;       // the part about world +z
};

// The orientation of a block turned by yaw about world +z and tilted by tilt
// about its pivot edge (axis x: about its body y; axis y: about its body -x).
Eigen::Matrix3d TiltedOrientation(double yaw_rad, TiltAxis axis, double tilt_rad);

// The targets of a scenario's control (the path, else the one target),
// relative to the start: start_yaw_rad the block's initial heading,
// p_ref_start_xy the reference point's initial ground position.
std::vector<TargetPose> ControlTargets(const ControlConfig& c, double start_yaw_rad,
                                       const Eigen::Vector2d& p_ref_start_xy);

// The block's full pose at a target: its orientation, its reference point
// (p_ref_B, block frame) over the target's ground position, and its lowest
// vertex (of vertices_B, block frame) on the ground (z = 0): a tilted box's
// pivot edge, a rolled cylinder's contact line.
Eigen::Isometry3d TargetPlacement(const TargetPose& target, const Eigen::Vector3d& p_ref_B,
                                  const std::vector<Eigen::Vector3d>& vertices_B);

PoseError ComputePoseError(const TargetPose& target, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_ref_W,
                           TiltAxis axis);

}  // namespace tethersim
