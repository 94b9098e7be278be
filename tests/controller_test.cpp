// The controllers without the physics: the grasp controller's wrench and
// tensions from hand-made states, its modes, and each tension tracker's law.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "tethersim/control/controller_bank.h"
#include "tethersim/control/grasp_controller.h"
#include "tethersim/control/pose_target.h"
#include "tethersim/control/progress_monitor.h"
#include "tethersim/control/repositioner.h"
#include "tethersim/control/robot_limits.h"
#include "tethersim/control/tension_tracker.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {
namespace {

constexpr double kTol = 1e-9;

// The thesis's set-up with the block upright at x = 0 and control on.
constexpr const char* kThesis = R"(
name: thesis
robots:
  - {name: robot1, x_m: -0.75, heading_rad: 3.141592653589793}
  - {name: robot2, x_m: 0.80}
tethers:
  - {name: tether1, length_m: 0.7419, block_point_m: [-0.15, 0.0, 0.25], end: {type: robot, robot: robot1}}
  - {name: tether2, length_m: 0.5527, block_point_m: [0.15, 0.0, -0.25], end: {type: robot, robot: robot2}}
control:
  enabled: true
)";
Scenario Thesis(const std::vector<std::string>& sets = {}) { return LoadScenarioText(kThesis, "thesis", sets); }

// The block tilted by `angle` about +y, resting on its -x bottom edge at x = dx - 0.15.
BlockState Tilted(double angle, double dx = 0.0) {
  BlockState b{};
  b.R_WB = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()));
  b.angle_rad = angle;
  const Eigen::Vector3d pivot(-0.15 + dx, 0, 0);
  b.p_WB_m = pivot - b.R_WB * Eigen::Vector3d(-0.15, 0, -0.25);
  b.v_WB_m_s.setZero();
  b.w_WB_rad_s.setZero();
  return b;
}
BlockState Upright(double dx = 0.0) { return Tilted(0.0, dx); }

// The physics' contacts of a block resting on its whole base (4 corners) or on its -x edge (2).
std::vector<GroundContact> Corners(const BlockState& b, bool whole_base) {
  std::vector<GroundContact> out;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      if (!whole_base && sx > 0) continue;
      out.push_back({b.p_WB_m + b.R_WB * Eigen::Vector3d(0.15 * sx, 0.15 * sy, -0.25), Eigen::Vector3d::UnitZ(), 0.0, 0.0});
    }
  return out;
}

TetherReading Reading(const Eigen::Vector3d& attach, const Eigen::Vector3d& toward, double tension) {
  TetherReading r{};
  r.p_block_attach_m = attach;
  r.u_block = (toward - attach).normalized();
  r.tension_N = tension;
  return r;
}

std::vector<TetherReading> Taut(double t, double dx = 0.0) {
  const Eigen::Vector3d d(dx, 0, 0);
  return {Reading(Eigen::Vector3d(-0.15, 0, 0.5) + d, Eigen::Vector3d(-0.65, 0, 0.025) + d, t),
          Reading(Eigen::Vector3d(0.15, 0, 0) + d, Eigen::Vector3d(0.70, 0, 0.025) + d, t)};
}

// The wrench the tethers apply about the -x bottom edge's midpoint at x = dx - 0.15.
Wrench TetherWrench(const std::vector<TetherReading>& r, const Eigen::VectorXd& t, double dx = 0.0) {
  Wrench W = Wrench::Zero();
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d f = t(i) * r[static_cast<std::size_t>(i)].u_block;
    W.head<3>() += f;
    W.tail<3>() += (r[static_cast<std::size_t>(i)].p_block_attach_m - Eigen::Vector3d(-0.15 + dx, 0, 0)).cross(f);
  }
  return W;
}

const double kI = 0.1 * (0.09 + 0.25) / 3.0;   // about the edge
const double kHold = 0.1 * 9.81 * 0.15;        // gravity about the edge, upright

TEST(GraspController, TensionsProduceTheRuleWrenchAboutThePivot) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.friction_feedforward=0",
                             "control.angle_damping_N_m_s_rad=0", "control.min_tension_N=0.0001",
                             "control.pivot_friction_use=0", "control.smooth_weight=0"});
  GraspController g(s, {0, 1}, 0.01);
  const auto readings = Taut(0.5);
  const GraspCommand c = g.Update(0.0, Upright(), Corners(Upright(), true), readings);
  ASSERT_TRUE(c.engaged);
  EXPECT_FALSE(c.holding);
  // The rule by hand (T = 0.5 s): tipping toward -x is a negative rotation about +y.
  const double tau = kI * 4 * 0.5 / (0.5 * 0.5) + kHold;
  EXPECT_NEAR(c.wrench(4), -tau, kTol);
  EXPECT_NEAR(c.wrench(2), 0.1 * 9.81, kTol);   // the contacts carry the weight
  EXPECT_NEAR(c.wrench(0), 0.0, kTol);          // no translation asked
  for (int k : {1, 3, 5}) EXPECT_NEAR(c.wrench(k), 0.0, kTol);
  EXPECT_EQ(c.status, GraspStatus::kMet);
  // Frictionless support on the -x corners (the asked tilt lifts the +x ones):
  // the tethers alone give the moment about the edge and no horizontal force.
  const Wrench W = TetherWrench(readings, c.desired_N);
  EXPECT_NEAR(W(4), -tau, 1e-9);
  EXPECT_NEAR(W(0), 0.0, 1e-9);
  EXPECT_GT(c.desired_N.minCoeff(), 0.0);
}

TEST(GraspController, StaticFrictionKeepsTheMomentWithOneTetherAtItsMinimum) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.angle_damping_N_m_s_rad=0",
                             "control.pivot_friction_use=1", "block.ground_mu=1", "control.smooth_weight=0"});
  GraspController g(s, {0, 1}, 0.01);
  const auto readings = Taut(0.5);
  const GraspCommand c = g.Update(0.0, Tilted(-0.2), Corners(Tilted(-0.2), false), readings);
  EXPECT_EQ(c.status, GraspStatus::kMet);
  const Wrench W = TetherWrench(readings, c.desired_N);
  EXPECT_NEAR(W(4), c.wrench(4), 1e-9);
  // Tipping toward tether 1 with ample friction: tether 2 keeps only its
  // minimum; the horizontal force left to the edge is inside the cone.
  EXPECT_NEAR(c.desired_N(1), s.control.min_tension_N, 1e-12);
  EXPECT_GT(c.desired_N(0), s.control.min_tension_N);
  const double normal = s.block.mass_kg * s.gravity_m_s2 - W(2);
  EXPECT_LE(std::abs(W(0)), s.block.ground_mu * normal + 1e-12);
}

// The thesis's tethers on a block in pose b, pulled toward their robots.
std::vector<TetherReading> TautAt(const BlockState& b, double t) {
  return {Reading(b.p_WB_m + b.R_WB * Eigen::Vector3d(-0.15, 0, 0.25), Eigen::Vector3d(-0.75, 0, 0.025), t),
          Reading(b.p_WB_m + b.R_WB * Eigen::Vector3d(0.15, 0, -0.25), Eigen::Vector3d(0.80, 0, 0.025), t)};
}

TEST(GraspController, NearTheBalanceAngleTheTipGuardHoldsTheSupportRatherThanAskAnImpossibleSlide) {
  // At -0.5 rad, 0.04 rad before the balance angle, asked to slide 0.2 m
  // along -y, which no tether can pull: with the support sliding (friction
  // mu N against the slide) the wrench is not met; held (the edge's
  // friction cones), the tilt's balance and the asked force are.
  const std::vector<std::string> task = {"control.target_angle_rad=-0.5", "control.target_dy_m=-0.2",
                                         "control.sequence=simultaneous", "control.pretension_N=0"};
  const BlockState b = Tilted(-0.5);
  std::vector<std::string> off = task;
  off.push_back("control.tip_guard_rad=0");
  GraspController plain(Thesis(off), {0, 1}, 0.01);
  const GraspCommand p = plain.Update(0.0, b, Corners(b, false), TautAt(b, 0.5));
  EXPECT_FALSE(p.support_held);
  EXPECT_NE(p.status, GraspStatus::kMet);
  GraspController guarded(Thesis(task), {0, 1}, 0.01);
  const GraspCommand g = guarded.Update(0.0, b, Corners(b, false), TautAt(b, 0.5));
  EXPECT_TRUE(g.support_held);
  EXPECT_EQ(g.status, GraspStatus::kMet);
  // Far from the balance angle (upright on its base) the guard does nothing.
  GraspController upright(Thesis(task), {0, 1}, 0.01);
  EXPECT_FALSE(upright.Update(0.0, Upright(), Corners(Upright(), true), TautAt(Upright(), 0.5)).support_held);
}

TEST(GraspController, HoldingBeginsInsideTheSettleFractionAndEndsOutsideTheTolerance) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.settle_fraction=0.5"});
  GraspController g(s, {0, 1}, 0.01);
  auto at = [&](double t, double angle) {
    return g.Update(t, Tilted(angle), Corners(Tilted(angle), false), Taut(0.5)).holding;
  };
  EXPECT_FALSE(at(0.00, -0.42));  // inside 0.1, outside 0.05
  EXPECT_TRUE(at(0.01, -0.47));
  EXPECT_TRUE(at(0.02, -0.42));   // stays while inside the tolerance
  EXPECT_FALSE(at(0.03, -0.38));
  EXPECT_FALSE(at(0.04, -0.42));
  EXPECT_NEAR(g.mode().state().reached_s[0], 0.01, 1e-12);
}

TEST(GraspController, TranslateFirstHoldsTheSlidingTiltUntilXIsReached) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.target_dx_m=0.3", "control.friction_feedforward=0",
                             "control.angle_damping_N_m_s_rad=0", "control.angle_integral_N_m_rad_s=0",
                             "control.sequence=translate_first", "control.translate_angle_rad=-0.08"});
  GraspController g(s, {0, 1}, 0.01);
  const GraspCommand sliding = g.Update(0.0, Upright(), Corners(Upright(), true), Taut(0.5));
  EXPECT_TRUE(sliding.sliding_first);
  EXPECT_NEAR(sliding.wrench(4), -(kI * 4 * 0.08 / 0.25 + kHold), kTol);
  // x capped: damping 5 N s/m at 0.02 m/s is 0.1 N.
  EXPECT_NEAR(sliding.wrench(0), 0.1, kTol);
  const GraspCommand rotating = g.Update(0.01, Upright(0.3), Corners(Upright(0.3), true), Taut(0.5, 0.3));
  EXPECT_FALSE(rotating.sliding_first);
  EXPECT_NEAR(rotating.wrench(4), -(kI * 4 * 0.5 / 0.25 + kHold), kTol);
  // Latched: back away from x, it keeps rotating toward the target.
  EXPECT_FALSE(g.Update(0.02, Upright(), Corners(Upright(), true), Taut(0.5)).sliding_first);
}

TEST(GraspController, HoldsAgainstGravityInsideTheTolerance) {
  const Scenario s = Thesis({"control.friction_feedforward=0", "control.angle_damping_N_m_s_rad=0",
                             "control.min_tension_N=0.0001"});
  GraspController g(s, {0, 1}, 0.01);
  const GraspCommand c = g.Update(0.0, Upright(), Corners(Upright(), true), Taut(0.5));
  EXPECT_TRUE(c.holding);
  EXPECT_NEAR(c.wrench(4), -kHold, kTol);
  EXPECT_EQ(c.status, GraspStatus::kMet);
}

TEST(GraspController, AsksOnlyForPretensionUntilEveryTetherIsTaut) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.pretension_N=0.1"});
  GraspController g(s, {0, 1}, 0.01);
  auto readings = Taut(0.5);
  readings[0].tension_N = 0.0;  // tether 1 still slack
  const GraspCommand slack = g.Update(0.0, Upright(), Corners(Upright(), true), readings);
  EXPECT_FALSE(slack.engaged);
  EXPECT_EQ(slack.desired_N, Eigen::Vector2d(0.1, 0.1));
  const GraspCommand taut = g.Update(0.01, Upright(), Corners(Upright(), true), Taut(0.5));
  EXPECT_TRUE(taut.engaged);
  EXPECT_GT(taut.desired_N(0), 0.1);
}

TEST(GraspController, AWrenchOutOfReachGivesTheClosestAndSaysSo) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.state_filter_s=0"});
  GraspController g(s, {0, 1}, 0.01);
  // Both tethers pulling straight down through the pivot edge: no tipping moment.
  std::vector<TetherReading> bad = {Reading({-0.15, 0, 0.5}, {-0.15, 0, -1}, 0.5),
                                    Reading({-0.15, 0, 0.2}, {-0.15, 0, -1}, 0.5)};
  const GraspCommand c = g.Update(0.0, Upright(), Corners(Upright(), true), bad);
  EXPECT_EQ(c.status, GraspStatus::kOutOfReach);
  EXPECT_GT(c.residual_N_m, 0.1);
  EXPECT_TRUE(c.desired_N.allFinite());
  EXPECT_GE(c.desired_N.minCoeff(), s.control.min_tension_N - 1e-12);
}

TEST(GraspController, BoundsEachTetherByItsRobotsTraction) {
  const Scenario s = Thesis();
  GraspController g(s, {0, 1}, 0.01);
  const double traction = s.robot.wheel_ground_mu * s.robot.total_mass_kg() * s.gravity_m_s2;
  EXPECT_NEAR(TractionLimit_N(s.robot, s.gravity_m_s2), traction, 1e-12);
  EXPECT_NEAR(MotorLimit_N(s.robot), 4 * s.robot.max_wheel_torque_N_m / s.robot.wheel_radius_m, 1e-12);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(g.upper_N()(k), s.control.traction_use * traction, 1e-12);
}

TEST(GraspController, PathWaypointsAdvanceAfterTheirHold) {
  const Scenario s = Thesis({"control.path=[{tilt_rad: -0.5, hold_s: 0.02}, {tilt_rad: -0.3}]"});
  GraspController g(s, {0, 1}, 0.01);
  ASSERT_EQ(g.targets().size(), 2u);
  auto step = [&](double t) { return g.Update(t, Tilted(-0.5), Corners(Tilted(-0.5), false), Taut(0.5)); };
  EXPECT_EQ(step(0.00).waypoint, 0);   // holding begins at 0.00
  EXPECT_EQ(step(0.01).waypoint, 0);
  const GraspCommand next = step(0.02);   // held 0.02 s: on to the next
  EXPECT_EQ(next.waypoint, 1);
  EXPECT_NEAR(next.error.tilt_rad, 0.2, 1e-12);
}

// A block standing still inside a waypoint's tolerance but outside its settle
// band never passes the waypoint: a stall, after control.stall_window_s. At
// the last waypoint the same standstill is convergence, not a stall.
TEST(GraspController, AStandstillOutsideAWaypointsSettleBandIsAStall) {
  for (const bool last : {false, true}) {
    const Scenario s = Thesis({last ? "control.path=[{tilt_rad: -0.5}]"
                                    : "control.path=[{tilt_rad: -0.5, hold_s: 1.0}, {tilt_rad: -0.3}]"});
    // 0.07 rad short: inside the 0.1 rad tolerance, outside half of it.
    ASSERT_GT(0.07, s.control.settle_fraction * s.control.angle_tolerance_rad);
    ASSERT_LT(0.07, s.control.angle_tolerance_rad);
    GraspController g(s, {0, 1}, 0.01);
    const BlockState b = Tilted(-0.43);
    GraspCommand c;
    const int steps = static_cast<int>((s.control.stall_window_s + 1.0) / 0.01);
    for (int k = 0; k <= steps; ++k) c = g.Update(0.01 * k, b, Corners(b, false), Taut(0.5));
    EXPECT_EQ(c.waypoint, 0) << "last waypoint: " << last;
    EXPECT_FALSE(c.holding) << "last waypoint: " << last;
    EXPECT_EQ(c.stalled, !last) << "last waypoint: " << last;
  }
}

TEST(ProgressMonitor, ReportsAStallAndWhatBinds) {
  ProgressMonitor m(10.0, 0.05);
  StepLimits at_traction;
  at_traction.tether_at_limit = 1;
  at_traction.at_traction = true;
  // Falling by 10 % per 10 s: progress; then flat: a stall once the error
  // 10 s back is within 5 % of today's (4.5 / 0.95 = 4.737, reached at 5.26 s).
  for (int k = 0; k <= 100; ++k) m.Update(0.1 * k, 5.0 - 0.005 * k, false, at_traction, {"tether1", "tether2"});
  EXPECT_FALSE(m.stalled());
  for (int k = 101; k <= 300; ++k) m.Update(0.1 * k, 4.5, false, at_traction, {"tether1", "tether2"});
  EXPECT_TRUE(m.stalled());
  EXPECT_NEAR(m.first_stall_s(), 15.3, 0.06);
  EXPECT_NE(m.reason().find("tether2 at its robot's traction limit"), std::string::npos) << m.reason();
  // Holding clears it; inside the tolerance (error <= 1) there is no stall.
  m.Update(30.1, 0.5, true, {}, {"tether1", "tether2"});
  EXPECT_FALSE(m.stalled());
  for (int k = 302; k <= 500; ++k) m.Update(0.1 * k, 0.9, false, {}, {"tether1", "tether2"});
  EXPECT_FALSE(m.stalled());
}

TEST(ProgressMonitor, NamesTheMotorsWhenTheyBindBeforeTraction) {
  const Scenario grip = Thesis();
  EXPECT_STREQ(PullLimitName(grip.robot, grip.gravity_m_s2), "traction");
  // Motors that give 4 x 0.001 / r N, below mu m g.
  const Scenario weak = Thesis({"robot.max_wheel_torque_N_m=0.001"});
  EXPECT_LT(MotorLimit_N(weak.robot), TractionLimit_N(weak.robot, weak.gravity_m_s2));
  EXPECT_STREQ(PullLimitName(weak.robot, weak.gravity_m_s2), "motor torque");
  ProgressMonitor m(10.0, 0.05, PullLimitName(weak.robot, weak.gravity_m_s2));
  StepLimits at_limit;
  at_limit.tether_at_limit = 0;
  at_limit.at_traction = true;
  for (int k = 0; k <= 200; ++k) m.Update(0.1 * k, 3.0, false, at_limit, {"tether1"});
  EXPECT_NE(m.reason().find("tether1 at its robot's motor torque limit"), std::string::npos) << m.reason();
}

TrackerInput In(double desired, double measured, double speed = 0.0, double heading_error = 0.0, double yaw_rate = 0.0) {
  TrackerInput in;
  in.desired_N = desired;
  in.measured_N = measured;
  in.speed_m_s = speed;
  in.heading_error_rad = heading_error;
  in.yaw_rate_rad_s = yaw_rate;
  return in;
}

TEST(ControllerBank, ADesiredTensionFromOutsideReplacesTheGraspControllersForItsTracker) {
  const Scenario s = Thesis();
  ControllerBank bank(s);
  ControllerBank reference(s);
  const BlockState b = Upright();
  const std::vector<RobotState> robots(2, RobotState{});
  EXPECT_EQ(bank.TetherOfRobot(0), 0);
  EXPECT_EQ(bank.TetherOfRobot(1), 1);
  EXPECT_EQ(bank.TetherOfRobot(2), -1);
  bank.OverrideDesired(1, 0.8);
  const std::vector<RobotCommand> c = bank.Update(0.0, b, Corners(b, true), Taut(0.2), robots);
  const std::vector<RobotCommand> r = reference.Update(0.0, b, Corners(b, true), Taut(0.2), robots);
  EXPECT_EQ(bank.desired_N(1), 0.8);
  EXPECT_EQ(bank.desired_N(0), reference.desired_N(0));   // the other tether keeps the grasp controller's
  EXPECT_NE(reference.desired_N(1), 0.8);
  EXPECT_EQ(c[0].wheel.value, r[0].wheel.value);
  EXPECT_GT(c[1].wheel.value, r[1].wheel.value);          // asked for more, robot2 drives away harder
  bank.OverrideDesired(1, std::nullopt);
  bank.Update(0.01, b, Corners(b, true), Taut(0.2), robots);
  reference.Update(0.01, b, Corners(b, true), Taut(0.2), robots);
  EXPECT_EQ(bank.desired_N(1), reference.desired_N(1));
  EXPECT_THROW(bank.OverrideDesired(2, 0.5), std::invalid_argument);
}

TEST(TensionTracker, VelocityLawFollowsTheThesis) {
  const Scenario s = Thesis();
  TrackerConfig cfg = s.robots[0].tracker;
  cfg.type = TrackerType::kVelocity;
  cfg.error_filter_s = 0;  // no filter: the law alone
  TensionTracker t(cfg, s.robot, s.control.reposition, 0.01);
  // Too low by 0.1 N: step = K e = 0.002 m, speed = 30 x step = 0.06 m/s forward.
  WheelCommand c = t.Update(In(0.5, 0.4));
  EXPECT_FALSE(c.torque);
  EXPECT_NEAR(c.value, 30 * 0.02 * 0.1 / s.robot.wheel_radius_m, kTol);
  EXPECT_EQ(c.left, c.value);
  EXPECT_EQ(c.right, c.value);
  // Too high by 0.1 N: backward, scaled by 0.2.
  c = t.Update(In(0.5, 0.6));
  EXPECT_NEAR(c.value, -0.2 * 30 * 0.02 * 0.1 / s.robot.wheel_radius_m, kTol);
  // Inside the tolerance: stop.
  EXPECT_EQ(t.Update(In(0.5, 0.51)).value, 0.0);
  // Saturation at the wheel speed limit.
  EXPECT_EQ(t.Update(In(100.0, 0.0)).value, s.robot.max_wheel_speed_rad_s);
}

TEST(TensionTracker, SteersToKeepTheTetherBehind) {
  const Scenario s = Thesis();
  TrackerConfig cfg = s.robots[0].tracker;
  cfg.error_filter_s = 0;
  cfg.type = TrackerType::kVelocity;
  TensionTracker v(cfg, s.robot, s.control.reposition, 0.01);
  // Heading 0.2 rad to the right of the tether's line: turn left (right wheels faster).
  const WheelCommand c = v.Update(In(0.5, 0.5, 0.0, 0.2));
  const double diff = cfg.steer_gain_1_s * 0.2 * 0.5 * s.robot.track_m / s.robot.wheel_radius_m;
  EXPECT_NEAR(c.right - c.value, diff, kTol);
  EXPECT_NEAR(c.value - c.left, diff, kTol);
  cfg.type = TrackerType::kTorque;
  TensionTracker q(cfg, s.robot, s.control.reposition, 0.01);
  const WheelCommand d = q.Update(In(0.5, 0.5, 0.0, 0.2, 0.5));
  EXPECT_NEAR(d.right - d.value, cfg.steer_kp_N_m_rad * 0.2 - cfg.steer_kd_N_m_s_rad * 0.5, kTol);
  // The heading error: a robot east of its attachment facing north-east is 45 degrees left of its line.
  EXPECT_NEAR(TetherHeadingError(M_PI / 4, 0, 0, 1, 0), -M_PI / 4, 1e-12);
  EXPECT_NEAR(TetherHeadingError(-3.0, 0, 0, -1, 0), 3.0 - M_PI, 1e-12);
}

// The default torque tracker without its filter, with the given speed damping.
TrackerConfig TorqueTracker(const Scenario& s, double speed_damping_N_s_m) {
  TrackerConfig cfg = s.robots[0].tracker;
  cfg.type = TrackerType::kTorque;
  cfg.error_filter_s = 0;
  cfg.speed_damping_N_s_m = speed_damping_N_s_m;
  cfg.ki_N_m_N_s = 0;
  return cfg;
}

TEST(TensionTracker, TorqueLawIsPDWithFeedforward) {
  const Scenario s = Thesis();
  const TrackerConfig cfg = TorqueTracker(s, 0.0);
  TensionTracker t(cfg, s.robot, s.control.reposition, 0.01);
  const double r = s.robot.wheel_radius_m;
  WheelCommand c = t.Update(In(0.5, 0.4));  // first call: no rate yet
  EXPECT_TRUE(c.torque);
  EXPECT_NEAR(c.value, 0.5 * r / 4 + cfg.kp_N_m_N * 0.1, kTol);
  // The measurement rises by 0.05 N in 0.01 s: D acts on minus its rate.
  c = t.Update(In(0.5, 0.45));
  EXPECT_NEAR(c.value, 0.5 * r / 4 + cfg.kp_N_m_N * 0.05 - cfg.kd_N_m_s_N * 0.05 / 0.01, kTol);
  // A step in the desired tension does not kick the D term.
  c = t.Update(In(0.8, 0.45));
  EXPECT_NEAR(c.value, 0.8 * r / 4 + cfg.kp_N_m_N * 0.35, kTol);
  EXPECT_EQ(t.Update(In(1e3, 0.45)).value, s.robot.max_wheel_torque_N_m);
}

// The torque tracker with its integral (ki 0.005) alone: no P, no D.
TrackerConfig IntegralOnly(const Scenario& s) {
  TrackerConfig cfg = TorqueTracker(s, 0.0);
  cfg.kp_N_m_N = 0;
  cfg.kd_N_m_s_N = 0;
  cfg.ki_N_m_N_s = 0.005;
  return cfg;
}

TEST(TensionTracker, TorqueIntegralRemovesAStandingShortfallWithinItsLimit) {
  const Scenario s = Thesis();
  TrackerConfig cfg = IntegralOnly(s);
  cfg.integral_limit_N = 0.3;
  TensionTracker t(cfg, s.robot, s.control.reposition, 0.01);
  const double r = s.robot.wheel_radius_m;
  // 0.1 N short for 1 s: the integral adds ki x 0.1 N x 1 s.
  WheelCommand c;
  for (int k = 0; k < 100; ++k) c = t.Update(In(0.5, 0.4));
  EXPECT_NEAR(c.value, 0.5 * r / 4 + 0.005 * 0.1 * 1.0, kTol);
  // Inside the tolerance it holds its value.
  const double held = t.Update(In(0.5, 0.5 - 0.5 * cfg.tension_tolerance_N)).value;
  EXPECT_NEAR(held, 0.5 * r / 4 + 0.005 * 0.1 * 1.0, kTol);
  // Short for long: its pull stops at the limit (0.3 N over four wheels).
  for (int k = 0; k < 100000; ++k) c = t.Update(In(0.5, 0.4));
  EXPECT_NEAR(c.value, (0.5 + 0.3) * r / 4, kTol);
}

TEST(TensionTracker, TorqueIntegralGrowsOnlyWhileTheRobotStands) {
  const Scenario s = Thesis();
  TrackerConfig cfg = IntegralOnly(s);
  cfg.integral_speed_m_s = 0.005;
  const double r = s.robot.wheel_radius_m;
  const double hold = 0.5 * r / 4;
  // 0.1 N short while driving at 0.01 m/s, above the gate: no integral.
  TensionTracker moving(cfg, s.robot, s.control.reposition, 0.01);
  WheelCommand c;
  for (int k = 0; k < 100; ++k) c = moving.Update(In(0.5, 0.4, 0.01));
  EXPECT_NEAR(c.value, hold, kTol);
  // The same shortfall standing (0.004 m/s, below the gate): it grows, 1 s of it.
  for (int k = 0; k < 100; ++k) c = moving.Update(In(0.5, 0.4, -0.004));
  EXPECT_NEAR(c.value, hold + 0.005 * 0.1 * 1.0, kTol);
  // Without the gate it grows at any speed.
  cfg.integral_speed_m_s = 0;
  TensionTracker ungated(cfg, s.robot, s.control.reposition, 0.01);
  for (int k = 0; k < 100; ++k) c = ungated.Update(In(0.5, 0.4, 0.01));
  EXPECT_NEAR(c.value, hold + 0.005 * 0.1 * 1.0, kTol);
}

TEST(TensionTracker, TorqueSpeedDampingReducesThePullWhileDrivingAway) {
  const Scenario s = Thesis();
  TensionTracker t(TorqueTracker(s, 3.0), s.robot, s.control.reposition, 0.01);
  const double r = s.robot.wheel_radius_m;
  // At the desired tension, driving away at 0.1 m/s: 0.3 N less pull,
  // shared by the four wheels.
  const WheelCommand c = t.Update(In(0.5, 0.5, 0.1));
  EXPECT_NEAR(c.value, (0.5 - 3.0 * 0.1) * r / 4, kTol);
}

}  // namespace
}  // namespace tethersim

namespace tethersim {
namespace {

RepositionConfig Reposition() {
  RepositionConfig c = Thesis().control.reposition;
  c.enabled = true;
  c.bearing_gain_1_s = 1.0;
  c.deadband_rad = 0.05;
  c.max_speed_m_s = 0.1;
  c.max_lag_rad = 0.3;
  return c;
}

TEST(Repositioner, KeepsEachBearingInTheObjectsYawFrame) {
  Repositioner r(Reposition(), {true, false});
  const Eigen::Vector3d attach(0.1, 0.0, 0.03), hitch(0.6, 0.0, 0.03);   // bearing 0, reach 0.5 m
  r.BeginRound();
  EXPECT_EQ(r.Update(0, 0.0, attach, hitch).tangential_m_s, 0.0);   // the first call records the station
  EXPECT_EQ(r.Update(1, 0.0, attach, hitch).tangential_m_s, 0.0);
  EXPECT_EQ(r.TurnShare(), 1.0);
  // The object turned 0.2 rad, the tether did not: 0.15 rad beyond the dead
  // band, counter-clockwise at 1/s x 0.5 m x 0.15 rad.
  r.BeginRound();
  const BearingCommand c = r.Update(0, 0.2, attach, hitch);
  EXPECT_NEAR(c.error_rad, 0.2, 1e-12);
  EXPECT_NEAR(c.tangential_m_s, 0.5 * 0.15, 1e-12);
  EXPECT_NEAR(c.reach_m, 0.5, 1e-12);
  EXPECT_NEAR(r.TurnShare(), 1.0 - 0.15 / 0.25, 1e-12);
  // A robot that keeps its place (a torque tracker's) is asked nothing and does not hold the turn back.
  EXPECT_EQ(r.Update(1, 2.0, attach, hitch).tangential_m_s, 0.0);
  EXPECT_NEAR(r.TurnShare(), 1.0 - 0.15 / 0.25, 1e-12);
  // Clockwise the other way, capped at the speed limit; lagging past max_lag: no turn asked.
  r.BeginRound();
  const BearingCommand d = r.Update(0, -1.0, attach, hitch);
  EXPECT_EQ(d.tangential_m_s, -0.1);
  EXPECT_EQ(r.TurnShare(), 0.0);
  // Inside the dead band: nothing; the error wraps (a full turn on is no error).
  r.BeginRound();
  EXPECT_EQ(r.Update(0, 2.0 * M_PI + 0.04, attach, hitch).tangential_m_s, 0.0);
  EXPECT_EQ(r.TurnShare(), 1.0);
  // Off: nothing at all.
  RepositionConfig off = Reposition();
  off.enabled = false;
  Repositioner o(off, {true});
  o.Update(0, 0.0, attach, hitch);
  EXPECT_EQ(o.Update(0, 1.0, attach, hitch).tangential_m_s, 0.0);
  EXPECT_EQ(o.TurnShare(), 1.0);
}

TEST(Repositioner, TwistAboutZIsTheYawOfATiltedBlock) {
  for (double yaw : {-3.0, -1.0, 0.0, 0.7, 2.5})
    for (double tilt : {-0.5, 0.0, 0.4}) {
      const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()));
      EXPECT_NEAR(TwistAboutZ(q), yaw, 1e-12) << yaw << " " << tilt;
    }
}

TEST(PoseTarget, YawIsFollowedUnwrappedAndFarTargetsAreApproachedTheWayTheyLie) {
  YawUnwrapper u(0.0);
  double yaw = 0.0;
  for (int k = 0; k <= 80; ++k) yaw = u.Update(Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  EXPECT_NEAR(yaw, 8.0, 1e-9);   // past a full turn
  TargetPose full;
  full.R_WB = Eigen::Matrix3d::Identity();   // a full turn's orientation is the start's
  full.yaw_rad = 2.0 * M_PI;
  // From the start, a full turn is steered toward 1.5 rad at a time, counter-clockwise.
  const TargetPose near = NearerTarget(full, 0.0, 1.5);
  EXPECT_NEAR(near.yaw_rad, 1.5, 1e-12);
  const PoseError e = ComputePoseError(near, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), TiltAxis::kX);
  EXPECT_NEAR(e.yaw_rad, 1.5, 1e-12);
  // Within reach it is the target itself.
  const TargetPose last = NearerTarget(full, 2.0 * M_PI - 1.0, 1.5);
  EXPECT_EQ(last.yaw_rad, full.yaw_rad);
  EXPECT_TRUE(last.R_WB.isApprox(full.R_WB));
}

TEST(TensionTracker, RepositioningHeadsAlongTheDesiredVelocityAndYieldsToTheTension) {
  const Scenario s = Thesis();
  TrackerConfig cfg = s.robots[0].tracker;
  cfg.type = TrackerType::kVelocity;
  cfg.error_filter_s = 0;
  const RepositionConfig rp = Reposition();
  TensionTracker t(cfg, s.robot, rp, 0.01);
  // At the desired tension, asked 0.05 m/s counter-clockwise with the heading
  // still along the tether: it turns left, toward atan2(0.05, 0 + 0.02), fed
  // forward at 0.05 / 0.5 rad/s, and does not yet drive (its projection is 0).
  TrackerInput in = In(0.5, 0.5);
  in.tangential_m_s = 0.05;
  in.reach_m = 0.5;
  WheelCommand c = t.Update(in);
  const double turn = cfg.steer_gain_1_s * std::atan2(0.05, 0.02) + 0.05 / 0.5;
  EXPECT_NEAR(c.value, 0.0, 1e-12);
  EXPECT_NEAR(c.right - c.value, turn * 0.5 * s.robot.track_m / s.robot.wheel_radius_m, 1e-9);
  // Turned 1 rad to the left of its tether: it drives at the projection, 0.05 sin(1).
  in.heading_error_rad = -1.0;
  c = t.Update(in);
  EXPECT_NEAR(c.value, 0.05 * std::sin(1.0) / s.robot.wheel_radius_m, 1e-9);
  // The tension above its desired value by the tolerance and the band: the
  // tangential motion is gone, and the tracker backs off as without it.
  in.measured_N = 0.5 + cfg.tension_tolerance_N + rp.tension_band_N + 0.01;
  TrackerInput plain = in;
  plain.tangential_m_s = 0.0;
  TensionTracker u(cfg, s.robot, rp, 0.01);
  EXPECT_EQ(t.Update(in).value, u.Update(plain).value);
}

}  // namespace
}  // namespace tethersim
