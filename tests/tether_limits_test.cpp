// Long and light tethers in the thesis scene (2 robots, controller on): 80
// links per tether, a 1 g and a 0.2 g tether (a fishing line). With the
// links' own rotational inertia they tear at the default 1 ms step (the
// explicit integration of the light links is unstable there, whatever the
// construction or solver; docs/tether-construction.md). With it scaled by 16
// (20 for 0.2 g) they run at 1 ms. Measured at the defaults (the pins solved
// directly): 80 links, stretch 0.038 % (multibody) and 0.066 % (tree; 0.208 %
// at stop 27's defaults, the pins iterated row by row); 1 g 0.023 %, 0.2 g
// 0.039 %, against the 0.1 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sim_fixture.h"

namespace tethersim {
namespace {

double MaxStretch(const RunResult& r) {
  double m = 0.0;
  for (const TetherMetrics& t : r.metrics.tethers) m = std::max(m, t.stretch.max());
  return m;
}

RunResult RunThesis(const std::vector<std::string>& extra) {
  std::vector<std::string> set = {"control.enabled=true", "control.target_angle_rad=-0.5", "duration_s=3"};
  set.insert(set.end(), extra.begin(), extra.end());
  Simulation sim(LoadScenario("", set));
  return sim.Run({}, {}, {});
}

void ExpectEightyLinksRun(const std::string& construction) {
  const RunResult r =
      RunThesis({"tether.links=80", "tether.link_inertia_scale=16", "tether.construction=" + construction});
  ASSERT_FALSE(r.fault) << construction << ": " << r.fault->ToString();
  EXPECT_LT(MaxStretch(r), 0.002) << construction;
}

TEST(LongChain, ThesisSceneRunsWithEightyLinks) { ExpectEightyLinksRun("multibody"); }
TEST(LongChain, ThesisSceneRunsWithEightyLinksAsATree) { ExpectEightyLinksRun("tree"); }

constexpr double kLightStretchTol = 0.001;   // the 0.1 %

TEST(LightTether, ThesisSceneRunsWithOneGramTether) {
  const RunResult r = RunThesis({"tether.mass_kg=0.001", "tether.link_inertia_scale=16"});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  EXPECT_LT(MaxStretch(r), kLightStretchTol);
}

TEST(LightTether, ThesisSceneRunsWithFifthOfAGramTether) {
  const RunResult r = RunThesis({"tether.mass_kg=0.0002", "tether.link_inertia_scale=20"});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  EXPECT_LT(MaxStretch(r), kLightStretchTol);
}

// The tree with the direct MLCP solve, as these ran before the pins were
// solved directly: 1 g stretched 0.088 % at 50 iterations (the MLCP solve
// falls back on them); at the default 10 it is 0.51 %.
TEST(LightTether, ThesisSceneRunsWithOneGramTetherAsATreeWithTheMlcpSolve) {
  const RunResult r = RunThesis({"tether.mass_kg=0.001", "tether.construction=tree", "solver.type=dantzig",
                                 "tether.link_inertia_scale=16", testing::kConvergedRows});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  EXPECT_LT(MaxStretch(r), kLightStretchTol);
}

}  // namespace
}  // namespace tethersim
