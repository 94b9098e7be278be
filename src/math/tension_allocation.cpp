#include "tethersim/math/tension_allocation.h"

#include <algorithm>

namespace tethersim {

TensionAllocation AllocateTensions(const ContactForces& forces, int n_tethers, double min_N, double max_N,
                                   const Eigen::VectorXd& previous, const Eigen::MatrixXd* G, double torque_N_m) {
  TensionAllocation a;
  a.status = forces.status;
  a.condition = forces.condition;
  if (forces.status == ForceStatus::kSingular) {
    a.tension_N = previous.size() == n_tethers ? previous : Eigen::VectorXd::Constant(n_tethers, min_N);
    return a;
  }
  a.tension_N = forces.f.head(n_tethers);
  if (G && n_tethers >= 2 && a.tension_N.minCoeff() < min_N) {
    // Hold one tension at the minimum and give the torque to the others
    // (minimum-norm change); of the choices that leave every tension at or
    // above the minimum, take the one with the least total tension.
    const Eigen::RowVectorXd lever = G->row(2).head(n_tethers);
    const Eigen::VectorXd solved = a.tension_N;
    Eigen::VectorXd best;
    for (int fixed = 0; fixed < n_tethers; ++fixed) {
      Eigen::VectorXd t = solved;
      t(fixed) = min_N;
      double norm2 = 0.0;
      for (int i = 0; i < n_tethers; ++i)
        if (i != fixed) norm2 += lever(i) * lever(i);
      if (norm2 < 1e-12) continue;
      const double k = (torque_N_m - lever.dot(t)) / norm2;
      for (int i = 0; i < n_tethers; ++i)
        if (i != fixed) t(i) += k * lever(i);
      if (t.minCoeff() >= min_N - 1e-12 && (best.size() == 0 || t.sum() < best.sum())) best = t;
    }
    a.tension_N = best.size() ? best : Eigen::VectorXd(solved.cwiseMax(min_N));
    a.clamped = true;
  }
  for (int i = 0; i < n_tethers; ++i) {
    const double t = std::clamp(a.tension_N(i), min_N, max_N);
    if (t != a.tension_N(i)) a.clamped = true;
    a.tension_N(i) = t;
  }
  return a;
}

}  // namespace tethersim
