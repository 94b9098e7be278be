#include "tethersim/control/pose_target.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace tethersim {

Eigen::Matrix3d TiltedOrientation(double yaw_rad, TiltAxis axis, double tilt_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt_rad, TiltAxis_B(axis)))
      .toRotationMatrix();
}

std::vector<TargetPose> ControlTargets(const ControlConfig& c, double start_yaw_rad,
                                       const Eigen::Vector2d& p_ref_start_xy) {
  std::vector<PoseTarget> path = c.path;
  if (path.empty()) {
    PoseTarget t;
    t.dx_m = c.target_dx_m;
    t.dy_m = c.target_dy_m;
    t.yaw_rad = c.target_yaw_rad;
    t.tilt_rad = c.target_angle_rad;
    path.push_back(t);
  }
  std::vector<TargetPose> out;
  for (const PoseTarget& w : path) {
    TargetPose t;
    t.R_WB = TiltedOrientation(start_yaw_rad + w.yaw_rad, c.tilt_axis, w.tilt_rad);
    t.p_ref_xy = p_ref_start_xy + Eigen::Vector2d(w.dx_m, w.dy_m);
    t.tilt_rad = w.tilt_rad;
    t.hold_s = w.hold_s;
    t.yaw_rad = start_yaw_rad + w.yaw_rad;
    out.push_back(t);
  }
  return out;
}

double TwistAboutZ(const Eigen::Quaterniond& R_WB) { return 2.0 * std::atan2(R_WB.z(), R_WB.w()); }

double YawUnwrapper::Update(const Eigen::Matrix3d& R_WB) {
  const double twist = TwistAboutZ(Eigen::Quaterniond(R_WB));
  yaw_rad_ += std::remainder((started_ ? twist - last_twist_rad_ : twist - yaw_rad_), 2.0 * M_PI);
  last_twist_rad_ = twist;
  started_ = true;
  return yaw_rad_;
}

TargetPose NearerTarget(const TargetPose& target, double yaw_now_rad, double max_turn_rad) {
  const double left = target.yaw_rad - yaw_now_rad;
  const double step = std::clamp(left, -max_turn_rad, max_turn_rad);
  TargetPose t = target;
  if (step != left) {
    t.R_WB = Eigen::AngleAxisd(step - left, Eigen::Vector3d::UnitZ()).toRotationMatrix() * target.R_WB;
    t.yaw_rad = yaw_now_rad + step;
  }
  return t;
}

Eigen::Isometry3d TargetPlacement(const TargetPose& target, const Eigen::Vector3d& p_ref_B,
                                  const std::vector<Eigen::Vector3d>& vertices_B) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = target.R_WB;
  X.translation() = Eigen::Vector3d(target.p_ref_xy.x(), target.p_ref_xy.y(), 0.0) - target.R_WB * p_ref_B;
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : vertices_B) lowest = std::min(lowest, (X * v).z());
  if (!vertices_B.empty()) X.translation().z() -= lowest;
  return X;
}

PoseError ComputePoseError(const TargetPose& target, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_ref_W,
                           TiltAxis axis) {
  PoseError e;
  const Eigen::AngleAxisd aa(target.R_WB * R_WB.transpose());
  e.rotation_W = aa.angle() * aa.axis();
  e.position_xy = target.p_ref_xy - p_ref_W.head<2>();
  // The pivot edge's axis in the world, signed as the tilt (axis x: body +y).
  e.tilt_rad = e.rotation_W.dot(R_WB * TiltAxis_B(axis));
  e.yaw_rad = e.rotation_W.z();
  return e;
}

}  // namespace tethersim
