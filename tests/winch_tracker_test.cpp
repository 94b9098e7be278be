// The winch tension tracker and the pull limits the allocation gives winches
// and robots: pure computation, no physics.
#include <gtest/gtest.h>

#include "tethersim/control/robot_limits.h"
#include "tethersim/control/winch_tracker.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {
namespace {

WinchConfig Winch() {
  WinchConfig w{};
  w.drum_radius_m = 0.01;
  w.max_torque_N_m = 0.05;
  w.max_speed_rad_s = 20.0;
  w.friction_N_m = 0.0005;
  return w;
}

TEST(WinchTracker, TorqueIsTheDesiredTensionTimesTheRadiusPlusPi) {
  WinchTrackerConfig c{};
  c.type = WinchTrackerType::kTorque;
  WinchTracker pure(c, Winch(), 0.01);
  EXPECT_TRUE(pure.Update(2.0, 1.0).torque);
  EXPECT_DOUBLE_EQ(pure.Update(2.0, 1.0).value, 0.02);   // feed-forward alone
  c.kp = 0.5;
  c.ki_1_s = 2.0;
  c.integral_limit_N = 0.3;
  WinchTracker pi(c, Winch(), 0.01);
  // First update: filter starts at the measurement; e = 1 N, integral 2 x 1 x 0.01 = 0.02 N.
  EXPECT_NEAR(pi.Update(2.0, 1.0).value, (2.0 + 0.5 + 0.02) * 0.01, 1e-15);
  for (int k = 0; k < 1000; ++k) pi.Update(2.0, 1.0);
  EXPECT_NEAR(pi.Update(2.0, 1.0).value, (2.0 + 0.5 + 0.3) * 0.01, 1e-15) << "the integral held at its limit";
  EXPECT_DOUBLE_EQ(pure.Update(100.0, 0.0).value, 0.05) << "clamped to the motor's torque";
}

TEST(WinchTracker, SpeedFollowsTheErrorAtALimitedRate) {
  WinchTrackerConfig c{};
  c.type = WinchTrackerType::kSpeed;
  c.speed_gain_rad_s_N = 20.0;
  c.max_accel_rad_s2 = 50.0;
  WinchTracker t(c, Winch(), 0.01);
  const WinchCommand first = t.Update(1.0, 0.5);   // wants 10 rad/s, may change 0.5 per update
  EXPECT_FALSE(first.torque);
  EXPECT_DOUBLE_EQ(first.value, 0.5);
  double v = first.value;
  for (int k = 0; k < 100; ++k) v = t.Update(1.0, 0.5).value;
  EXPECT_DOUBLE_EQ(v, 10.0);
  for (int k = 0; k < 100; ++k) v = t.Update(10.0, 0.0).value;
  EXPECT_DOUBLE_EQ(v, 20.0) << "clamped to the drum's speed limit";
}

TEST(AllocationLimit, WinchesByTheirMotorRobotsByTheirTraction) {
  Scenario s = LoadScenario(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/winch/mixed_rotate_translate_04.yaml");
  EXPECT_TRUE(IsControlledEnd(TetherEndType::kWinch));
  EXPECT_TRUE(IsControlledEnd(TetherEndType::kRobot));
  EXPECT_FALSE(IsControlledEnd(TetherEndType::kFixed));
  const WinchConfig& w = s.tethers[0].end.winch;
  EXPECT_DOUBLE_EQ(WinchPull_N(w), (w.max_torque_N_m - w.friction_N_m) / w.drum_radius_m);
  EXPECT_DOUBLE_EQ(AllocationLimit_N(s, 0), std::min(s.control.max_tension_N, s.control.traction_use * WinchPull_N(w)));
  EXPECT_DOUBLE_EQ(AllocationLimit_N(s, 1),
                   std::min(s.control.max_tension_N, s.control.traction_use * MaxPull_N(s.robot, s.gravity_m_s2)));
}

}  // namespace
}  // namespace tethersim
