// Issue 10's light-tether and long-chain targets not met yet (label
// known_failing, left out of scripts/test.sh): at the default 1 ms step a
// 1 g and a 0.2 g tether hold the suspended block, and the thesis scene
// runs with 80 links; a 0.2 g tether between the block and the robots
// stretches below 0.1 %. Measured (docs/tether-construction.md): at 1 ms
// every construction and solver tears them within 0.2 s (80 links: 0.76 s);
// the 0.2 g thesis scene at 0.25 ms stretches 0.2 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "sim_fixture.h"

namespace tethersim {
namespace {

class LightTetherAtDefaultStep : public ::testing::TestWithParam<double> {};

TEST_P(LightTetherAtDefaultStep, HoldsTheSuspendedBlockKnownFailing) {
  const auto r = testing::RunAndRecord("scenarios/statics/suspended_symmetric.yaml",
                                       {"tether.construction=tree", "solver.type=dantzig",
                                        "tether.mass_kg=" + std::to_string(GetParam())});
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  for (int i = 0; i < 2; ++i) {
    const auto st = testing::StatOf(r, 1.0, [i](const auto& s) { return s.tethers[i].stretch; });
    EXPECT_LT(st.max, 0.001) << "tether " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Masses, LightTetherAtDefaultStep, ::testing::Values(0.001, 0.0002), [](const auto& info) {
  return info.param > 0.0005 ? std::string("OneGram") : std::string("FifthOfAGram");
});

TEST(LongChain, ThesisSceneRunsWithEightyLinksAtDefaultStepKnownFailing) {
  Simulation sim(LoadScenario("", {"tether.construction=tree", "tether.links=80", "control.enabled=true",
                                   "control.target_angle_rad=-0.5", "duration_s=3"}));
  const RunResult r = sim.Run({}, {}, {});
  EXPECT_FALSE(r.fault) << r.fault->ToString();
}

TEST(LightTether, ThesisSceneWithFifthOfAGramTetherStretchesBelowATenthPercentKnownFailing) {
  Simulation sim(LoadScenario("", {"control.enabled=true", "control.target_angle_rad=-0.5", "duration_s=3",
                                   "tether.mass_kg=0.0002", "tether.construction=tree", "solver.type=dantzig",
                                   "solver.time_step_s=0.00025"}));
  const RunResult r = sim.Run({}, {}, {});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  double m = 0.0;
  for (const TetherMetrics& t : r.metrics.tethers) m = std::max(m, t.stretch.max());
  EXPECT_LT(m, 0.001);
}

}  // namespace
}  // namespace tethersim
