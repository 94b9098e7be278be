// The spatial scenes of scenarios/spatial/ through the code path of `run`:
// each converges (enters its tolerances and stays to the end of the run),
// and a task the robots' traction cannot do is refused up front with the
// reason. Label `spatial`.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "converge_check.h"
#include "sim_fixture.h"
#include "tethersim/control/attachment_planner.h"
#include "tethersim/control/task_feasibility.h"
#include "tethersim/scenario/scenario_loader.h"
#include "test_files.h"

namespace tethersim {
namespace {

using testing::RunAndRecord;

class SpatialConverges : public ::testing::TestWithParam<std::string> {};

TEST_P(SpatialConverges, AndStaysWithinItsTolerances) {
  const std::string file = "scenarios/spatial/" + GetParam() + ".yaml";
  const auto r = RunAndRecord(file);
  testing::ExpectConvergesAndStays(r, file);
  const ControlMetrics& c = r.result.metrics.control;
  // Every waypoint before the last was reached (held inside its settle band), in order.
  double last = -1.0;
  for (std::size_t k = 0; k + 1 < c.waypoint_reached_s.size(); ++k) {
    EXPECT_GT(c.waypoint_reached_s[k], last) << file << ": waypoint " << k;
    last = c.waypoint_reached_s[k];
  }
}

const std::vector<std::string> kScenes = {"turn_three_velocity",       "turn_three_torque",      "tip_edge45_velocity",
                                          "tip_edge45_torque",         "path_l_velocity",        "path_l_torque",
                                          "slide_diagonal_4_velocity", "slide_diagonal_4_torque", "turn_half_three_velocity",
                                          "tip_edge45_pos_velocity",   "tip_edge45_pos_torque"};
std::string Name(const ::testing::TestParamInfo<std::string>& i) { return i.param; }
INSTANTIATE_TEST_SUITE_P(Spatial, SpatialConverges, ::testing::ValuesIn(kScenes), Name);
// The large motions repositioning does not do yet (docs/control.md,
// "Repositioning"): the full turn (the turning pair lags at its traction
// limit and the turn stops at about 0.3 rad) and the 1.26 m path with turns
// (its second waypoint reached at 171 s of 200). Strict, label known_failing.
INSTANTIATE_TEST_SUITE_P(SpatialKnownFailing, SpatialConverges,
                         ::testing::Values("turn_full_four_velocity", "path_long_velocity"), Name);

TEST(Spatial, HalfTurnIsRefusedWithoutRepositioning) {
  // The robots kept where they start cannot hold the block half a turn on.
  const std::string file = testing::SourcePath("scenarios/spatial/turn_half_three_velocity.yaml");
  EXPECT_TRUE(AnalyzeTask(LoadScenario(file)).feasible);
  const TaskFeasibility off = AnalyzeTask(LoadScenario(file, {"control.reposition.enabled=false"}));
  EXPECT_FALSE(off.feasible);
  EXPECT_NE(off.reason.find("hold at target"), std::string::npos) << off.reason;
  // Torque-tracked robots keep their places, and the analysis judges them there.
  const TaskFeasibility torque = AnalyzeTask(LoadScenario(
      file, {"robots.0.tracker.type=torque", "robots.1.tracker.type=torque", "robots.2.tracker.type=torque"}));
  EXPECT_FALSE(torque.feasible) << torque.reason;
}

TEST(Spatial, HalfTurnWithoutRepositioningStallsShortOfItsTarget) {
  // The half turn with repositioning off stalls short of its target (2.28 rad
  // measured); with it on (the scene test above) it converges.
  const auto off = RunAndRecord("scenarios/spatial/turn_half_three_velocity.yaml",
                                {"control.reposition.enabled=false", "control.refuse_infeasible=false", "duration_s=30"});
  ASSERT_FALSE(off.result.fault);
  EXPECT_FALSE(off.result.metrics.control.converged);
  EXPECT_GT(std::abs(off.result.metrics.control.final_yaw_error_rad), 0.5);
}

TEST(Spatial, TwoRobotsCannotSlideTheHeavyBlockAndAreRefusedUpFront) {
  for (const char* tracker : {"velocity", "torque"}) {
    const std::string file = testing::SourcePath(std::string("scenarios/spatial/slide_diagonal_2_") + tracker + ".yaml");
    const TaskFeasibility f = AnalyzeTask(LoadScenario(file));
    EXPECT_FALSE(f.feasible);
    EXPECT_NE(f.reason.find("slide toward waypoint 0"), std::string::npos) << f.reason;
    EXPECT_NE(f.reason.find("pull limit"), std::string::npos) << f.reason;
    // The CLI refuses it: exit 2, one line, nothing written.
    const auto out = tethersim::testing::FreshTempDir("spatial", tracker);
    const std::string cmd = std::string(TETHERSIM_BINARY) + " run " + file + " --out " + out.string() + " 2>" +
                            (out.string() + ".err") + " >/dev/null";
    const int raw = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 2);
    const std::string err = tethersim::testing::Slurp(out.string() + ".err");
    EXPECT_NE(err.find("the task is infeasible from its start"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace
}  // namespace tethersim

namespace tethersim {
namespace {

// Past the balance angle a held block must also be one the tethers can bring
// back: the thesis's -0.6 rad target has the motion and a positive margin
// (tether 2 pulls the block back: +0.160 N m measured); -0.5 rad lies before
// the balance angle (0.540 rad) and has none; with wheels that grip at mu
// 0.15 the tethers can neither hold it nor bring it back.
const MotionMargin* Find(const TaskFeasibility& f, Motion kind) {
  for (const MotionMargin& m : f.motions)
    if (m.kind == kind) return &m;
  return nullptr;
}

TEST(Spatial, PastTheBalanceAngleTheTethersMustBeAbleToBringTheBlockBack) {
  const std::string file = testing::SourcePath("scenarios/paper/rotate_translate_06_velocity.yaml");
  const TaskFeasibility f = AnalyzeTask(LoadScenario(file));
  const MotionMargin* back = Find(f, Motion::kBringBack);
  ASSERT_NE(back, nullptr);
  EXPECT_TRUE(back->needed);
  EXPECT_EQ(back->motion, "bring back at target (past the balance angle)");
  EXPECT_NEAR(back->margin, 0.160, 0.002);
  EXPECT_TRUE(f.feasible);
  EXPECT_EQ(Find(AnalyzeTask(LoadScenario(testing::SourcePath("scenarios/paper/rotate_velocity.yaml"))), Motion::kBringBack),
            nullptr);
  const TaskFeasibility weak = AnalyzeTask(LoadScenario(file, {"robot.wheel_ground_mu=0.15"}));
  EXPECT_FALSE(weak.feasible);
  ASSERT_NE(Find(weak, Motion::kBringBack), nullptr);
  EXPECT_LT(Find(weak, Motion::kBringBack)->margin, 0.0);
}

}  // namespace
}  // namespace tethersim

namespace tethersim {
namespace {

// Tilts about x and y bottom edges, either sign, planned and run: the
// planner (plan.robots 3) replaces the naive set, scoring the tilt leg along
// the way (about a y edge too), and the plan converges and stays. Measured:
// settle 13.7 / 11.2 s (x, -/+), 24.4 / 24.2 s (y, -/+).
class SpatialPlannedTilt : public ::testing::TestWithParam<std::string> {};

TEST_P(SpatialPlannedTilt, ConvergesAndStays) {
  const std::string file = "scenarios/spatial/" + GetParam() + ".yaml";
  const PlanReport r = PlanAttachments(LoadScenario(testing::SourcePath(file)));
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.best.feasibility.feasible) << r.best.feasibility.reason;
  ASSERT_TRUE(r.best.score.feasible()) << r.best.score.weakest;
  ASSERT_EQ(r.best.scenario.robots.size(), 3u);
  testing::ExpectConvergesAndStays(RunAndRecord(r.best.scenario), file);
}

INSTANTIATE_TEST_SUITE_P(Spatial, SpatialPlannedTilt,
                         ::testing::Values("tip_x_neg_plan_velocity", "tip_x_pos_plan_velocity", "tip_y_neg_plan_velocity",
                                           "tip_y_pos_plan_velocity"),
                         Name);

}  // namespace
}  // namespace tethersim

namespace tethersim {
namespace {

// The body z axis's angle from the vertical [rad].
double TiltFromVertical(const BlockState& b) {
  return std::acos(std::clamp((b.R_WB * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
}

double LargestTilt(const testing::Recorded& r) {
  double most = 0.0;
  for (const testing::Sample& s : r.samples) most = std::max(most, TiltFromVertical(s.block));
  return most;
}

// A tilt to -0.45 rad, 0.09 rad before the balance angle (docs/control.md,
// "Tilts and toppling"). The grasp the planner chose before it asked for
// bring-back beyond the tolerance is refused up front, and run anyway it
// falls onto its side (a failure the test asserts: a controller that some
// day holds even this grasp should change the test, not fail it silently); planned now, the task converges and stays, its tilt
// never beyond where the analysis has its tethers bring it back from (the
// tolerance's far edge and control.tip_guard_rad on: 0.75 rad; measured, at
// most 0.568 rad, past the balance angle for a moment).
TEST(Spatial, ATiltWhoseTethersCannotBringItBackIsRefusedAndWouldTopple) {
  const std::string file = "scenarios/spatial/tip_x_neg_topples_velocity.yaml";
  const TaskFeasibility f = AnalyzeTask(LoadScenario(testing::SourcePath(file)));
  EXPECT_FALSE(f.feasible);
  EXPECT_NE(f.reason.find("bring back from the tolerance's far edge"), std::string::npos) << f.reason;
  const MotionMargin* hold = Find(f, Motion::kHoldAtTarget);
  ASSERT_NE(hold, nullptr);
  EXPECT_TRUE(hold->feasible);   // it can be held at the target: the hold alone would not warn
  const auto run = RunAndRecord(file, {"control.refuse_infeasible=false"});
  ASSERT_FALSE(run.result.fault);
  EXPECT_GT(TiltFromVertical(run.samples.back().block), 1.2) << "fell onto its side";
}

TEST(Spatial, APlannedTiltNearTheBalanceAngleConvergesWithinWhereItsTethersBringItBack) {
  const std::string file = "scenarios/spatial/tip_x_neg_045_plan_velocity.yaml";
  const PlanReport r = PlanAttachments(LoadScenario(testing::SourcePath(file)));
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.best.feasibility.feasible) << r.best.feasibility.reason;
  const MotionMargin* back = Find(r.best.feasibility, Motion::kBringBackFromBand);
  ASSERT_NE(back, nullptr);
  EXPECT_GT(back->margin, 0.0);
  const auto run = RunAndRecord(r.best.scenario);
  testing::ExpectConvergesAndStays(run, file);
  const ControlConfig& c = run.scenario.control;
  EXPECT_LT(LargestTilt(run), std::abs(c.target_angle_rad) + c.angle_tolerance_rad + c.tip_guard_rad);
}

}  // namespace
}  // namespace tethersim
