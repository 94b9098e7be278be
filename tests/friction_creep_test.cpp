// Static friction that holds: the block tipped to -0.5 rad and held by two
// tethers to robots whose wheels stand at zero speed (scenarios/control/
// hold_velocity.yaml with the controller off) must not creep. Creep is the
// iterative solver's unconverged residual under a steady load, leaked each
// step by rows that start from zero. The defaults warm-start every row from
// the whole last impulse (solver.complete_warmstarting, articulated warm
// starting, both factors 1) and solve the pins directly, which stops it at
// the default 10 iterations (measured 0.000 um/s, block and robots); with the
// joints' share at 0.8 the robots crept 9.8 / 8.3 um/s at 10 iterations (0.3
// at 50); with Bullet's own warm starting (factor 0.85, friction, joints and
// multibody rows from zero) a robot crept 127 um/s at 50 iterations
// (docs/tether-construction.md).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim_fixture.h"
#include "tethersim/scenario/initial_pose.h"
#include "validation_record.h"

namespace tethersim {
namespace {

constexpr double kCreepTol_m_s = 1e-6;   // the target; measured 0.31 um/s (robot 1, 10-30 s)
constexpr double kFrom_s = 10.0;         // after the release transient

struct Creep {
  double pivot_m_s = 0, robot_m_s[2] = {0, 0};
  int iterations = 0;   // the scenario's solver.iterations
  RunResult run;
};

// The hold scene with the controller off for 60 s: the block pivot's and the
// robots' mean x speeds from kFrom_s to the end.
Creep MeasureCreep(const std::vector<std::string>& solver) {
  std::vector<std::string> set = {"control.enabled=false", "duration_s=60"};
  set.insert(set.end(), solver.begin(), solver.end());
  const Scenario s = LoadScenario(testing::SourcePath("scenarios/control/hold_velocity.yaml"), set);
  Simulation sim(s);
  World& w = sim.world();
  Creep c;
  c.iterations = s.solver.iterations;
  const auto pivot_x = [&] {
    const BlockState b = w.Block();
    return (b.p_WB_m + b.R_WB * PivotPoint_B(s)).x();
  };
  double pivot0 = 0, r0[2] = {0, 0};
  bool marked = false;
  c.run = sim.Run(
      [&](const std::vector<double>&) {
        if (!marked && w.time_s() >= kFrom_s) {
          pivot0 = pivot_x();
          for (int i = 0; i < 2; ++i) r0[i] = w.Robot(i).p_m.x();
          marked = true;
        }
      },
      {}, {});
  if (c.run.fault) ADD_FAILURE() << c.run.fault->ToString();
  EXPECT_TRUE(marked);
  const double span_s = w.time_s() - kFrom_s;
  c.pivot_m_s = std::abs(pivot_x() - pivot0) / span_s;
  for (int i = 0; i < 2; ++i) c.robot_m_s[i] = std::abs(w.Robot(i).p_m.x() - r0[i]) / span_s;
  return c;
}

void ExpectNoCreep(const Creep& c) {
  EXPECT_LT(c.pivot_m_s, kCreepTol_m_s) << "block pivot";
  for (int i = 0; i < 2; ++i) EXPECT_LT(c.robot_m_s[i], kCreepTol_m_s) << "robot " << i + 1;
  testing::RecordBound("block pivot's creep, 10-60 s", "0 (static friction holds)", c.pivot_m_s, kCreepTol_m_s, "m/s");
  for (int i = 0; i < 2; ++i)
    testing::RecordBound("robot " + std::to_string(i + 1) + "'s creep, 10-60 s", "0 (static friction holds)",
                         c.robot_m_s[i], kCreepTol_m_s, "m/s");
}

// At the default solver settings: no override.
TEST(FrictionCreep, HeldBlockAndStandingRobotsCreepBelowOneMicrometrePerSecond) {
  const Creep c = MeasureCreep({});
  ASSERT_FALSE(c.run.fault);
  ExpectNoCreep(c);
  EXPECT_EQ(c.run.metrics.solver_iterations.min(), c.iterations);   // no early exit without a tolerance
}

// The early exit (solver.force_tolerance_N) with every row warm-started from
// its whole last impulse, joints too: what a step's iterations leave undone is
// carried, not leaked, so the hold still does not creep while the mean step
// needs a few iterations of the 100 allowed. Measured (60 s): robots 0.000 /
// 0.002 um/s; 6.8 iterations a step over the first 20 s. With the joints'
// share at 0.8 the same tolerance creeps 4.8 um/s (docs/tether-construction.md).
TEST(FrictionCreep, WithTheEarlyExitAndWholeWarmStartsTheHoldStillHolds) {
  constexpr double kMeanIterationsBelow = 15;   // 100 without the exit
  std::vector<std::string> solver = testing::WholeWarmStartsWithEarlyExit();
  solver.push_back("solver.iterations=100");
  const Creep c = MeasureCreep(solver);
  ASSERT_FALSE(c.run.fault);
  ExpectNoCreep(c);
  EXPECT_EQ(c.run.metrics.solver_iterations.count(), c.run.steps);   // every step counted
  EXPECT_LT(c.run.metrics.solver_iterations.mean(), kMeanIterationsBelow);
}

}  // namespace
}  // namespace tethersim
