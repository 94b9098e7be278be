// The attachment planner's candidate choices (attachment_candidates.h): the
// grid of robot distances, the neighbours of each candidate, and the naive
// evenly spaced set (EvenlySpaced, control/attachment_planner.h). Body frame
// B (origin at the centre of mass), world frame W at the start; metres, radians.
#include "control/attachment_candidates.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "control/planner_geometry.h"

namespace tethersim {
namespace planning {

std::vector<double> Distances(const PlanConfig& p) {
  std::vector<double> d;
  const int n = p.robot_distance_steps;
  for (int k = 0; k < n; ++k)
    d.push_back(n == 1 ? p.robot_distance_min_m
                       : p.robot_distance_min_m + (p.robot_distance_max_m - p.robot_distance_min_m) * k / (n - 1));
  return d;
}

// Candidates close to each other: attachments within plan.neighbour_spacings
// grid spacings, the direction within one step and the distance within one step.
std::vector<std::vector<int>> Neighbours(const Scenario& s, const std::vector<AttachmentChoice>& cands) {
  const double da = kTwoPi / s.plan.azimuths + 1e-9;
  const double dd = s.plan.robot_distance_steps > 1
                        ? (s.plan.robot_distance_max_m - s.plan.robot_distance_min_m) / (s.plan.robot_distance_steps - 1) + 1e-9
                        : 0.0;
  std::vector<std::vector<int>> nb(cands.size());
  for (std::size_t i = 0; i < cands.size(); ++i)
    for (std::size_t j = 0; j < cands.size(); ++j)
      if (i != j && (cands[i].p_B - cands[j].p_B).norm() <= s.plan.neighbour_spacings * s.plan.surface_spacing_m &&
          std::abs(std::remainder(cands[i].azimuth_rad - cands[j].azimuth_rad, kTwoPi)) <= da &&
          std::abs(cands[i].distance_m - cands[j].distance_m) <= dd)
        nb[i].push_back(static_cast<int>(j));
  return nb;
}

}  // namespace planning

using planning::kTwoPi;

std::vector<AttachmentChoice> EvenlySpaced(const Scenario& s, int n) {
  const planning::Geometry g = planning::GeometryOf(s);
  const std::vector<double> d = planning::Distances(s.plan);
  const double reach = 2.0 * g.reach_m + 1.0;
  const Eigen::Isometry3d X_BW = g.X_WB.inverse();
  std::vector<AttachmentChoice> out;
  for (int k = 0; k < n; ++k) {
    AttachmentChoice c;
    c.azimuth_rad = std::remainder(s.block.yaw_rad + kTwoPi * k / n, kTwoPi);
    const Eigen::Vector3d o = g.X_WB.translation();
    const Eigen::Vector3d dir(std::cos(c.azimuth_rad), std::sin(c.azimuth_rad), 0.0);
    // From outside inward to the first point in the solid, then bisected.
    double outside = reach, inside = -1.0;
    const int steps = 2000;
    for (int j = steps; j >= 0; --j) {
      const double t = reach * j / steps;
      if (planning::InParts(g.parts_B, X_BW * (o + t * dir), 0.0)) {
        inside = t;
        outside = reach * (j + 1) / steps;
        break;
      }
    }
    if (inside >= 0.0) {
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (inside + outside);
        (planning::InParts(g.parts_B, X_BW * (o + mid * dir), 0.0) ? inside : outside) = mid;
      }
      c.p_B = X_BW * (o + inside * dir);
    } else {
      // The ray misses the solid (its centre of mass lies outside it, as an
      // L's can): the surface point nearest the ray's direction and height.
      double best = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& p_B : SurfacePoints_B(s.block, s.plan.surface_spacing_m)) {
        const Eigen::Vector3d p = g.X_WB * p_B - o;
        const double off = std::abs(std::remainder(std::atan2(p.y(), p.x()) - c.azimuth_rad, kTwoPi)) +
                           std::abs(p.z()) / g.reach_m;
        if (off < best) {
          best = off;
          c.p_B = p_B;
        }
      }
    }
    c.distance_m = d[d.size() / 2];
    out.push_back(c);
  }
  return out;
}

}  // namespace tethersim
