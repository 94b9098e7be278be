#include "tethersim/control/tip_guard.h"

#include <algorithm>
#include <cmath>

namespace tethersim {

double GravityTipStiffness(double mass_kg, double gravity_m_s2, const Eigen::Vector3d& p_com_W,
                           const Eigen::Vector3d& p_edge_W, const Eigen::Vector3d& axis_W) {
  const Eigen::Vector3d r = p_com_W - p_edge_W;
  const Eigen::Vector3d weight(0.0, 0.0, -mass_kg * gravity_m_s2);
  return axis_W.dot(axis_W.cross(r).cross(weight));
}

TipGuard TipGuardFor(const ObjectEstimate& est, double mass_kg, double gravity_m_s2, double guard_rad) {
  TipGuard g;
  if (est.support.type != SupportType::kEdge || est.support.p_W.empty()) return g;
  g.on_edge = true;
  g.p_edge_W = est.support.p_W.front();
  Eigen::Vector3d a = est.support.axis_W;
  // Oriented so that a turn about it takes the body's up axis further from
  // the vertical.
  const Eigen::Vector3d up_B = est.R_WB.col(2);
  if (a.cross(up_B).z() > 0) a = -a;
  g.over_W = a;
  const Eigen::Vector3d r = est.p_com_W - g.p_edge_W;
  const Eigen::Vector3d r_perp = r - r.dot(a) * a;
  g.to_balance_rad = std::atan2(r_perp.head<2>().norm(), r_perp.z());
  g.share = guard_rad > 0 ? std::clamp(2.0 - g.to_balance_rad / guard_rad, 0.0, 1.0) : 0.0;
  g.k_tip_N_m_rad = GravityTipStiffness(mass_kg, gravity_m_s2, est.p_com_W, g.p_edge_W, a);
  return g;
}

}  // namespace tethersim
