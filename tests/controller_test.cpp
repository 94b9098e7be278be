// The controllers without the physics: the grasp controller's wrench and
// tensions from hand-made states, and each tension tracker's law.
#include <gtest/gtest.h>

#include <cmath>

#include "tethersim/control/grasp_controller.h"
#include "tethersim/control/tension_tracker.h"
#include "tethersim/math/block_geometry.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {
namespace {

constexpr double kTol = 1e-9;

// The thesis's set-up with the block upright at x = 0, no target set.
Scenario Thesis(const std::vector<std::string>& sets = {}) {
  return LoadScenario(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/passive.yaml", sets);
}

BlockState Upright() {
  BlockState b;
  b.p_WB_m = Eigen::Vector3d(0, 0, 0.25);
  b.R_WB = Eigen::Quaterniond::Identity();
  b.angle_rad = 0;
  b.v_WB_m_s.setZero();
  b.w_WB_rad_s.setZero();
  b.p_pivot_m = Eigen::Vector3d(-0.15, 0, 0);
  return b;
}

TetherReading Reading(const Eigen::Vector3d& attach, const Eigen::Vector3d& toward, double tension) {
  TetherReading r{};
  r.p_block_attach_m = attach;
  r.u_block = (toward - attach).normalized();
  r.tension_N = tension;
  return r;
}

std::vector<TetherReading> Taut(double t) {
  return {Reading({-0.15, 0, 0.5}, {-0.65, 0, 0.025}, t), Reading({0.15, 0, 0}, {0.70, 0, 0.025}, t)};
}

TEST(GraspController, TensionsProduceTheRuleWrenchAboutThePivot) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.friction_feedforward=0",
                             "control.angle_damping_N_m_s_rad=0", "control.min_tension_N=0.0001",
                             "control.pivot_friction_use=0"});
  GraspController g(s, {0, 1}, -0.15, 0.01);
  const auto readings = Taut(0.5);
  const GraspCommand c = g.Update(Upright(), readings);
  ASSERT_TRUE(c.engaged);
  EXPECT_FALSE(c.holding);
  // Hand-computed rule: planar dtheta = +0.5 (CCW), I = M (0.3^2 + 0.5^2) / 3,
  // T = 0.5 s: tau = I 4 (0.5) / T^2 + M g r.
  const double I = 0.1 * (0.09 + 0.25) / 3.0;
  const double tau = I * 4 * 0.5 / (0.5 * 0.5) + 0.1 * 9.81 * 0.15;
  EXPECT_NEAR(c.wrench(2), tau, kTol);
  EXPECT_NEAR(c.wrench(1), 0.0, kTol);
  EXPECT_NEAR(c.wrench(0), 0.0, kTol);  // no translation asked
  // The tensions reproduce it: torques about the pivot and horizontal forces.
  double torque = 0, fx = 0;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d r = readings[i].p_block_attach_m - Eigen::Vector3d(-0.15, 0, 0);
    const Eigen::Vector3d f = c.desired_N(i) * readings[i].u_block;
    torque += r.x() * f.z() - r.z() * f.x();  // planar CCW torque
    fx += f.x();
  }
  EXPECT_NEAR(torque, tau, 1e-9);
  EXPECT_NEAR(fx, 0.0, 1e-9);
  EXPECT_GT(c.desired_N.minCoeff(), 0.0);
}

TEST(GraspController, PivotFrictionKeepsTheTorqueWithOneTetherAtItsMinimum) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.angle_damping_N_m_s_rad=0",
                             "control.pivot_friction_use=1", "block.ground_mu=1"});
  GraspController g(s, {0, 1}, -0.15, 0.01);
  const auto readings = Taut(0.5);
  const GraspCommand c = g.Update(Upright(), readings);
  ASSERT_TRUE(c.pivot_friction);
  EXPECT_EQ(c.status, ForceStatus::kOk);
  double torque = 0, fx = 0, fz = 0;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d r = readings[i].p_block_attach_m - Eigen::Vector3d(-0.15, 0, 0);
    const Eigen::Vector3d f = c.desired_N(i) * readings[i].u_block;
    torque += r.x() * f.z() - r.z() * f.x();
    fx += f.x();
    fz += f.z();
  }
  EXPECT_NEAR(torque, c.wrench(2), 1e-9);
  // Tipping toward tether 1 with ample friction: tether 2 keeps only its
  // minimum, and the horizontal force left to the pivot is inside the cone.
  EXPECT_NEAR(c.desired_N(1), s.control.min_tension_N, 1e-12);
  EXPECT_GT(c.desired_N(0), s.control.min_tension_N);
  const double normal = s.block.mass_kg * s.gravity_m_s2 - fz;
  EXPECT_LE(std::abs(fx), s.control.pivot_friction_use * s.block.ground_mu * normal + 1e-12);
}

TEST(GraspController, HoldingBeginsInsideTheSettleFractionAndEndsOutsideTheTolerance) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.settle_fraction=0.5"});
  GraspController g(s, {0, 1}, -0.15, 0.01);
  auto at = [](double angle) {
    BlockState b = Upright();
    b.angle_rad = angle;
    return b;
  };
  EXPECT_FALSE(g.Update(at(-0.42), Taut(0.5)).holding);  // inside 0.1, outside 0.05
  EXPECT_TRUE(g.Update(at(-0.47), Taut(0.5)).holding);
  EXPECT_TRUE(g.Update(at(-0.42), Taut(0.5)).holding);   // stays while inside the tolerance
  EXPECT_FALSE(g.Update(at(-0.38), Taut(0.5)).holding);
  EXPECT_FALSE(g.Update(at(-0.42), Taut(0.5)).holding);
}

TEST(GraspController, TranslateFirstHoldsTheSlidingTiltUntilXIsReached) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.target_dx_m=0.3", "control.friction_feedforward=0",
                             "control.angle_damping_N_m_s_rad=0", "control.angle_integral_N_m_rad_s=0",
                             "control.sequence=translate_first", "control.translate_angle_rad=-0.08"});
  GraspController g(s, {0, 1}, -0.15, 0.01);
  const double I = 0.1 * (0.09 + 0.25) / 3.0;
  const double hold = GravityHoldTorque(0.1, 9.81, {0, 0.25}, {-0.15, 0});
  const GraspCommand sliding = g.Update(Upright(), Taut(0.5));
  EXPECT_TRUE(sliding.sliding_first);
  EXPECT_NEAR(sliding.wrench(2), I * 4 * 0.08 / 0.25 + hold, kTol);
  // x capped: damping 5 N s/m at 0.02 m/s is 0.1 N.
  EXPECT_NEAR(sliding.wrench(0), 0.1, kTol);
  BlockState there = Upright();
  there.p_WB_m.x() += 0.3;
  const GraspCommand rotating = g.Update(there, Taut(0.5));
  EXPECT_FALSE(rotating.sliding_first);
  EXPECT_NEAR(rotating.wrench(2), I * 4 * 0.5 / 0.25 + hold, kTol);
  // Latched: back away from x, it keeps rotating toward the target.
  EXPECT_FALSE(g.Update(Upright(), Taut(0.5)).sliding_first);
}

TEST(GraspController, HoldsAgainstGravityInsideTheTolerance) {
  const Scenario s = Thesis({"control.friction_feedforward=0", "control.angle_damping_N_m_s_rad=0",
                             "control.min_tension_N=0.0001"});
  GraspController g(s, {0, 1}, -0.15, 0.01);
  const GraspCommand c = g.Update(Upright(), Taut(0.5));
  EXPECT_TRUE(c.holding);
  EXPECT_NEAR(c.wrench(2), GravityHoldTorque(0.1, 9.81, {0, 0.25}, {-0.15, 0}), kTol);
}

TEST(GraspController, AsksOnlyForPretensionUntilEveryTetherIsTaut) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.pretension_N=0.1"});
  GraspController g(s, {0, 1}, -0.15, 0.01);
  auto readings = Taut(0.5);
  readings[0].tension_N = 0.0;  // tether 1 still slack
  const GraspCommand slack = g.Update(Upright(), readings);
  EXPECT_FALSE(slack.engaged);
  EXPECT_EQ(slack.desired_N, Eigen::Vector2d(0.1, 0.1));
  const GraspCommand taut = g.Update(Upright(), Taut(0.5));
  EXPECT_TRUE(taut.engaged);
  EXPECT_GT(taut.desired_N(0), 0.1);
}

TEST(GraspController, SingularGeometryKeepsTheLastTensions) {
  const Scenario s = Thesis({"control.target_angle_rad=-0.5", "control.state_filter_s=0"});
  GraspController g(s, {0, 1}, -0.15, 0.01);
  const GraspCommand good = g.Update(Upright(), Taut(0.5));
  // Both tethers pulling straight down through the pivot: G loses rank.
  std::vector<TetherReading> bad = {Reading({-0.15, 0, 0.5}, {-0.15, 0, -1}, 0.5),
                                    Reading({-0.15, 0, 0.2}, {-0.15, 0, -1}, 0.5)};
  const GraspCommand c = g.Update(Upright(), bad);
  EXPECT_EQ(c.status, ForceStatus::kSingular);
  EXPECT_TRUE(c.desired_N.allFinite());
  EXPECT_EQ(c.desired_N, good.desired_N);
}

TEST(TensionTracker, VelocityLawFollowsTheThesis) {
  const Scenario s = Thesis();
  TrackerConfig cfg = s.robots[0].tracker;
  cfg.type = TrackerType::kVelocity;
  cfg.error_filter_s = 0;  // no filter: the law alone
  TensionTracker t(cfg, s.robot, 0.01);
  // Too low by 0.1 N: step = K e = 0.002 m, speed = 30 x step = 0.06 m/s forward.
  WheelCommand c = t.Update(0.5, 0.4);
  EXPECT_FALSE(c.torque);
  EXPECT_NEAR(c.value, 30 * 0.02 * 0.1 / s.robot.wheel_radius_m, kTol);
  // Too high by 0.1 N: backward, scaled by 0.2.
  c = t.Update(0.5, 0.6);
  EXPECT_NEAR(c.value, -0.2 * 30 * 0.02 * 0.1 / s.robot.wheel_radius_m, kTol);
  // Inside the tolerance: stop.
  EXPECT_EQ(t.Update(0.5, 0.51).value, 0.0);
  // Saturation at the wheel speed limit.
  EXPECT_EQ(t.Update(100.0, 0.0).value, s.robot.max_wheel_speed_rad_s);
}

// The default torque tracker without its filter, with the given speed damping.
TrackerConfig TorqueTracker(const Scenario& s, double speed_damping_N_s_m) {
  TrackerConfig cfg = s.robots[0].tracker;
  cfg.type = TrackerType::kTorque;
  cfg.error_filter_s = 0;
  cfg.speed_damping_N_s_m = speed_damping_N_s_m;
  return cfg;
}

TEST(TensionTracker, TorqueLawIsPDWithFeedforward) {
  const Scenario s = Thesis();
  const TrackerConfig cfg = TorqueTracker(s, 0.0);
  TensionTracker t(cfg, s.robot, 0.01);
  const double r = s.robot.wheel_radius_m;
  WheelCommand c = t.Update(0.5, 0.4);  // first call: no rate yet
  EXPECT_TRUE(c.torque);
  EXPECT_NEAR(c.value, 0.5 * r / 4 + cfg.kp_N_m_N * 0.1, kTol);
  // The measurement rises by 0.05 N in 0.01 s: D acts on minus its rate.
  c = t.Update(0.5, 0.45);
  EXPECT_NEAR(c.value, 0.5 * r / 4 + cfg.kp_N_m_N * 0.05 - cfg.kd_N_m_s_N * 0.05 / 0.01, kTol);
  // A step in the desired tension does not kick the D term.
  c = t.Update(0.8, 0.45);
  EXPECT_NEAR(c.value, 0.8 * r / 4 + cfg.kp_N_m_N * 0.35, kTol);
  EXPECT_EQ(t.Update(1e3, 0.45).value, s.robot.max_wheel_torque_N_m);
}

TEST(TensionTracker, TorqueSpeedDampingReducesThePullWhileDrivingAway) {
  const Scenario s = Thesis();
  TensionTracker t(TorqueTracker(s, 3.0), s.robot, 0.01);
  const double r = s.robot.wheel_radius_m;
  // At the desired tension, driving away at 0.1 m/s: 0.3 N less pull,
  // shared by the four wheels.
  const WheelCommand c = t.Update(0.5, 0.5, 0.1);
  EXPECT_NEAR(c.value, (0.5 - 3.0 * 0.1) * r / 4, kTol);
}

}  // namespace
}  // namespace tethersim
