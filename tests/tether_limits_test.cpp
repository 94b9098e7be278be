// Long and light tethers in the thesis scene (2 robots, controller on): 80
// links per tether, and a 1 g tether. Both tear at the default 1 ms step:
// the explicit integration of the light links is unstable there, whatever
// the construction or solver (docs/tether-construction.md). They run at a
// smaller step: 80 links at 0.5 ms (largest stretch over the run, the
// release included: 0.124 % multibody), 1 g with the tree and the direct
// solve at 0.25 ms (0.034 % after the first second).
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

TEST(LongChain, ThesisSceneRunsWithEightyLinksAtHalfMillisecondStep) {
  for (const char* c : {"multibody", "tree"}) {
    const RunResult r = RunThesis({"tether.links=80", "solver.time_step_s=0.0005", std::string("tether.construction=") + c});
    ASSERT_FALSE(r.fault) << c << ": " << r.fault->ToString();
    EXPECT_LT(MaxStretch(r), 0.002) << c;
  }
}

TEST(LightTether, ThesisSceneRunsWithOneGramTetherAtQuarterMillisecondStep) {
  const RunResult r = RunThesis({"tether.mass_kg=0.001", "tether.construction=tree", "solver.type=dantzig",
                                 "solver.time_step_s=0.00025"});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  EXPECT_LT(MaxStretch(r), 0.001);
}

}  // namespace
}  // namespace tethersim
