// The allocation benchmark's problems, shared with the allocation tests: n
// tethers spread around a 0.3 m box tipped on its -x edge (2 sticking edge
// contacts) or flat (4 base corners), mu 0.25 cones of 8 facets, tensions in
// [0.1, 1.4] N, a wrench that tips and slides it, smoothing against 0.3 N.
// Forces in N, moments in N m, about the pivot edge's midpoint.
#pragma once

#include <cmath>
#include <vector>

#include "tethersim/math/spatial_grasp_map.h"
#include "tethersim/math/wrench_allocation.h"

namespace tethersim {

inline AllocationProblem SpreadTethersProblem(int n, bool flat) {
  std::vector<SpatialContact> tethers;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * (i + 0.5) / n;
    SpatialContact c;
    c.p_OC = Eigen::Vector3d(0.15 + 0.15 * std::cos(a), 0.15 * std::sin(a), 0.25 + 0.2 * std::sin(3 * a));
    c.n_O = Eigen::Vector3d(std::cos(a), std::sin(a), -0.2).normalized();
    tethers.push_back(c);
  }
  std::vector<SpatialContact> ground;
  for (double sx : flat ? std::vector<double>{0.0, 0.3} : std::vector<double>{0.0})
    for (double sy : {-0.15, 0.15}) {
      SpatialContact g;
      g.model = SpatialContactModel::kFrictionCone;
      g.p_OC = Eigen::Vector3d(sx, sy, 0);
      g.mu = 0.25;
      g.facets = 8;
      ground.push_back(g);
    }
  AllocationProblem p;
  p.tethers = SpatialGraspMap(tethers);
  p.contacts = SpatialGraspMap(ground);
  p.min_N = Eigen::VectorXd::Constant(n, 0.1);
  p.max_N = Eigen::VectorXd::Constant(n, 1.4);
  p.wrench << 0.05, 0.0, 0.981, 0.0, -0.1, 0.02;
  p.previous_N = Eigen::VectorXd::Constant(n, 0.3);
  p.smooth_weight = 0.05;
  return p;
}

}  // namespace tethersim
