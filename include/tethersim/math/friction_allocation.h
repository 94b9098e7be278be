// Tension allocation with a static-friction pivot (thesis Example 3's
// frictional point contact at the pivot edge): the least total tension that
// gives the desired torque exactly while the pivot's friction, within a
// usable coefficient, takes up the horizontal force the tethers leave. Pure
// Eigen, planar, about the pivot; forces in N, torques in N m.
#pragma once

#include <Eigen/Core>

namespace tethersim {

struct PivotFrictionProblem {
  Eigen::MatrixXd tethers;   // 3 x n: each tether's wrench (f_x, f_y, tau) per N of tension
  Eigen::Vector3d wrench;    // W = (F_x, F_y, tau) the contacts must apply (F_y without the weight)
  double weight_N = 0.0;     // the block's weight, pressing the pivot down
  double mu = 0.0;           // usable friction coefficient at the pivot (>= 0)
  double min_N = 0.0;        // every tension within [min_N, max_N]
  double max_N = 0.0;
};

struct PivotFrictionAllocation {
  bool feasible = false;     // false: no tensions meet every constraint (tension_N is then empty)
  Eigen::VectorXd tension_N;
  double friction_N = 0.0;   // the pivot's horizontal force (+x)
  double normal_N = 0.0;     // the pivot's normal force, weight included
};

// Minimises the sum of the tensions subject to: the torque row met exactly,
// min_N <= t <= max_N, the pivot's normal force N >= 0 and its friction
// |f_t| <= mu N, where (f_t, N - weight) = W_xy - sum t_i tethers_xy(i).
// A linear programme solved exactly by visiting its vertices (fine for the
// few tethers of a grasp); ties go to the first vertex found.
PivotFrictionAllocation AllocateWithPivotFriction(const PivotFrictionProblem& p);

}  // namespace tethersim
