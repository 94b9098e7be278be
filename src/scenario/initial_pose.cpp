#include "tethersim/scenario/initial_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tethersim/scenario/object_geometry.h"

namespace tethersim {

Eigen::Vector3d TiltAxis_B(TiltAxis axis) {
  return axis == TiltAxis::kX ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(-1, 0, 0);
}

bool PivotOnAYEdge(const Scenario& s) {
  return s.control.enabled ? s.control.tilt_axis == TiltAxis::kY : s.block.angle_y_rad != 0.0;
}

double PivotSide(const Scenario& s) {
  const ControlConfig& c = s.control;
  std::vector<double> tilts;
  if (c.enabled) {
    for (const PoseTarget& w : c.path) tilts.push_back(w.tilt_rad);
    tilts.push_back(c.target_angle_rad);
    const bool moves = c.target_dx_m != 0.0 || c.target_dy_m != 0.0 ||
                       std::any_of(c.path.begin(), c.path.end(), [](const PoseTarget& w) { return w.dx_m != 0.0 || w.dy_m != 0.0; });
    if (c.sequence == Sequence::kTranslateFirst && moves) tilts.push_back(c.translate_angle_rad);
  }
  tilts.push_back(s.block.angle_rad);
  tilts.push_back(s.block.angle_y_rad);
  for (double t : tilts)
    if (t != 0.0) return t < 0 ? -1.0 : 1.0;
  return -1.0;
}

Eigen::Vector3d PivotPoint_B(const Scenario& s) {
  const double side = PivotSide(s);
  const int along = PivotOnAYEdge(s) ? 1 : 0;
  const std::vector<Eigen::Vector3d> vertices = ObjectVertices_B(s.block);
  double bottom = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : vertices) bottom = std::min(bottom, v.z());
  // The bottom's outermost point on the pivot side, on the centre line.
  const double flat = 1e-9 * s.block.size_m.maxCoeff();
  double edge = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : vertices)
    if (v.z() <= bottom + flat) edge = std::max(edge, side * v[along]);
  Eigen::Vector3d p(0.0, 0.0, bottom);
  p[along] = side * edge;
  return p;
}

Eigen::Vector3d ReferencePoint_B(const Scenario& s) {
  return s.control.x_reference == XReference::kCentre ? Eigen::Vector3d::Zero() : PivotPoint_B(s);
}

Eigen::Isometry3d InitialBlockPose(const Scenario& s) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(s.block.yaw_rad, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(s.block.angle_rad, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(s.block.angle_y_rad, -Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  // The pivot edge rests on the ground where the untilted block's would be.
  const Eigen::Vector3d pivot_B = PivotPoint_B(s);
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(s.block.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Vector3d pivot_W = Eigen::Vector3d(s.block.x_m, s.block.y_m, 0.0) + R_yaw * pivot_B;
  pivot_W.z() = s.block.z_m;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = pivot_W - R * pivot_B;
  return X;
}

Eigen::Isometry3d InitialRobotPose(const Scenario& s, int robot) {
  const RobotSpec& r = s.robots.at(static_cast<std::size_t>(robot));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(r.heading_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(r.x_m, r.y_m, s.robot.wheel_radius_m);
  return X;
}

Eigen::Vector3d InitialBlockAttachment(const Scenario& s, int tether) {
  return InitialBlockPose(s) * s.tethers.at(static_cast<std::size_t>(tether)).block_point_m;
}

Eigen::Vector3d InitialFarAttachment(const Scenario& s, int tether) {
  const TetherEnd& e = s.tethers.at(static_cast<std::size_t>(tether)).end;
  if (e.robot_index >= 0) return InitialRobotPose(s, e.robot_index) * s.robot.hitch_m;
  return e.point_m;
}

std::vector<Eigen::Vector3d> ChainPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double length_m,
                                         int n, double floor_z) {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<std::size_t>(n) + 1);
  const double d = (b - a).norm();
  const Eigen::Vector3d e = d > 1e-12 ? Eigen::Vector3d((b - a) / d) : Eigen::Vector3d(1, 0, 0);
  const int k = n / 2;
  if (n == 1 || k == 0 || d >= length_m * (1.0 - 1e-12)) {
    const double l = length_m / n;
    for (int j = 0; j <= n; ++j) pts.push_back(a + e * (l * j));
    return pts;
  }
  const double l = length_m / n;
  const double l1 = k * l, l2 = (n - k) * l;
  const double x = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, l1 * l1 - x * x));
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  down -= down.dot(e) * e;
  Eigen::Vector3d side = e.cross(Eigen::Vector3d::UnitZ());
  if (side.norm() < 1e-9) side = Eigen::Vector3d::UnitY();
  side.normalize();
  Eigen::Vector3d perp = down.norm() > 1e-9 ? Eigen::Vector3d(down.normalized()) : side;
  Eigen::Vector3d m = a + x * e + h * perp;
  if (m.z() < floor_z) m = a + x * e + h * side;
  for (int j = 0; j <= k; ++j) pts.push_back(a + (m - a) * (static_cast<double>(j) / k));
  for (int j = 1; j <= n - k; ++j) pts.push_back(m + (b - m) * (static_cast<double>(j) / (n - k)));
  return pts;
}

}  // namespace tethersim
