// The thesis's quasi-static wrench rule (ch. 3.2): from the errors in angle
// and position to the wrench W = (F_x, F_y, tau) the contacts must apply.
#pragma once

#include <Eigen/Core>

namespace tethersim {

struct WrenchRuleParams {
  double mass_kg;          // M
  double inertia_kg_m2;    // I about the pivot
  double accel_time_s;     // T
};

struct WrenchRuleInput {
  double dx_m;               // target minus current x
  double dtheta_rad;         // target minus current angle (planar, CCW)
  double hold_torque_N_m;    // GravityHoldTorque() at the current pose
  double friction_N;         // sliding friction to add along dx (0: the thesis's rule)
};

// alpha = 4 dtheta / T^2, a = 4 dx / T^2; W = (M a + sign(dx) friction, 0,
// I alpha + hold torque). F_y = 0: drag, never lift.
Eigen::Vector3d DesiredWrench(const WrenchRuleParams& p, const WrenchRuleInput& in);

}  // namespace tethersim
