// Static friction that holds: the block tipped to -0.5 rad and held by two
// tethers to robots whose wheels stand at zero speed (scenarios/control/
// hold_velocity.yaml with the controller off) must not creep. Creep is the
// iterative solver's unconverged residual under a steady load, leaked each
// step by rows that start from zero. With every row warm-started from the
// whole last impulse (solver.complete_warmstarting, articulated warm
// starting, factor 1, the pins' error reduction at 0.02) it stops at the
// default 50 iterations; at the defaults (which do not do this yet,
// docs/tether-construction.md) a robot creeps 127 um/s at 50 iterations.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_fixture.h"
#include "tethersim/scenario/initial_pose.h"

namespace tethersim {
namespace {

constexpr double kCreepTol_m_s = 1e-6;   // the target; measured 0.31 um/s (robot 1, 10-30 s)
constexpr double kFrom_s = 10.0;         // after the release transient

TEST(FrictionCreep, HeldBlockAndStandingRobotsCreepBelowOneMicrometrePerSecond) {
  const Scenario s = LoadScenario(testing::SourcePath("scenarios/control/hold_velocity.yaml"),
                                  {"control.enabled=false", "duration_s=60", "solver.iterations=50",
                                   "solver.complete_warmstarting=true", "solver.articulated_warmstarting=true",
                                   "solver.warmstarting_factor=1", "solver.pin_erp=0.02"});
  Simulation sim(s);
  World& w = sim.world();
  const auto pivot_x = [&] {
    const BlockState b = w.Block();
    return (b.p_WB_m + b.R_WB * PivotPoint_B(s)).x();
  };
  double pivot0 = 0, r0[2] = {0, 0};
  bool marked = false;
  const RunResult r = sim.Run(
      [&](const std::vector<double>&) {
        if (!marked && w.time_s() >= kFrom_s) {
          pivot0 = pivot_x();
          for (int i = 0; i < 2; ++i) r0[i] = w.Robot(i).p_m.x();
          marked = true;
        }
      },
      {}, {});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  ASSERT_TRUE(marked);
  const double span_s = w.time_s() - kFrom_s;
  EXPECT_LT(std::abs(pivot_x() - pivot0) / span_s, kCreepTol_m_s) << "block pivot";
  for (int i = 0; i < 2; ++i)
    EXPECT_LT(std::abs(w.Robot(i).p_m.x() - r0[i]) / span_s, kCreepTol_m_s) << "robot " << i + 1;
}

}  // namespace
}  // namespace tethersim
