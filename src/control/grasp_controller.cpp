#include "tethersim/control/grasp_controller.h"

#include <algorithm>
#include <cmath>

#include "tethersim/math/block_geometry.h"
#include "tethersim/math/tension_allocation.h"

namespace tethersim {
namespace {

Eigen::Vector2d Planar(const Eigen::Vector3d& v) { return Eigen::Vector2d(v.x(), v.z()); }

// The bottom edge the block rests on: the lower of its two bottom edges, the
// -x one (the thesis's) unless the +x one is lower by more than 1 mm.
Eigen::Vector3d PivotEdge(const BlockState& b, const Eigen::Vector3d& half) {
  const Eigen::Vector3d left = b.p_WB_m + b.R_WB * Eigen::Vector3d(-half.x(), 0, -half.z());
  const Eigen::Vector3d right = b.p_WB_m + b.R_WB * Eigen::Vector3d(half.x(), 0, -half.z());
  return right.z() < left.z() - 1e-3 ? right : left;
}

}  // namespace

GraspController::GraspController(const Scenario& s, std::vector<int> tethers, double x_start_m, double control_dt_s)
    : cfg_(s.control),
      mass_kg_(s.block.mass_kg),
      gravity_(s.gravity_m_s2),
      ground_mu_(s.block.ground_mu),
      half_m_(0.5 * s.block.size_m),
      tethers_(std::move(tethers)),
      x_target_m_(x_start_m + s.control.target_dx_m),
      control_dt_s_(control_dt_s) {
  rule_.mass_kg = s.block.mass_kg;
  rule_.inertia_kg_m2 = TippingInertia(s.block.mass_kg, half_m_.x(), half_m_.z());
  rule_.accel_time_s = s.control.accel_time_s;
  last_good_ = Eigen::VectorXd::Constant(static_cast<int>(tethers_.size()), s.control.min_tension_N);
}

double GraspController::ReferenceX(const Scenario& s, const BlockState& block) {
  if (s.control.x_reference == XReference::kCentre) return block.p_WB_m.x();
  return PivotEdge(block, 0.5 * s.block.size_m).x();
}

GraspCommand GraspController::Update(const BlockState& block, const std::vector<TetherReading>& readings) {
  GraspCommand cmd;
  const Eigen::Vector3d pivot = PivotEdge(block, half_m_);
  const Eigen::Vector2d p0 = Planar(pivot);

  std::vector<PlanarContact> contacts;
  std::vector<int> tether_cols;
  for (int k : tethers_) {
    const TetherReading& r = readings.at(static_cast<std::size_t>(k));
    Eigen::Vector2d u = Planar(r.u_block);
    if (u.norm() < 1e-9) u = Eigen::Vector2d(1, 0);
    tether_cols.push_back(static_cast<int>(contacts.size()));
    contacts.push_back({Planar(r.p_block_attach_m) - p0, TetherContactAngle(u.normalized()), ContactModel::kTether});
  }
  // The pivot: frictionless (thesis Example 4), or, while translating with
  // friction_feedforward > 0, sliding with friction (Example 3's cone at its
  // edge), which makes the weight's normal force matter: then W_y = M g.
  const double x_err = x_target_m_ - (cfg_.x_reference == XReference::kCentre ? block.p_WB_m.x() : pivot.x());
  const bool sliding = cfg_.friction_feedforward > 0 && std::abs(x_err) > cfg_.x_tolerance_m;
  const double mu = sliding ? cfg_.friction_feedforward * ground_mu_ * (x_err > 0 ? 1.0 : -1.0) : 0.0;
  contacts.push_back({Eigen::Vector2d::Zero(), 0.0, sliding ? ContactModel::kSliding : ContactModel::kFrictionless, mu});
  const Eigen::MatrixXd G = GraspMap(contacts);

  cmd.angle_error_rad = cfg_.target_angle_rad - block.angle_rad;
  cmd.x_error_m = x_target_m_ - (cfg_.x_reference == XReference::kCentre ? block.p_WB_m.x() : pivot.x());
  cmd.holding = std::abs(cmd.angle_error_rad) <= cfg_.angle_tolerance_rad && std::abs(cmd.x_error_m) <= cfg_.x_tolerance_m;

  WrenchRuleInput in;
  // Holding keeps the block where it is: with hold_pose, against the pose at
  // which holding began; otherwise (the thesis) against gravity alone.
  const double x_now = cfg_.x_reference == XReference::kCentre ? block.p_WB_m.x() : pivot.x();
  if (cmd.holding && !was_holding_) {
    hold_angle_rad_ = block.angle_rad;
    hold_x_m_ = x_now;
  }
  was_holding_ = cmd.holding;
  if (cmd.holding) {
    in.dx_m = cfg_.hold_pose ? hold_x_m_ - x_now : 0.0;
    in.dtheta_rad = cfg_.hold_pose ? -(hold_angle_rad_ - block.angle_rad) : 0.0;
  } else {
    in.dx_m = cmd.x_error_m;
    in.dtheta_rad = -cmd.angle_error_rad;  // planar angles are CCW
  }
  in.hold_torque_N_m = GravityHoldTorque(mass_kg_, gravity_, Planar(block.p_WB_m), p0);
  in.friction_N = 0.0;  // friction enters through the sliding pivot contact instead
  cmd.wrench = DesiredWrench(rule_, in);
  if (sliding) cmd.wrench(1) = mass_kg_ * gravity_;
  // Integral action (an extension; zero gains give the thesis's rule): it
  // grows while the block is away from the goal and is kept while holding.
  if (!cmd.holding) {
    integral_tau_N_m_ = std::clamp(integral_tau_N_m_ + cfg_.angle_integral_N_m_rad_s * in.dtheta_rad * control_dt_s_,
                                   -cfg_.integral_torque_limit_N_m, cfg_.integral_torque_limit_N_m);
    integral_fx_N_ = std::clamp(integral_fx_N_ + cfg_.x_integral_N_m_s * in.dx_m * control_dt_s_,
                                -cfg_.integral_force_limit_N, cfg_.integral_force_limit_N);
  }
  cmd.wrench(0) += integral_fx_N_;
  cmd.wrench(2) += integral_tau_N_m_;
  // Damping (an extension; zero gains give the thesis's rule). Planar angular
  // rate is minus the rate about world +y.
  const Eigen::Vector3d ref = cfg_.x_reference == XReference::kCentre ? block.p_WB_m : pivot;
  const double ref_vx = (block.v_WB_m_s + block.w_WB_rad_s.cross(ref - block.p_WB_m)).x();
  cmd.wrench(0) -= cfg_.x_damping_N_s_m * ref_vx;
  cmd.wrench(2) -= cfg_.angle_damping_N_m_s_rad * (-block.w_WB_rad_s.y());
  cmd.integral_tau_N_m = integral_tau_N_m_;
  cmd.integral_fx_N = integral_fx_N_;

  const ContactForces forces = SolveContactForces(G, cmd.wrench, cfg_.max_condition, tether_cols);
  const TensionAllocation a = AllocateTensions(forces, static_cast<int>(tethers_.size()), cfg_.min_tension_N,
                                               cfg_.max_tension_N, last_good_, &G, cmd.wrench(2));
  cmd.desired_N = a.tension_N;
  // Take-up: a slack tether transmits nothing, so pulling on the others
  // alone would drag the block. Ask each for the pretension until all are taut.
  if (!engaged_) {
    engaged_ = true;
    for (int k : tethers_)
      if (readings.at(static_cast<std::size_t>(k)).tension_N < cfg_.pretension_N) engaged_ = false;
  }
  cmd.engaged = engaged_;
  if (!engaged_) cmd.desired_N.setConstant(cfg_.pretension_N);
  cmd.status = a.status;
  cmd.clamped = a.clamped;
  cmd.condition = a.condition;
  if (a.status != ForceStatus::kSingular) last_good_ = a.tension_N;
  return cmd;
}

}  // namespace tethersim
