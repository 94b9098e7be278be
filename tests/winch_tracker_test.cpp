// The winch tension tracker and the pull limits the allocation gives winches
// and robots: pure computation, no physics.
#include <gtest/gtest.h>

#include "tethersim/control/robot_limits.h"
#include "tethersim/control/station_keeping.h"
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

TEST(AllocationLimit, AWinchOnARobotByTheSmallerOfWinchAndTraction) {
  Scenario s = LoadScenario(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/winch/rotate_on_robots.yaml");
  const TetherEnd& e = s.tethers[0].end;
  ASSERT_GE(e.robot_index, 0);
  const RobotModel carrier = CarryingWinch(s.robot, e.winch);
  EXPECT_DOUBLE_EQ(carrier.total_mass_kg(), s.robot.total_mass_kg() + e.winch.mount_mass_kg);
  EXPECT_DOUBLE_EQ(EndPull_N(s, e), std::min(WinchPull_N(e.winch), MaxPull_N(carrier, s.gravity_m_s2)));
  EXPECT_LT(EndPull_N(s, e), WinchPull_N(e.winch)) << "the default robot's traction is the smaller";
  EXPECT_EQ(EndPullLimit(s, e), PullLimit::kTraction);
  EXPECT_STREQ(PullLimitText(EndPullLimit(s, e)), "traction");
  // Mounted on no robot, the same winch is bound by its motor alone.
  TetherEnd fixed = e;
  fixed.robot_index = -1;
  EXPECT_DOUBLE_EQ(EndPull_N(s, fixed), WinchPull_N(e.winch));
  EXPECT_EQ(EndPullLimit(s, fixed), PullLimit::kWinchTorque);
}

RobotState At(double x, double y, double heading) {
  RobotState r{};
  r.p_m = Eigen::Vector3d(x, y, 0.025);
  r.heading_rad = heading;
  return r;
}

TEST(StationKeeper, DrivesBackToWhereItStarted) {
  Scenario s = LoadScenario(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/winch/rotate_on_robots.yaml");
  const StationKeepingConfig c{2.0, 3.0};
  const RobotModel& m = s.robot;
  const StationKeeper k(c, m, Eigen::Vector2d(0.8, 0.0), M_PI);
  const WheelCommand home = k.Update(At(0.8, 0.0, M_PI));
  EXPECT_FALSE(home.torque);
  EXPECT_DOUBLE_EQ(home.left, 0.0);
  EXPECT_DOUBLE_EQ(home.right, 0.0);
  // Facing -x and pulled 1 cm toward -x (forward): it backs up at 2 x 1 cm/s.
  const WheelCommand ahead = k.Update(At(0.79, 0.0, M_PI));
  EXPECT_NEAR(ahead.value, -2.0 * 0.01 / m.wheel_radius_m, 1e-12);
  EXPECT_DOUBLE_EQ(ahead.left, ahead.right);
  // Sideways displacement is not along its heading: it cannot drive it back.
  EXPECT_NEAR(k.Update(At(0.8, 0.05, M_PI)).value, 0.0, 1e-12);
  // Turned clockwise by 0.1 rad: it turns back counter-clockwise (right side faster).
  const WheelCommand turned = k.Update(At(0.8, 0.0, M_PI - 0.1));
  EXPECT_NEAR(turned.right - turned.left, 2.0 * 3.0 * 0.1 * 0.5 * m.track_m / m.wheel_radius_m, 1e-9);
  // Far away: each side within the wheels' speed limit.
  const WheelCommand far = k.Update(At(0.0, 0.0, M_PI - 1.0));
  EXPECT_DOUBLE_EQ(far.value, -m.max_wheel_speed_rad_s);
  EXPECT_GE(far.left, -m.max_wheel_speed_rad_s);
  EXPECT_LE(far.right, m.max_wheel_speed_rad_s);
}

}  // namespace
}  // namespace tethersim
