#include "tethersim/math/tension_allocation.h"

#include <algorithm>

namespace tethersim {

TensionAllocation AllocateTensions(const ContactForces& forces, int n_tethers, double min_N, double max_N,
                                   const Eigen::VectorXd& previous) {
  TensionAllocation a;
  a.status = forces.status;
  a.condition = forces.condition;
  if (forces.status == ForceStatus::kSingular) {
    a.tension_N = previous.size() == n_tethers ? previous : Eigen::VectorXd::Constant(n_tethers, min_N);
    return a;
  }
  a.tension_N = forces.f.head(n_tethers);
  for (int i = 0; i < n_tethers; ++i) {
    const double t = std::clamp(a.tension_N(i), min_N, max_N);
    if (t != a.tension_N(i)) a.clamped = true;
    a.tension_N(i) = t;
  }
  return a;
}

}  // namespace tethersim
