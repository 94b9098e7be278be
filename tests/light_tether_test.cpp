// Issue 10's light-tether target not met yet (label known_failing, left out
// of scripts/test.sh): a 0.2 g tether between the block and the robots
// stretches below 0.1 %. Measured (docs/tether-construction.md): with the
// tree, the direct solve and the links' rotational inertia scaled by 20 it
// runs at 1 ms but stretches 0.33 % at the robot's pin.
#include <gtest/gtest.h>

#include <algorithm>

#include "sim_fixture.h"

namespace tethersim {
namespace {

TEST(LightTether, ThesisSceneWithFifthOfAGramTetherStretchesBelowATenthPercentKnownFailing) {
  Simulation sim(LoadScenario("", {"control.enabled=true", "control.target_angle_rad=-0.5", "duration_s=3",
                                   "tether.mass_kg=0.0002", "tether.construction=tree", "solver.type=dantzig",
                                   "tether.link_inertia_scale=20"}));
  const RunResult r = sim.Run({}, {}, {});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  double m = 0.0;
  for (const TetherMetrics& t : r.metrics.tethers) m = std::max(m, t.stretch.max());
  EXPECT_LT(m, 0.001);
}

}  // namespace
}  // namespace tethersim
