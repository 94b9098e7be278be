// From solved contact forces to the tensions handed to the robots: clamped to
// [min, max] so that no tether is asked to push, with the reason recorded.
#pragma once

#include <Eigen/Core>

#include "tethersim/math/grasp_map.h"

namespace tethersim {

struct TensionAllocation {
  Eigen::VectorXd tension_N;   // one per tether
  ForceStatus status = ForceStatus::kOk;  // of the solve
  bool clamped = false;        // some tension was moved into [min, max]
  double condition = 0.0;
};

// forces.f(0..n-1) are the tethers'. A singular solve keeps `previous`
// (the last good tensions, already within limits). A tension below min_N is
// raised to it and, when G is given, the other tensions are re-solved so that
// the torque (row 2 of G, columns 0..n-1) is kept; the force left over is
// the ground friction's at the pivot, which the frictionless model ignores.
TensionAllocation AllocateTensions(const ContactForces& forces, int n_tethers, double min_N, double max_N,
                                   const Eigen::VectorXd& previous, const Eigen::MatrixXd* G = nullptr,
                                   double torque_N_m = 0.0);

}  // namespace tethersim
