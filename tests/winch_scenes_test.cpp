// The report's ten experiments with two fixed winches (scenarios/winch/,
// written by scripts/make_winch_scenes.py), a mixed team, drums on the paper
// robots (rotate_on_robots), and a 1 kg block
// that the winches tip and the robots cannot, through the same code as `run`.
// Label `winch`; docs/winches.md has the numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "converge_check.h"
#include "sim_fixture.h"
#include "tethersim/control/task_feasibility.h"

namespace tethersim {
namespace {

using testing::RunAndRecord;

// The scene check of converge_check.h, the stall monitor aside: it flags
// three of the tight runs (translate_torque, translate_speed, the heavy block)
// whose approach slows below 5 % per 20 s before they converge
// (docs/winches.md).
void ExpectConvergesAndStays(const std::string& file, const std::vector<std::string>& sets = {}) {
  testing::ExpectConvergesAndStays(RunAndRecord(file, sets), file, false);
}

const std::vector<std::string> kTight = {"control.angle_tolerance_rad=0.02", "control.x_tolerance_m=0.01"};

std::string Name(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

const std::vector<std::string> kAll = {"rotate_torque", "rotate_speed", "translate_torque", "translate_speed",
                                       "rotate_translate_05_torque", "rotate_translate_05_speed",
                                       "rotate_translate_06_torque", "rotate_translate_06_speed",
                                       "rotate_translate_04_torque", "rotate_translate_04_speed",
                                       "mixed_rotate_translate_04", "rotate_on_robots"};

class WinchConverges : public ::testing::TestWithParam<std::string> {};
TEST_P(WinchConverges, AtTheThesisTolerances) { ExpectConvergesAndStays("scenarios/winch/" + GetParam() + ".yaml"); }
TEST_P(WinchConverges, WithTolerancesTightenedFiveFold) {
  ExpectConvergesAndStays("scenarios/winch/" + GetParam() + ".yaml", kTight);
}
INSTANTIATE_TEST_SUITE_P(Winch, WinchConverges, ::testing::ValuesIn(kAll), Name);

// The largest distance any robot's chassis centre strays from its start.
double MaxStray_m(const testing::Recorded& r) {
  double worst = 0.0;
  for (const auto& x : r.samples)
    for (std::size_t i = 0; i < x.robots.size(); ++i) {
      const RobotSpec& spec = r.scenario.robots[i];
      worst = std::max(worst, std::hypot(x.robots[i].p_m.x() - spec.x_m, x.robots[i].p_m.y() - spec.y_m));
    }
  return worst;
}

TEST(WinchOnRobotsKnownFailing, CarriersHoldTheirPlaceWhileTheirDrumsPull) {
  // Over the first 20 s of rotate_on_robots (settled at 7.6 s), measured at
  // the defaults of commit 4dffcdf: held by control.winch_robot_hold 0.106 mm
  // at most; on wheels held at zero speed alone (gain 0) 0.363 mm. Before
  // static friction held at the defaults (Bullet's warm starting, 100
  // iterations) the wheels alone let them stray 1.8 mm and the hold 0.25 mm
  // (docs/winches.md). At the defaults (the pins solved directly, 10
  // iterations) the held carrier slips sideways while its wheels correct:
  // 0.257 mm held against 0.115 mm standing (0.185 against 0.354 mm at 50
  // iterations); the hold corrects along the heading only.
  const auto held = RunAndRecord("scenarios/winch/rotate_on_robots.yaml", {"duration_s=20"});
  const auto standing =
      RunAndRecord("scenarios/winch/rotate_on_robots.yaml", {"duration_s=20", "control.winch_robot_hold.gain_1_s=0"});
  ASSERT_FALSE(held.result.fault);
  ASSERT_FALSE(standing.result.fault);
  EXPECT_LT(MaxStray_m(held), 0.2e-3);
  EXPECT_LT(MaxStray_m(held), 0.35 * MaxStray_m(standing));
}

// A 1 kg block that the winches tip and the robots cannot, in three tests so
// that its three runs share the cores.
TEST(WinchHeavy, TheRobotsCannotTipTheOneKilogramBlock) {
  // Their traction cannot tip it: the analysis refuses the task...
  const Scenario robots = LoadScenario(testing::SourcePath("scenarios/winch/heavy_rotate_robots.yaml"));
  EXPECT_FALSE(AnalyzeTask(robots).feasible);
  // ...and run anyway, the block stays near upright: over 60 s, three times
  // as long as the stall monitor takes to report that it does not move.
  Scenario first_minute = robots;
  first_minute.duration_s = 60.0;
  const auto r = RunAndRecord(first_minute);
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  for (const auto& s : r.samples) ASSERT_GT(s.block.angle_rad, -0.1) << "t = " << s.t_s;
}

TEST(WinchHeavy, WinchesTipAndHoldItAtTheThesisTolerances) {
  const Scenario winches = LoadScenario(testing::SourcePath("scenarios/winch/heavy_rotate_winches.yaml"));
  EXPECT_TRUE(AnalyzeTask(winches).feasible);
  ExpectConvergesAndStays("scenarios/winch/heavy_rotate_winches.yaml");
}

TEST(WinchHeavy, WinchesTipAndHoldItWithTolerancesTightenedFiveFold) {
  ExpectConvergesAndStays("scenarios/winch/heavy_rotate_winches.yaml", kTight);
}

}  // namespace
}  // namespace tethersim
