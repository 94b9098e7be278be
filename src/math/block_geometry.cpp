#include "tethersim/math/block_geometry.h"

namespace tethersim {

double TippingInertia(double mass_kg, double half_length_m, double half_height_m) {
  const double a = 2.0 * half_length_m, b = 2.0 * half_height_m;
  return mass_kg * (a * a + b * b) / 3.0;
}

double GravityHoldTorque(double mass_kg, double gravity_m_s2, const Eigen::Vector2d& p_com_m,
                         const Eigen::Vector2d& p_pivot_m) {
  return mass_kg * gravity_m_s2 * (p_com_m.x() - p_pivot_m.x());
}

}  // namespace tethersim
