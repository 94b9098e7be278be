#include "tethersim/math/wrench_rule.h"

#include <algorithm>

namespace tethersim {
namespace {

double Cap(double v, double cap) { return cap > 0 ? std::clamp(v, -cap, cap) : v; }

}  // namespace

Eigen::Vector3d DesiredWrench(const WrenchRuleParams& p, const WrenchRuleInput& in) {
  const double T2 = p.accel_time_s * p.accel_time_s;
  const double a = 4.0 * Cap(in.dx_m, p.max_dx_m) / T2;
  const double alpha = 4.0 * Cap(in.dtheta_rad, p.max_dtheta_rad) / T2;
  const double sign = in.dx_m > 0 ? 1.0 : (in.dx_m < 0 ? -1.0 : 0.0);
  return Eigen::Vector3d(p.mass_kg * a + sign * in.friction_N, 0.0, p.inertia_kg_m2 * alpha + in.hold_torque_N_m);
}

double ErrorCapForRate(double inertia_or_mass, double accel_time_s, double damping, double rate) {
  if (rate <= 0 || damping <= 0) return 0.0;
  return rate * damping * accel_time_s * accel_time_s / (4.0 * inertia_or_mass);
}

}  // namespace tethersim
