#include "tethersim/scenario/initial_pose.h"

#include <cmath>

namespace tethersim {

Eigen::Isometry3d InitialBlockPose(const Scenario& s) {
  const Eigen::Vector3d h = 0.5 * s.block.size_m;
  const double a = s.block.angle_rad;
  const double side = a < 0 ? -1.0 : 1.0;  // the bottom edge it rests on
  const Eigen::Matrix3d R = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d edge_B(side * h.x(), 0.0, -h.z());
  const Eigen::Vector3d edge_W(s.block.x_m + side * h.x(), 0.0, s.block.z_m);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = edge_W - R * edge_B;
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
  if (e.type == TetherEndType::kRobot) return InitialRobotPose(s, e.robot_index) * s.robot.hitch_m;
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
