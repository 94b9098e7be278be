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

// The thesis's set-up with the block upright at x = 0.
Scenario Thesis(const std::vector<std::string>& sets = {}) { return LoadScenario("", sets); }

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
                             "control.angle_damping_N_m_s_rad=0", "control.min_tension_N=0.0001"});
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
  const Scenario s = Thesis({"control.target_angle_rad=-0.5"});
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

TEST(TensionTracker, TorqueLawIsPDWithFeedforward) {
  const Scenario s = Thesis();
  TrackerConfig cfg = s.robots[0].tracker;
  cfg.type = TrackerType::kTorque;
  cfg.error_filter_s = 0;
  TensionTracker t(cfg, s.robot, 0.01);
  const double r = s.robot.wheel_radius_m;
  WheelCommand c = t.Update(0.5, 0.4);  // first call: de from 0 to 0.1
  EXPECT_TRUE(c.torque);
  EXPECT_NEAR(c.value, 0.5 * r / 4 + cfg.kp_N_m_N * 0.1 + cfg.kd_N_m_s_N * 0.1 / 0.01, kTol);
  c = t.Update(0.5, 0.4);  // steady error: no derivative
  EXPECT_NEAR(c.value, 0.5 * r / 4 + cfg.kp_N_m_N * 0.1, kTol);
  EXPECT_EQ(t.Update(1e3, 0.0).value, s.robot.max_wheel_torque_N_m);
}

}  // namespace
}  // namespace tethersim
