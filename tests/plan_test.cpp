// `tethersim plan-attachments` (issue 14, item 5) by what it plans: on the
// task of scenarios/plan/turn_two_velocity.yaml (turn the block 45 degrees in
// place with two robots) the naive evenly spaced set cannot turn the block,
// in the analysis and in a run; the planned set converges (enters the
// tolerances and stays) at the report's tolerances and five-fold tighter
// ones; and so does the set it plans for the 90 degree turn with three robots
// of scenarios/spatial/. Label `plan`.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "converge_check.h"
#include "sim_fixture.h"
#include "tethersim/control/attachment_planner.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {
namespace {

using testing::RunAndRecord;
using testing::SourcePath;

const char* kTurnTwo = "scenarios/plan/turn_two_velocity.yaml";

TEST(PlanTurnTwo, TheNaiveSetCannotTurnTheBlock) {
  const Scenario naive = LoadScenario(SourcePath(kTurnTwo), {"control.refuse_infeasible=false"});
  const TaskFeasibility f = AnalyzeTask(naive);
  EXPECT_FALSE(f.feasible);
  EXPECT_NE(f.reason.find("turn +z"), std::string::npos) << f.reason;
  // The planner's naive set attaches where the scene's does (its robots farther out).
  const std::vector<AttachmentChoice> even = EvenlySpaced(naive, 2);
  ASSERT_EQ(even.size(), 2u);
  EXPECT_LT((even[0].p_B - naive.tethers[0].block_point_m).norm(), 1e-12);
  EXPECT_LT((even[1].p_B - naive.tethers[1].block_point_m).norm(), 1e-12);
  const Scenario planners_naive = WithAttachments(naive, even);
  EXPECT_FALSE(AnalyzeTask(planners_naive).feasible);
  // Run anyway, the block does not turn: its yaw error stays near the whole 45 degrees.
  const testing::Recorded run = RunAndRecord(planners_naive);
  ASSERT_FALSE(run.result.fault) << run.result.fault->ToString();
  const ControlMetrics& c = run.result.metrics.control;
  EXPECT_FALSE(c.converged);
  EXPECT_GT(std::abs(c.final_yaw_error_rad), 0.7) << "it turned by " << 0.785 - std::abs(c.final_yaw_error_rad) << " rad";
}

struct PlanCase {
  const char* scene;
  bool tight;   // tolerances five-fold tighter (0.02 rad, 0.01 m)
};

void PrintTo(const PlanCase& c, std::ostream* os) { *os << c.scene << (c.tight ? ", tight tolerances" : ", thesis tolerances"); }

class PlanConverges : public ::testing::TestWithParam<PlanCase> {};

// The naive set cannot do the task; the planned one (at the defaults of
// config/plan.yaml) can, and converges.
TEST_P(PlanConverges, AndStays) {
  const Scenario input = LoadScenario(SourcePath(GetParam().scene));
  const PlanReport r = PlanAttachments(input);
  EXPECT_FALSE(r.evenly_spaced.score.feasible());
  ASSERT_TRUE(r.found);
  ASSERT_TRUE(r.best.feasibility.feasible) << r.best.feasibility.reason;
  ASSERT_TRUE(r.best.score.feasible()) << r.best.score.weakest << " " << r.best.score.margin_N;
  Scenario s = r.best.scenario;
  if (GetParam().tight) {
    s.control.angle_tolerance_rad = 0.02;
    s.control.x_tolerance_m = 0.01;
  }
  testing::ExpectConvergesAndStays(RunAndRecord(s), GetParam().scene);
}

std::string Name(const ::testing::TestParamInfo<PlanCase>& i) {
  std::string n = i.param.scene;
  n = n.substr(n.rfind('/') + 1);
  n = n.substr(0, n.find('.'));
  return n + (i.param.tight ? "_tight" : "_thesis");
}
// The 90 degree turn of scenarios/spatial/ (its own tethers hand-placed):
// planned from the scene's robots, scored along the turn.
INSTANTIATE_TEST_SUITE_P(Plan, PlanConverges,
                         ::testing::Values(PlanCase{kTurnTwo, false}, PlanCase{kTurnTwo, true},
                                           PlanCase{"scenarios/spatial/turn_three_velocity.yaml", false}),
                         Name);

}  // namespace
}  // namespace tethersim

namespace tethersim {
namespace {

// A 90 degree turn with a 0.5 m slide by two robots: no set of two does
// both, and the planner says which motion fails; `run` refuses the naive set.
TEST(Plan, TwoRobotsCannotTurnAndSlideAndAreToldWhy) {
  const Scenario input = LoadScenario(SourcePath("scenarios/spatial/turn_slide_two_velocity.yaml"));
  EXPECT_FALSE(AnalyzeTask(input).feasible);
  const PlanReport r = PlanAttachments(input);
  const bool feasible = r.found && r.best.score.feasible() && r.best.feasibility.feasible;
  EXPECT_FALSE(feasible);
  EXPECT_NE(r.best.feasibility.reason.find("slide +x"), std::string::npos) << r.best.feasibility.reason;
}

}  // namespace
}  // namespace tethersim
