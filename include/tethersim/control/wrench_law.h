// The thesis's quasi-static wrench rule (ch. 3.2) made spatial: from the pose
// error to the wrench, about the pivot in the world frame, that the tethers and
// the ground together must apply to the block. alpha = 4 e_R / T^2 (e_R the
// rotation error vector, about the pivot), a = 4 e_p / T^2 (the reference
// point's ground error); F_xy = M a, F_z = M g (the contacts carry the weight),
// tau = I_pivot alpha - (c - p) x M g. Per axis, as today's planar controller:
// damping on the rates, an integral grown inside its windows, error caps.
// Pure computation.
#pragma once

#include <Eigen/Core>

#include "tethersim/control/object_estimate.h"
#include "tethersim/control/pose_target.h"
#include "tethersim/math/spatial_force.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct WrenchLawParams {
  double mass_kg = 0.0;
  Eigen::Matrix3d inertia_com_B = Eigen::Matrix3d::Zero();  // about the centre of mass, body frame [kg m^2]
  double gravity_m_s2 = 9.81;
  double accel_time_s = 1.0;       // T
  double max_rotation_rad = 0.0;   // |e_R| the rule sees is capped at this (0: no cap)
  double max_position_m = 0.0;     // |e_p| the same
  double angle_damping_N_m_s_rad = 0.0;
  double x_damping_N_s_m = 0.0;
  double angle_integral_N_m_rad_s = 0.0;
  double x_integral_N_m_s = 0.0;
  double integral_window_rad = 0.0;
  double integral_window_m = 0.0;
  double integral_torque_limit_N_m = 0.0;
  double integral_force_limit_N = 0.0;
  // On an edge, the stiffness about it is raised to at least this x
  // gravity's tipping stiffness there (m g x the centre of mass's height
  // over the edge; 0: the rule's 4 I / T^2 alone).
  double tip_stiffness_ratio = 0.0;
  // in full while the centre of mass is within this angle of the vertical
  // through the edge (seen along it), fading to none at twice it (0: never)
  double tip_guard_rad = 0.0;
  // The angle integral acts about the pivot edge's axis (body frame, the
  // tilt's axis) and, when the tethers can turn the block, about world z; an
  // axis they cannot act on would only wind up.
  Eigen::Vector3d tilt_axis_B = Eigen::Vector3d::UnitY();
  bool integrate_yaw = true;
};

// The parameters from a scenario.
WrenchLawParams WrenchLawFromScenario(const Scenario& s);

// The error cap that bounds the rule's stiffness term at damping x rate: with
// stiffness 4 inertia / T^2 (or 4 mass / T^2) and damping D, a block moving
// under the capped term alone settles at `rate`. 0 when rate or D is 0.
double ErrorCapForRate(double inertia_or_mass, double accel_time_s, double damping, double rate);

class WrenchLaw {
 public:
  WrenchLaw(const WrenchLawParams& p, double dt_s) : p_(p), dt_s_(dt_s) {}

  // e: the error toward what the rule steers to; stiffness false: no
  // stiffness term (gravity-only holding); grow_integral: the integrals may grow.
  Wrench Update(const ObjectEstimate& est, const PoseError& e, bool stiffness, bool grow_integral);

  const Eigen::Vector3d& integral_torque_N_m() const { return integral_tau_; }
  const Eigen::Vector2d& integral_force_N() const { return integral_f_; }

 private:
  WrenchLawParams p_;
  double dt_s_;
  Eigen::Vector3d integral_tau_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d integral_f_ = Eigen::Vector2d::Zero();
};

}  // namespace tethersim
