// A block on one of its edges near its balance angle: an inverted pendulum
// that gravity pushes on as it tilts. What the grasp controller needs to keep
// it from toppling: gravity's tipping stiffness about the edge, how near the
// balance angle the block is, and which way about the edge tips it further.
// World frame W (+z up); metres, radians, N m/rad. Pure computation.
#pragma once

#include <Eigen/Core>

#include "tethersim/control/object_estimate.h"

namespace tethersim {

// Gravity's tipping stiffness [N m/rad] about the line through p_edge_W along
// the unit axis_W: d(gravity's moment about it)/d(rotation about it), m g x
// the height of the centre of mass over the line; positive: gravity pushes a
// turn about the line on.
double GravityTipStiffness(double mass_kg, double gravity_m_s2, const Eigen::Vector3d& p_com_W,
                           const Eigen::Vector3d& p_edge_W, const Eigen::Vector3d& axis_W);

struct TipGuard {
  bool on_edge = false;                          // the support is an edge
  Eigen::Vector3d p_edge_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d over_W = Eigen::Vector3d::Zero();   // unit, along the edge: a turn about +over_W tilts the block further from upright
  double to_balance_rad = 0.0;   // the angle, seen along the edge, between the vertical through it and the centre of mass
  double share = 0.0;            // 1 within guard_rad of the balance angle, fading to 0 at twice it (0 off an edge)
  double k_tip_N_m_rad = 0.0;    // GravityTipStiffness about the edge
};

// guard_rad 0: share 0 (no guard).
TipGuard TipGuardFor(const ObjectEstimate& est, double mass_kg, double gravity_m_s2, double guard_rad);

}  // namespace tethersim
