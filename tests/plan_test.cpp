// `tethersim plan-attachments` (issue 14, item 5) by what it plans: on the
// task of scenarios/plan/turn_two_velocity.yaml (turn the block 45 degrees in
// place with two robots) the naive evenly spaced set cannot turn the block,
// in the analysis and in a run; the planned set converges (enters the
// tolerances and stays) at the report's tolerances and five-fold tighter
// ones. Label `plan`.
#include <gtest/gtest.h>

#include <cmath>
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

const PlanReport& TurnTwoPlan() {
  static const PlanReport r = PlanAttachments(LoadScenario(SourcePath(kTurnTwo)));
  return r;
}

TEST(PlanTurnTwo, TheNaiveSetCannotTurnTheBlock) {
  const Scenario naive = LoadScenario(SourcePath(kTurnTwo), {"control.refuse_infeasible=false"});
  const TaskFeasibility f = AnalyzeTask(naive);
  EXPECT_FALSE(f.feasible);
  EXPECT_NE(f.reason.find("turn +z"), std::string::npos) << f.reason;
  // The planner's naive set is the scene's own.
  const std::vector<AttachmentChoice> even = EvenlySpaced(naive, 2);
  ASSERT_EQ(even.size(), 2u);
  EXPECT_LT((even[0].p_B - naive.tethers[0].block_point_m).norm(), 1e-12);
  EXPECT_LT((even[1].p_B - naive.tethers[1].block_point_m).norm(), 1e-12);
  // Run anyway, the block does not turn: its yaw error stays near the whole 45 degrees.
  const testing::Recorded run = RunAndRecord(naive);
  ASSERT_FALSE(run.result.fault) << run.result.fault->ToString();
  const ControlMetrics& c = run.result.metrics.control;
  EXPECT_FALSE(c.converged);
  EXPECT_GT(std::abs(c.final_yaw_error_rad), 0.7) << "it turned by " << 0.785 - std::abs(c.final_yaw_error_rad) << " rad";
}

class PlanTurnTwoConverges : public ::testing::TestWithParam<int> {};

TEST_P(PlanTurnTwoConverges, AndStays) {
  const PlanReport& r = TurnTwoPlan();
  ASSERT_TRUE(r.best.feasibility.feasible) << r.best.feasibility.reason;
  ASSERT_TRUE(r.best.score.feasible());
  Scenario s = r.best.scenario;
  if (GetParam() == 1) {
    s.control.angle_tolerance_rad = 0.02;
    s.control.x_tolerance_m = 0.01;
  }
  testing::ExpectConvergesAndStays(RunAndRecord(s), kTurnTwo);
}

std::string Name(const ::testing::TestParamInfo<int>& i) { return i.param == 0 ? "ThesisTolerances" : "TightTolerances"; }
INSTANTIATE_TEST_SUITE_P(Plan, PlanTurnTwoConverges, ::testing::Values(0, 1), Name);

}  // namespace
}  // namespace tethersim
