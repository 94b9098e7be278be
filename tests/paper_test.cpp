// The thesis's section 4.2 experiments through the same code as `run`.
// Label `paper`: the targets met today. Label `known_failing`: the targets
// the controller does not meet yet (see docs/control.md for the numbers);
// they stay strict and are not part of the default test command.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim_fixture.h"

namespace tethersim {
namespace {

using testing::RunAndRecord;

void ExpectConvergesAndStays(const std::string& file, const std::vector<std::string>& sets = {}) {
  const auto r = RunAndRecord(file, sets);
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const ControlMetrics& c = r.result.metrics.control;
  EXPECT_TRUE(c.converged) << file << ": final angle error " << c.final_angle_error_rad << " rad, x error "
                           << c.final_x_error_m << " m";
  EXPECT_LE(std::abs(c.final_angle_error_rad), r.scenario.control.angle_tolerance_rad);
  EXPECT_LE(std::abs(c.final_x_error_m), r.scenario.control.x_tolerance_m);
}

// The static holds: the block starts tipped to -0.5 rad inside the goal
// tolerance and is held there for 30 s; the largest departure from -0.5 rad
// over the whole run (the take-up of the slack included) must stay below
// 0.02 rad.
double HoldDrift(const std::string& file) {
  const auto r = RunAndRecord(file);
  EXPECT_FALSE(r.result.fault);
  double drift = 0;
  for (const auto& s : r.samples) drift = std::max(drift, std::abs(s.block.angle_rad - r.scenario.control.target_angle_rad));
  return drift;
}
// "Converged" is converged and held: the -0.5 rad rotation enters its
// tolerances at 4.3 s; a run that ends 3.7 s later has not converged, one that
// ends 5.7 s later (control.settle_hold_s 5 s) has, with the time it entered.
TEST(Paper, ConvergedMeansHeldForTheSettleHold) {
  const auto short_run = RunAndRecord("scenarios/paper/rotate_velocity.yaml", {"duration_s=8"});
  EXPECT_FALSE(short_run.result.metrics.control.converged);
  EXPECT_LT(short_run.result.metrics.control.settle_time_s, 0.0);
  const auto held = RunAndRecord("scenarios/paper/rotate_velocity.yaml", {"duration_s=10"});
  EXPECT_TRUE(held.result.metrics.control.converged);
  EXPECT_NEAR(held.result.metrics.control.settle_time_s, 4.3, 0.05);
  const auto longer = RunAndRecord("scenarios/paper/rotate_velocity.yaml", {"duration_s=8", "control.settle_hold_s=3"});
  EXPECT_TRUE(longer.result.metrics.control.converged);
}

// The allocation's counts: in the headline task's slide the LP, with the
// sliding pivot's friction at mu N, leaves a residual in nearly every step;
// with the ground's whole friction cones the same wrench is within reach, so
// those steps count as within reach, not out of reach (infeasible). Measured
// over the first 40 s: 3,999 within reach, 1 out of reach (during take-up).
TEST(Paper, SlideStepsAreWithinReachNotOutOfReach) {
  const auto r = RunAndRecord("scenarios/paper/rotate_translate_05_velocity.yaml", {"duration_s=40"});
  ASSERT_FALSE(r.result.fault);
  const ControlMetrics& c = r.result.metrics.control;
  EXPECT_EQ(c.ok_steps + c.within_reach_steps + c.infeasible_steps + c.failed_steps, 4000);
  EXPECT_GE(c.within_reach_steps, 3900);
  EXPECT_LE(c.infeasible_steps, 10);
  EXPECT_EQ(c.failed_steps, 0);
}

TEST(Paper, StaticHoldVelocityDriftsLessThanTwoHundredthsRad) {
  EXPECT_LT(HoldDrift("scenarios/control/hold_velocity.yaml"), 0.02);
}
TEST(PaperKnownFailing, StaticHoldTorqueDriftsLessThanTwoHundredthsRad) {
  EXPECT_LT(HoldDrift("scenarios/control/hold_torque.yaml"), 0.02);
}

std::string Name(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

const std::vector<std::string> kAll = {"rotate_velocity", "rotate_torque", "translate_velocity", "translate_torque",
                            "rotate_translate_05_velocity", "rotate_translate_05_torque",
                            "rotate_translate_06_velocity", "rotate_translate_06_torque",
                            "rotate_translate_04_velocity", "rotate_translate_04_torque"};

// The ten runs at the thesis's tolerances (0.1 rad, 0.05 m).
class PaperConverges : public ::testing::TestWithParam<std::string> {};
TEST_P(PaperConverges, AtTheThesisTolerances) { ExpectConvergesAndStays("scenarios/paper/" + GetParam() + ".yaml"); }
INSTANTIATE_TEST_SUITE_P(Paper, PaperConverges, ::testing::ValuesIn(kAll), Name);

// Five-fold tighter (0.02 rad, 0.01 m).
class PaperTight : public ::testing::TestWithParam<std::string> {};
TEST_P(PaperTight, WithTolerancesTightenedFiveFold) {
  ExpectConvergesAndStays("scenarios/paper/" + GetParam() + ".yaml",
                          {"control.angle_tolerance_rad=0.02", "control.x_tolerance_m=0.01"});
}
INSTANTIATE_TEST_SUITE_P(Paper, PaperTight, ::testing::ValuesIn(kAll), Name);

}  // namespace
}  // namespace tethersim
