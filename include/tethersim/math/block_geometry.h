// Closed forms for a box tipping on one bottom edge (thesis Example 4 and
// original-setup.md). Planar frame: x along the pull, y up, angles CCW.
#pragma once

#include <Eigen/Core>

namespace tethersim {

// I = M ((2r)^2 + (2d)^2) / 3: a box of half-length r and half-height d about
// a bottom edge [kg m^2].
double TippingInertia(double mass_kg, double half_length_m, double half_height_m);

// The torque about the pivot [N m, CCW] that the contacts must supply to hold
// the block still against gravity: M g (c_x - p_x), from the actual positions
// of the centre of mass c and the pivot p. (The thesis writes M g d cos(theta);
// see docs/control.md.)
double GravityHoldTorque(double mass_kg, double gravity_m_s2, const Eigen::Vector2d& p_com_m,
                         const Eigen::Vector2d& p_pivot_m);

}  // namespace tethersim
