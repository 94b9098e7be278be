// Long and light tethers in the thesis scene (2 robots, controller on): 80
// links per tether, and a 1 g tether. With the links' own rotational
// inertia both tear at the default 1 ms step (the explicit integration of
// the light links is unstable there, whatever the construction or solver;
// docs/tether-construction.md). With it scaled by 16 they run at 1 ms:
// 80 links, at the defaults of stop 27, stretch 0.146 % (multibody) and
// 0.208 % (tree, against 0.047 % with the pins' error reduction at 0.2: the
// tree's case is known_failing, docs/tether-construction.md); before them
// 0.047 % and 0.025 %. 1 g with the tree and the direct solve 0.088 %
// (measured before stop 27, which does not change the MLCP solve's pins).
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
TEST(LongChainKnownFailing, ThesisSceneRunsWithEightyLinksAsATree) { ExpectEightyLinksRun("tree"); }

TEST(LightTether, ThesisSceneRunsWithOneGramTether) {
  const RunResult r = RunThesis({"tether.mass_kg=0.001", "tether.construction=tree", "solver.type=dantzig",
                                 "tether.link_inertia_scale=16"});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  EXPECT_LT(MaxStretch(r), 0.001);
}

}  // namespace
}  // namespace tethersim
