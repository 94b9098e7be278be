#include "tethersim/control/grasp_controller.h"

#include <algorithm>
#include <cmath>

#include "tethersim/control/allocation_solver.h"
#include "tethersim/control/ground_contacts.h"
#include "tethersim/control/repositioner.h"
#include "tethersim/control/robot_limits.h"
#include "tethersim/control/tip_guard.h"
#include "tethersim/control/task_feasibility.h"
#include "tethersim/math/spatial_grasp_map.h"
#include "tethersim/scenario/initial_pose.h"
#include "tethersim/scenario/object_geometry.h"

namespace tethersim {

namespace {

// The rule's parameters, the yaw integral only where the tethers can turn the
// block from its start (tethersim analyze).
WrenchLawParams LawFor(const Scenario& s) {
  WrenchLawParams p = WrenchLawFromScenario(s);
  p.integrate_yaw = false;
  for (const MotionMargin& m : AnalyzeTask(s).motions)
    if ((m.kind == Motion::kTurnPlusZ || m.kind == Motion::kTurnMinusZ) && m.feasible) p.integrate_yaw = true;
  return p;
}

}  // namespace

GraspController::GraspController(const Scenario& s, std::vector<int> tethers, double control_dt_s)
    : s_(s),
      cfg_(s.control),
      tethers_(std::move(tethers)),
      roll_r_m_(RollingRadius(s.block, TiltAxis_B(s.control.tilt_axis))),
      estimator_(PivotPoint_B(s), ReferencePoint_B(s), s.control.state_filter_s, control_dt_s, s.control.contact_gap_m,
                 roll_r_m_),
      mode_(s.control, std::max<int>(1, static_cast<int>(s.control.path.size()))),
      law_(LawFor(s), control_dt_s),
      progress_(s.control.stall_window_s, s.control.stall_progress, PullLimitName(s.robot, s.gravity_m_s2)),
      yaw_(s.block.yaw_rad) {
  const int n = static_cast<int>(tethers_.size());
  upper_N_ = Eigen::VectorXd::Constant(n, cfg_.max_tension_N);
  traction_bound_.assign(static_cast<std::size_t>(n), false);
  for (int k = 0; k < n; ++k) {
    const int i = tethers_[static_cast<std::size_t>(k)];
    names_.push_back(s.tethers[static_cast<std::size_t>(i)].name);
    upper_N_(k) = AllocationLimit_N(s, i);
    traction_bound_[static_cast<std::size_t>(k)] = upper_N_(k) < cfg_.max_tension_N;
    const TetherEnd& e = s.tethers[static_cast<std::size_t>(i)].end;
    const PullLimit limit = EndPullLimit(s, e);
    const std::string whose = e.type == TetherEndType::kWinch ? "its winch's robot's " : "its robot's ";
    pull_limit_.push_back(limit == PullLimit::kWinchTorque ? "its winch's motor torque" : whose + PullLimitText(limit));
  }
  const Eigen::Isometry3d X0 = InitialBlockPose(s);
  targets_ = ControlTargets(cfg_, s.block.yaw_rad, (X0 * ReferencePoint_B(s)).head<2>());
  last_N_ = Eigen::VectorXd::Constant(n, cfg_.min_tension_N);
}

GraspStatus GraspController::Classify(const WrenchAllocation& a, const AllocationProblem& p,
                                      const std::vector<SpatialContact>& ground) const {
  if (a.status == AllocationStatus::kOk) return GraspStatus::kMet;
  if (a.status == AllocationStatus::kFailed) return GraspStatus::kFailed;
  // Is the wrench within reach at all? The same tethers and bounds and the
  // same support points (those the motion lifts stay lifted), each with the
  // ground's whole friction cone instead of its mode's share (a sliding
  // point's friction anywhere in the cone, not exactly mu N against the slide).
  std::vector<SpatialContact> cones = ground;
  for (SpatialContact& c : cones) {
    c.model = s_.block.ground_mu > 0 ? SpatialContactModel::kFrictionCone : SpatialContactModel::kFrictionless;
    c.mu = s_.block.ground_mu;
    c.facets = cfg_.friction_facets;
  }
  AllocationProblem reach = p;
  reach.contacts = cones.empty() ? Eigen::MatrixXd(6, 0) : SpatialGraspMap(cones);
  reach.previous_N.resize(0);
  reach.smooth_weight = 0.0;
  return AllocateWrench(reach).status == AllocationStatus::kOk ? GraspStatus::kWithinReach : GraspStatus::kOutOfReach;
}

TargetPose GraspController::Setpoint(const TargetPose& target, const ObjectEstimate& est, bool* stiffness) {
  const ModeState& m = mode_.state();
  *stiffness = true;
  if (m.holding && !was_holding_) {
    hold_pose_.R_WB = est.R_WB;
    hold_pose_.p_ref_xy = est.p_ref_W.head<2>();
  }
  was_holding_ = m.holding;
  if (m.holding && cfg_.hold == HoldMode::kEntry) return hold_pose_;
  if (m.holding && cfg_.hold == HoldMode::kGravity) *stiffness = false;
  TargetPose sp = target;
  if (m.sliding_first) {
    // The target's yaw with the sliding tilt.
    const double yaw = std::atan2(target.R_WB(1, 0), target.R_WB(0, 0));
    sp.R_WB = TiltedOrientation(yaw, cfg_.tilt_axis, cfg_.translate_angle_rad);
  }
  if (turn_share_ < 1.0) {
    // Only this share of the turn still to go: the setpoint turned back about z toward the object's yaw now.
    const double now = TwistAboutZ(Eigen::Quaterniond(est.R_WB));
    const double to_go = std::remainder(TwistAboutZ(Eigen::Quaterniond(sp.R_WB)) - now, 2.0 * M_PI);
    sp.R_WB = Eigen::AngleAxisd(-(1.0 - turn_share_) * to_go, Eigen::Vector3d::UnitZ()).toRotationMatrix() * sp.R_WB;
  }
  return sp;
}

AllocationProblem GraspController::Problem(const ObjectEstimate& est, const GraspCommand& cmd, bool hold_support,
                                           std::vector<SpatialContact>* ground_out) const {
  std::vector<SpatialContact> tethers;
  for (const TetherEstimate& t : est.tethers) {
    SpatialContact c;
    c.model = SpatialContactModel::kTether;
    c.p_OC = t.p_attach_W - est.p_pivot_W;
    c.n_O = t.u_W;
    tethers.push_back(c);
  }
  // The motion asked, beyond the settle bands: it decides which support
  // points lift off, slide or stick.
  const double settle = cfg_.settle_fraction;
  MotionIntent motion;
  motion.turn_centre_xy = est.p_ref_W.head<2>();
  if (!cmd.holding) {
    const Eigen::Vector3d rot = cmd.error.rotation_W;
    if (rot.norm() > settle * cfg_.angle_tolerance_rad) motion.rotation_W = rot;
    if (cfg_.friction_feedforward > 0 && !hold_support) {
      // A body that rolls as it tilts covers that part of the way without sliding.
      Eigen::Vector2d slide = cmd.error.position_xy;
      if (roll_r_m_ > 0) {
        const Eigen::Vector3d axis = est.R_WB * TiltAxis_B(cfg_.tilt_axis);
        slide -= roll_r_m_ * rot.dot(axis) * axis.cross(Eigen::Vector3d::UnitZ()).head<2>();
      }
      if (slide.norm() > settle * cfg_.x_tolerance_m) motion.slide_xy = slide;
      if (std::abs(cmd.error.yaw_rad) > settle * cfg_.angle_tolerance_rad) motion.yaw_slide_rad = cmd.error.yaw_rad;
    }
  }
  GroundContactParams gp;
  gp.mu_stick = cfg_.pivot_friction_use * s_.block.ground_mu;
  gp.mu_slide = cfg_.friction_feedforward * s_.block.ground_mu;
  gp.facets = cfg_.friction_facets;
  gp.lift_m = cfg_.contact_gap_m;
  const std::vector<SpatialContact> ground = GroundContacts(est.support, est.p_pivot_W, motion, gp);
  *ground_out = ground;

  AllocationProblem p;
  p.solver = ToLpSolver(cfg_.lp_solver);
  p.tethers = SpatialGraspMap(tethers);
  p.contacts = ground.empty() ? Eigen::MatrixXd(6, 0) : SpatialGraspMap(ground);
  p.min_N = Eigen::VectorXd::Constant(static_cast<int>(tethers.size()), cfg_.min_tension_N);
  p.max_N = upper_N_;
  p.wrench = cmd.wrench;
  if (cmd.engaged) p.previous_N = last_N_;
  p.smooth_weight = cfg_.smooth_weight;
  p.residual_weight << Eigen::Vector3d::Constant(cfg_.residual_force_weight),
      Eigen::Vector3d::Constant(cfg_.residual_moment_weight);
  return p;
}

GraspCommand GraspController::Update(double t_s, const BlockState& block, const std::vector<GroundContact>& contacts,
                                     const std::vector<TetherReading>& readings) {
  std::vector<const TetherReading*> mine;
  bool all_taut = true;
  for (int k : tethers_) {
    mine.push_back(&readings.at(static_cast<std::size_t>(k)));
    all_taut = all_taut && mine.back()->tension_N >= cfg_.pretension_N;
  }
  const ObjectEstimate& est = estimator_.Update(block, contacts, mine);

  GraspCommand cmd;
  const double yaw_now = yaw_.Update(est.R_WB);
  const int before = mode_.state().waypoint;
  mode_.Update(t_s,
               ComputePoseError(NearerTarget(targets_[static_cast<std::size_t>(before)], yaw_now, cfg_.max_turn_step_rad),
                                est.R_WB, est.p_ref_W, cfg_.tilt_axis),
               all_taut, targets_[static_cast<std::size_t>(before)].hold_s);
  const ModeState& m = mode_.state();
  const TargetPose target = NearerTarget(targets_[static_cast<std::size_t>(m.waypoint)], yaw_now, cfg_.max_turn_step_rad);
  cmd.error = ComputePoseError(target, est.R_WB, est.p_ref_W, cfg_.tilt_axis);
  cmd.holding = m.holding;
  cmd.engaged = m.engaged;
  cmd.sliding_first = m.sliding_first;
  cmd.waypoint = m.waypoint;

  bool stiffness = true;
  const TargetPose sp = Setpoint(target, est, &stiffness);
  const PoseError e_rule = ComputePoseError(sp, est.R_WB, est.p_ref_W, cfg_.tilt_axis);
  cmd.wrench = law_.Update(est, e_rule, stiffness, m.engaged && stiffness);

  std::vector<SpatialContact> ground;
  AllocationProblem problem = Problem(est, cmd, false, &ground);
  WrenchAllocation a = AllocateWrench(problem);
  // The tip guard: within control.tip_guard_rad of the balance angle the
  // tilt comes first. A slide or a turn of the support that the tethers
  // cannot pay for without a residual is not asked; the support is held
  // where it is and the tilt balanced. A body that rolls (a lying
  // cylinder) has no balance angle.
  // (A held support changes the problem only where a slide may be asked.)
  const bool may_slide = cfg_.friction_feedforward > 0 && !cmd.holding;
  if (a.status != AllocationStatus::kOk && may_slide && roll_r_m_ <= 0 &&
      TipGuardFor(est, s_.block.mass_kg, s_.gravity_m_s2, cfg_.tip_guard_rad).share >= 1.0) {
    std::vector<SpatialContact> held_ground;
    AllocationProblem held = Problem(est, cmd, true, &held_ground);
    WrenchAllocation b = AllocateWrench(held);
    if (b.status != AllocationStatus::kFailed) {
      problem = std::move(held);
      ground = std::move(held_ground);
      a = std::move(b);
      cmd.support_held = true;
    }
  }
  cmd.status = Classify(a, problem, ground);
  cmd.residual_N = a.force_residual_N;
  cmd.residual_N_m = a.moment_residual_N_m;
  cmd.ground_contacts = static_cast<int>(est.support.p_W.size());
  cmd.desired_N = a.tension_N;
  if (a.status != AllocationStatus::kFailed) last_N_ = a.tension_N;
  // Take-up: a slack tether transmits nothing, so pulling on the others alone
  // would drag the block. Ask each for the pretension until all are taut.
  if (!m.engaged) cmd.desired_N.setConstant(cfg_.pretension_N);

  StepLimits lim;
  lim.infeasible = cmd.status == GraspStatus::kOutOfReach || cmd.status == GraspStatus::kFailed;
  lim.residual_N = a.force_residual_N;
  if (!a.at_max.empty()) {
    lim.tether_at_limit = a.at_max.front();
    lim.at_traction = traction_bound_[static_cast<std::size_t>(lim.tether_at_limit)];
    lim.pull_limit = pull_limit_[static_cast<std::size_t>(lim.tether_at_limit)];
  }
  // Progress toward what the rule steers to now (the sliding tilt while
  // translating first), not the final pose, whose rotation error stays put
  // while the block slides; in units of the band the block must enter, the
  // tolerances at the last waypoint and settle_fraction of them before it
  // (a waypoint is passed only once held inside that band).
  const double band = mode_.last_waypoint() ? 1.0 : cfg_.settle_fraction;
  const double scaled = std::max(e_rule.rotation_W.norm() / cfg_.angle_tolerance_rad,
                                 e_rule.position_xy.norm() / cfg_.x_tolerance_m) /
                        band;
  progress_.Update(t_s, scaled, m.holding || !m.engaged, lim, names_);
  cmd.stalled = progress_.stalled();
  return cmd;
}

}  // namespace tethersim
