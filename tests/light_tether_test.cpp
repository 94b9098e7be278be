// Issue 10's light-tether and long-chain targets, not met yet (label
// known_failing, left out of scripts/test.sh): a 1 g and a 0.2 g tether hold
// the asymmetric suspended block with stretch below 0.1 % and tension noise
// below 1 %, and the thesis scene runs with 80 links per tether. Measured
// (docs/tether-construction.md): every construction and solver tried tears
// the light tethers within 0.2 s and the 80-link thesis scene within 0.8 s.
#include <gtest/gtest.h>

#include <string>

#include "sim_fixture.h"

namespace tethersim {
namespace {

using testing::RunAndRecord;
using testing::StatOf;

class LightTether : public ::testing::TestWithParam<double> {};

TEST_P(LightTether, HoldsTheAsymmetricBlockKnownFailing) {
  const auto r = RunAndRecord("scenarios/statics/suspended_asymmetric.yaml",
                              {"tether.construction=tree", "tether.mass_kg=" + std::to_string(GetParam())});
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  for (int i = 0; i < 2; ++i) {
    const auto st = StatOf(r, 1.0, [i](const auto& s) { return s.tethers[i].stretch; });
    EXPECT_LT(st.max, 0.001) << "tether " << i;
    const auto n = StatOf(r, r.scenario.duration_s - 2.0, [i](const auto& s) { return s.tethers[i].tension_N; });
    EXPECT_LT(n.rel_std, 0.01) << "tether " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Masses, LightTether, ::testing::Values(0.001, 0.0002),
                         [](const auto& info) { return info.param > 0.0005 ? std::string("1g") : std::string("0_2g"); });

TEST(LongChain, ThesisSceneRunsWithEightyLinksKnownFailing) {
  const Scenario s = LoadScenario("", {"tether.construction=tree", "tether.links=80", "control.enabled=true",
                                       "control.target_angle_rad=-0.5", "duration_s=3"});
  Simulation sim(s);
  const RunResult r = sim.Run({}, {}, {});
  EXPECT_FALSE(r.fault) << r.fault->ToString();
}

}  // namespace
}  // namespace tethersim
