// The thesis's section 4.2 experiments through the same code as `run`.
// Label `paper`: the cases that converge today. Label `known_failing`: the
// targets the controller does not meet yet (see docs/control.md for the
// numbers); they stay strict and are not part of the default test command.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(Paper, RotateVelocity) { ExpectConvergesAndStays("scenarios/paper/rotate_velocity.yaml", {"duration_s=60"}); }

TEST(PaperKnownFailing, StaticHoldDriftsLessThanTwoHundredthsRad) {
  const auto r = RunAndRecord("scenarios/control/hold_velocity.yaml");
  ASSERT_FALSE(r.result.fault);
  double drift = 0;
  for (const auto& s : r.samples) drift = std::max(drift, std::abs(s.block.angle_rad - r.scenario.control.target_angle_rad));
  EXPECT_LT(drift, 0.02);
}

class PaperAll : public ::testing::TestWithParam<std::string> {};
TEST_P(PaperAll, Converges) { ExpectConvergesAndStays("scenarios/paper/" + GetParam() + ".yaml"); }
TEST_P(PaperAll, ConvergesWithTolerancesTightenedFiveFold) {
  ExpectConvergesAndStays("scenarios/paper/" + GetParam() + ".yaml",
                          {"control.angle_tolerance_rad=0.02", "control.x_tolerance_m=0.01"});
}
INSTANTIATE_TEST_SUITE_P(KnownFailing, PaperAll,
                         ::testing::Values("rotate_velocity", "rotate_torque", "translate_velocity", "translate_torque",
                                           "rotate_translate_05_velocity", "rotate_translate_05_torque",
                                           "rotate_translate_06_velocity", "rotate_translate_06_torque",
                                           "rotate_translate_04_velocity", "rotate_translate_04_torque"));

}  // namespace
}  // namespace tethersim
