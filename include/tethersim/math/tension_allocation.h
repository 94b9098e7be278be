// From solved contact forces to the tensions handed to the robots: clamped to
// [min, max] so that no tether is asked to push, with the reason recorded.
#pragma once

#include <Eigen/Core>

#include "tethersim/math/grasp_map.h"

namespace tethersim {

struct TensionAllocation {
  Eigen::VectorXd tension_N;   // one per tether
  ForceStatus status;          // of the solve
  bool clamped = false;        // some tension was moved into [min, max]
  double condition = 0.0;
};

// forces.f(0..n-1) are the tethers'. A singular solve keeps `previous`
// (the last good tensions, already within limits).
TensionAllocation AllocateTensions(const ContactForces& forces, int n_tethers, double min_N, double max_N,
                                   const Eigen::VectorXd& previous);

}  // namespace tethersim
