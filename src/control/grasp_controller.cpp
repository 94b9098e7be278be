#include "tethersim/control/grasp_controller.h"

#include <algorithm>
#include <cmath>

#include "tethersim/math/block_geometry.h"
#include "tethersim/math/friction_allocation.h"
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
      control_dt_s_(control_dt_s),
      sliding_first_(s.control.sequence == Sequence::kTranslateFirst) {
  rule_.mass_kg = s.block.mass_kg;
  rule_.inertia_kg_m2 = TippingInertia(s.block.mass_kg, half_m_.x(), half_m_.z());
  rule_.accel_time_s = s.control.accel_time_s;
  rule_.max_dtheta_rad = ErrorCapForRate(rule_.inertia_kg_m2, s.control.accel_time_s,
                                         s.control.angle_damping_N_m_s_rad, s.control.max_angle_rate_rad_s);
  rule_.max_dx_m = ErrorCapForRate(s.block.mass_kg, s.control.accel_time_s, s.control.x_damping_N_s_m,
                                   s.control.max_x_speed_m_s);
  direction_.assign(tethers_.size(), Eigen::Vector2d(1, 0));
  last_good_ = Eigen::VectorXd::Constant(static_cast<int>(tethers_.size()), s.control.min_tension_N);
}

template <typename T>
T GraspController::Smooth(T* state, const T& value) const {
  if (!filter_started_ || cfg_.state_filter_s <= 0) {
    *state = value;
  } else {
    *state += (control_dt_s_ / (cfg_.state_filter_s + control_dt_s_)) * (value - *state);
  }
  return *state;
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
    u = Smooth(&direction_[contacts.size()], u.normalized());
    tether_cols.push_back(static_cast<int>(contacts.size()));
    contacts.push_back({Planar(r.p_block_attach_m) - p0, TetherContactAngle(u.normalized()), ContactModel::kTether});
  }
  const double x_now = cfg_.x_reference == XReference::kCentre ? block.p_WB_m.x() : pivot.x();
  cmd.angle_error_rad = cfg_.target_angle_rad - block.angle_rad;
  cmd.x_error_m = x_target_m_ - x_now;
  // translate_first: the angle setpoint is the sliding tilt until x has
  // first come within settle_fraction of its tolerance, then the target.
  if (sliding_first_ && std::abs(cmd.x_error_m) <= cfg_.settle_fraction * cfg_.x_tolerance_m) sliding_first_ = false;
  cmd.sliding_first = sliding_first_;
  const double angle_setpoint = sliding_first_ ? cfg_.translate_angle_rad : cfg_.target_angle_rad;
  // Holding, with hysteresis: it begins once both errors are within
  // settle_fraction of their tolerances and ends when either leaves its tolerance.
  const bool was_holding = holding_;
  const double enter = was_holding ? 1.0 : cfg_.settle_fraction;
  holding_ = std::abs(cmd.angle_error_rad) <= enter * cfg_.angle_tolerance_rad &&
             std::abs(cmd.x_error_m) <= enter * cfg_.x_tolerance_m;
  cmd.holding = holding_;
  if (holding_ && !was_holding) {
    hold_angle_rad_ = block.angle_rad;
    hold_x_m_ = x_now;
  }

  // The pivot: frictionless (thesis Example 4), or, while translating with
  // friction_feedforward > 0, sliding with friction (Example 3's cone at its
  // edge), which makes the weight's normal force matter: then W_y = M g.
  const bool sliding = cfg_.friction_feedforward > 0 && !cmd.holding &&
                       std::abs(cmd.x_error_m) > cfg_.settle_fraction * cfg_.x_tolerance_m;
  const double mu = sliding ? cfg_.friction_feedforward * ground_mu_ * (cmd.x_error_m > 0 ? 1.0 : -1.0) : 0.0;
  contacts.push_back({Eigen::Vector2d::Zero(), 0.0, sliding ? ContactModel::kSliding : ContactModel::kFrictionless, mu});
  const Eigen::MatrixXd G = GraspMap(contacts);

  // What the rule steers toward: the target, except while holding in the
  // entry mode (the pose where holding began) or the gravity mode (nothing).
  WrenchRuleInput in;
  in.dx_m = cmd.x_error_m;
  in.dtheta_rad = block.angle_rad - angle_setpoint;  // planar angles are CCW
  const bool gravity_only = cmd.holding && cfg_.hold == HoldMode::kGravity;
  if (cmd.holding && cfg_.hold == HoldMode::kEntry) {
    in.dx_m = hold_x_m_ - x_now;
    in.dtheta_rad = block.angle_rad - hold_angle_rad_;
  } else if (gravity_only) {
    in.dx_m = 0.0;
    in.dtheta_rad = 0.0;
  }
  in.hold_torque_N_m = GravityHoldTorque(mass_kg_, gravity_, Planar(block.p_WB_m), p0);
  in.friction_N = 0.0;  // friction enters through the sliding pivot contact instead
  cmd.wrench = DesiredWrench(rule_, in);
  if (sliding) cmd.wrench(1) = mass_kg_ * gravity_;
  // Integral action (an extension; zero gains give the thesis's rule): it
  // grows only near the goal (inside the integral windows), once the tethers
  // are taut, and is kept (not grown) while holding against gravity alone.
  if (engaged_ && !gravity_only) {
    if (std::abs(in.dtheta_rad) <= cfg_.integral_window_rad)
      integral_tau_N_m_ = std::clamp(integral_tau_N_m_ + cfg_.angle_integral_N_m_rad_s * in.dtheta_rad * control_dt_s_,
                                     -cfg_.integral_torque_limit_N_m, cfg_.integral_torque_limit_N_m);
    if (std::abs(in.dx_m) <= cfg_.integral_window_m)
      integral_fx_N_ = std::clamp(integral_fx_N_ + cfg_.x_integral_N_m_s * in.dx_m * control_dt_s_,
                                  -cfg_.integral_force_limit_N, cfg_.integral_force_limit_N);
  }
  cmd.wrench(0) += integral_fx_N_;
  cmd.wrench(2) += integral_tau_N_m_;
  // Damping (an extension; zero gains give the thesis's rule). Planar angular
  // rate is minus the rate about world +y.
  const Eigen::Vector3d ref = cfg_.x_reference == XReference::kCentre ? block.p_WB_m : pivot;
  const double ref_vx = (block.v_WB_m_s + block.w_WB_rad_s.cross(ref - block.p_WB_m)).x();
  const double vx = Smooth(&vx_, ref_vx);
  const double planar_rate = Smooth(&rate_, -block.w_WB_rad_s.y());
  cmd.wrench(0) -= cfg_.x_damping_N_s_m * vx;
  cmd.wrench(2) -= cfg_.angle_damping_N_m_s_rad * planar_rate;
  filter_started_ = true;
  cmd.integral_tau_N_m = integral_tau_N_m_;
  cmd.integral_fx_N = integral_fx_N_;

  const ContactForces forces = SolveContactForces(G, cmd.wrench, cfg_.max_condition, tether_cols);
  // Not sliding, the pivot's static friction can take up the horizontal
  // force: the least total tension that gives the torque (one tether at its
  // minimum, the other pulling), instead of Example 4's frictionless pivot
  // where both tethers rise and fall together. Falls back to Example 4 with
  // the torque-keeping clamp when no such tensions exist.
  TensionAllocation a;
  cmd.pivot_friction = false;
  if (!sliding && cfg_.pivot_friction_use > 0 && forces.status != ForceStatus::kSingular) {
    PivotFrictionProblem pf;
    pf.tethers.resize(3, static_cast<int>(tether_cols.size()));
    for (std::size_t k = 0; k < tether_cols.size(); ++k) pf.tethers.col(static_cast<int>(k)) = G.col(tether_cols[k]);
    pf.wrench = cmd.wrench;
    pf.weight_N = mass_kg_ * gravity_;
    pf.mu = cfg_.pivot_friction_use * ground_mu_;
    pf.min_N = cfg_.min_tension_N;
    pf.max_N = cfg_.max_tension_N;
    const PivotFrictionAllocation f = AllocateWithPivotFriction(pf);
    if (f.feasible) {
      a.tension_N = f.tension_N;
      a.status = ForceStatus::kOk;
      a.condition = forces.condition;
      cmd.pivot_friction = true;
    }
  }
  if (!cmd.pivot_friction)
    a = AllocateTensions(forces, static_cast<int>(tethers_.size()), cfg_.min_tension_N, cfg_.max_tension_N, last_good_,
                         &G, cmd.wrench(2));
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
