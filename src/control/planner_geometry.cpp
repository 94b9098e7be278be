// The attachment planner's geometry of the start: the object's parts and
// footprint, where a choice places its robot, and the checks of one choice
// (planner_geometry.h). Body frame B, world frame W; metres, radians.
#include "control/planner_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "tethersim/math/convex_hull_xy.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"

namespace tethersim {
namespace planning {

bool InParts(const std::vector<Polyhedron>& parts, const Eigen::Vector3d& p, double tol_m) {
  for (const Polyhedron& part : parts)
    if (WindingNumber(part, p) > 0.5 || DistanceToSurface(part, p) <= tol_m) return true;
  return false;
}

double DistanceToHull(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& hull) {
  if (hull.size() < 3) {
    double d = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& h : hull) d = std::min(d, (h - p).norm());
    return d;
  }
  bool inside = true;
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d a = hull[i], b = hull[(i + 1) % hull.size()], ab = b - a;
    const double cross = ab.x() * (p - a).y() - ab.y() * (p - a).x();
    if (cross < 0) inside = false;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + t * ab - p).norm());
  }
  return inside ? 0.0 : d;
}

Geometry GeometryOf(const Scenario& s) {
  Geometry g;
  g.X_WB = InitialBlockPose(s);
  g.parts_B = ObjectParts_B(s.block);
  std::vector<Eigen::Vector3d> v_W;
  g.ground_z = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : ObjectVertices_B(s.block)) {
    v_W.push_back(g.X_WB * v);
    g.ground_z = std::min(g.ground_z, v_W.back().z());
  }
  for (std::size_t i : ConvexHullXY(v_W)) g.footprint_W.push_back(v_W[i].head<2>());
  for (const Eigen::Vector3d& v : ObjectVertices_B(s.block)) g.reach_m = std::max(g.reach_m, v.norm());
  std::set<int> replaced;
  for (const TetherSpec& t : s.tethers)
    if (t.end.type == TetherEndType::kRobot) replaced.insert(t.end.robot_index);
  for (std::size_t r = 0; r < s.robots.size(); ++r)
    if (!replaced.count(static_cast<int>(r))) g.kept_robots_W.emplace_back(s.robots[r].x_m, s.robots[r].y_m);
  const RobotModel& r = s.robot;
  const double length = std::max(r.chassis_size_m.x(), r.wheelbase_m + 2.0 * r.wheel_radius_m);
  const double width = std::max(r.chassis_size_m.y(), r.track_m + r.wheel_width_m);
  g.robot_radius_m = 0.5 * std::hypot(length, width);
  return g;
}

Placed Place(const Scenario& s, const Geometry& g, const AttachmentChoice& c) {
  Placed p;
  p.attach_W = g.X_WB * c.p_B;
  const Eigen::Vector2d dir(std::cos(c.azimuth_rad), std::sin(c.azimuth_rad));
  const Eigen::Vector2d hitch_xy = p.attach_W.head<2>() + c.distance_m * dir;
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(c.azimuth_rad).toRotationMatrix();
  p.robot_xy = hitch_xy - R * s.robot.hitch_m.head<2>();
  p.hitch_W = Eigen::Vector3d(hitch_xy.x(), hitch_xy.y(), s.robot.wheel_radius_m + s.robot.hitch_m.z());
  return p;
}

bool TetherClear(const Scenario& s, const Geometry& g, const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& p_B,
                 const Eigen::Vector3d& hitch_W) {
  const double tol = s.plan.tether_clearance_m + s.tether.radius_m;
  const double steep = std::sin(s.plan.tether_departure_rad);
  const Eigen::Vector3d a = X_WB * p_B;
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  // Samples no farther apart than half the clearance band (a tenth of a
  // millimetre at the least), so that a line cannot cut a corner between two.
  const double length = (hitch_W - a).norm();
  const int samples = static_cast<int>(std::ceil(length / std::max(0.5 * tol, 1e-4))) + 1;
  for (int k = 1; k <= samples; ++k) {
    const double d = length * k / samples;
    const Eigen::Vector3d q = a + (hitch_W - a) * (static_cast<double>(k) / samples);
    if (InParts(g.parts_B, X_BW * q, std::min(tol, d * steep))) return false;
  }
  return true;
}

bool AdmissibleIn(const Scenario& s, const Geometry& g, const AttachmentChoice& c, std::string* why) {
  const Placed p = Place(s, g, c);
  if (p.attach_W.z() - g.ground_z < s.plan.min_height_m) {
    if (why) *why = "the attachment is lower than plan.min_height_m";
    return false;
  }
  if (!TetherClear(s, g, g.X_WB, c.p_B, p.hitch_W)) {
    if (why) *why = "the tether's line passes through the object or within plan.tether_clearance_m of it";
    return false;
  }
  if (DistanceToHull(p.robot_xy, g.footprint_W) < g.robot_radius_m + s.plan.clearance_m) {
    if (why) *why = "the robot is within plan.clearance_m of the object's footprint";
    return false;
  }
  return true;
}

bool ApartFrom(const Scenario& s, const Geometry& g, const AttachmentChoice& c, const std::vector<AttachmentChoice>& set,
               std::size_t skip) {
  const Eigen::Vector2d xy = Place(s, g, c).robot_xy;
  for (const Eigen::Vector2d& k : g.kept_robots_W)
    if ((k - xy).norm() < 2.0 * g.robot_radius_m + s.plan.clearance_m) return false;
  for (std::size_t j = 0; j < set.size(); ++j) {
    if (j == skip) continue;
    if ((Place(s, g, set[j]).robot_xy - xy).norm() < 2.0 * g.robot_radius_m + s.plan.clearance_m) return false;
    if ((set[j].p_B - c.p_B).norm() < 1e-9) return false;   // one tether per point
  }
  return true;
}

}  // namespace planning

bool Admissible(const Scenario& s, const AttachmentChoice& c, std::string* why) {
  return planning::AdmissibleIn(s, planning::GeometryOf(s), c, why);
}

double MomentArm_m(const Scenario& s) {
  if (s.plan.moment_arm_m > 0) return s.plan.moment_arm_m;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Eigen::Vector3d& v : ObjectVertices_B(s.block)) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return 0.5 * (hi - lo).norm();
}

}  // namespace tethersim
