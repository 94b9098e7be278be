#include "tethersim/math/wrench_rule.h"

namespace tethersim {

Eigen::Vector3d DesiredWrench(const WrenchRuleParams& p, const WrenchRuleInput& in) {
  const double T2 = p.accel_time_s * p.accel_time_s;
  const double a = 4.0 * in.dx_m / T2;
  const double alpha = 4.0 * in.dtheta_rad / T2;
  const double sign = in.dx_m > 0 ? 1.0 : (in.dx_m < 0 ? -1.0 : 0.0);
  return Eigen::Vector3d(p.mass_kg * a + sign * in.friction_N, 0.0, p.inertia_kg_m2 * alpha + in.hold_torque_N_m);
}

}  // namespace tethersim
