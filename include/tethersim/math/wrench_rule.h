// The thesis's quasi-static wrench rule (ch. 3.2): from the errors in angle
// and position to the wrench W = (F_x, F_y, tau) the contacts must apply.
#pragma once

#include <Eigen/Core>

namespace tethersim {

struct WrenchRuleParams {
  double mass_kg;          // M
  double inertia_kg_m2;    // I about the pivot
  double accel_time_s;     // T
  double max_dx_m = 0.0;        // the x error the rule sees is capped at this (0: no cap)
  double max_dtheta_rad = 0.0;  // the angle error the rule sees is capped at this (0: no cap)
};

struct WrenchRuleInput {
  double dx_m;               // target minus current x
  double dtheta_rad;         // target minus current angle (planar, CCW)
  double hold_torque_N_m;    // GravityHoldTorque() at the current pose
  double friction_N;         // sliding friction to add along dx (0: the thesis's rule)
};

// alpha = 4 dtheta / T^2, a = 4 dx / T^2; W = (M a + sign(dx) friction, 0,
// I alpha + hold torque). F_y = 0: drag, never lift. With the caps set, dx and
// dtheta are first clamped to +-max_dx_m and +-max_dtheta_rad (far from the
// goal the rule then asks for a bounded wrench; the thesis has no cap).
Eigen::Vector3d DesiredWrench(const WrenchRuleParams& p, const WrenchRuleInput& in);

// The error cap that bounds the rule's stiffness term at damping x rate: with
// stiffness 4 inertia / T^2 (or 4 mass / T^2) and damping D, a block moving
// under the capped term alone settles at `rate`. 0 when rate or D is 0.
double ErrorCapForRate(double inertia_or_mass, double accel_time_s, double damping, double rate);

}  // namespace tethersim
