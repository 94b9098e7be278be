// Long and light tethers in the thesis scene (2 robots, controller on): 80
// links per tether, a 1 g and a 0.2 g tether (a fishing line), at the
// defaults. With the links' own rotational inertia they tear at the 1 ms step
// (the explicit integration of the light links is unstable there, whatever
// the construction or solver; docs/tether-construction.md); the default
// floor (tether.stable_tension_N, stable_mode_phase_rad) raises a light or
// short link's inertia until the chain's fastest mode turns at most 0.5 rad
// a step at 0.25 N, and they run. Measured over these 3 s, the largest
// stretch: 80 links 0.041 % (multibody) and 0.074 % (tree), 1 g 0.024 %,
// 0.2 g 0.034 %, against the 0.1 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "sim_fixture.h"
#include "validation_record.h"

namespace tethersim {
namespace {

double MaxStretch(const RunResult& r) {
  double m = 0.0;
  for (const TetherMetrics& t : r.metrics.tethers) m = std::max(m, t.stretch.max());
  return m;
}

RunResult RunThesis(const std::vector<std::string>& extra, double duration_s = 3.0) {
  std::vector<std::string> set = {"control.enabled=true", "control.target_angle_rad=-0.5",
                                  "duration_s=" + std::to_string(duration_s)};
  set.insert(set.end(), extra.begin(), extra.end());
  Simulation sim(LoadScenario("", set));
  return sim.Run({}, {}, {});
}

constexpr double kLightStretchTol = 0.001;   // the 0.1 %

void ExpectEightyLinksRun(const std::string& construction) {
  const RunResult r =
      RunThesis({"tether.links=80", "tether.construction=" + construction});
  ASSERT_FALSE(r.fault) << construction << ": " << r.fault->ToString();
  std::printf("80 links, %s: stretch %.4f %%\n", construction.c_str(), 100 * MaxStretch(r));
  EXPECT_LT(MaxStretch(r), kLightStretchTol) << construction;
  testing::RecordBound("80 links (" + construction + "): largest stretch, 3 s", "0 (inextensible)", MaxStretch(r),
                       kLightStretchTol, "of the length");
}

TEST(LongChain, ThesisSceneRunsWithEightyLinks) { ExpectEightyLinksRun("multibody"); }
TEST(LongChain, ThesisSceneRunsWithEightyLinksAsATree) { ExpectEightyLinksRun("tree"); }

TEST(LightTether, ThesisSceneRunsWithOneGramTether) {
  const RunResult r = RunThesis({"tether.mass_kg=0.001"});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  std::printf("1 g: stretch %.4f %%\n", 100 * MaxStretch(r));
  EXPECT_LT(MaxStretch(r), kLightStretchTol);
  testing::RecordBound("1 g tether: largest stretch, 3 s", "0 (inextensible)", MaxStretch(r), kLightStretchTol,
                       "of the length");
}

TEST(LightTether, ThesisSceneRunsWithFifthOfAGramTether) {
  const RunResult r = RunThesis({"tether.mass_kg=0.0002"});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  std::printf("0.2 g: stretch %.4f %%\n", 100 * MaxStretch(r));
  EXPECT_LT(MaxStretch(r), kLightStretchTol);
  testing::RecordBound("0.2 g tether: largest stretch, 3 s", "0 (inextensible)", MaxStretch(r), kLightStretchTol,
                       "of the length");
}

// The floor leaves the default tether (20 links of 0.5 g, 37 mm and 28 mm
// long) as it is, so the paper set is what it was: a run without it ends in
// the same bits.
TEST(InertiaFloor, LeavesTheDefaultTetherAlone) {
  const RunResult with = RunThesis({}, 0.5);
  const RunResult without = RunThesis({"tether.stable_tension_N=0"}, 0.5);
  ASSERT_FALSE(with.fault);
  ASSERT_FALSE(without.fault);
  EXPECT_EQ(with.final_block.p_WB_m, without.final_block.p_WB_m);
  EXPECT_EQ(with.final_block.R_WB.coeffs(), without.final_block.R_WB.coeffs());
}

// Without it (and with the links' own inertia) the 0.2 g tether tears, as
// measured before the floor (stretch 26 % at 1.5 s in rotate_velocity): the
// floor is what makes the light tethers above run.
TEST(InertiaFloor, IsWhatKeepsTheFifthOfAGramTetherWhole) {
  const RunResult r = RunThesis({"tether.mass_kg=0.0002", "tether.stable_tension_N=0"});
  ASSERT_TRUE(r.fault) << "the 0.2 g tether ran with its links' own inertia: the floor may no longer be needed";
  std::printf("without the floor: %s\n", r.fault->ToString().c_str());
}

// The tree with the direct MLCP solve, as these ran before the pins were
// solved directly and before the floor, the inertia scaled by hand by 16 (the
// floor's own factor here is 6.3): 1 g stretched 0.088 % at 50 iterations
// (the MLCP solve falls back on them); at the default 10 it is 0.51 %.
TEST(LightTether, ThesisSceneRunsWithOneGramTetherAsATreeWithTheMlcpSolve) {
  const RunResult r = RunThesis({"tether.mass_kg=0.001", "tether.construction=tree", "solver.type=dantzig",
                                 "tether.link_inertia_scale=16", testing::kConvergedRows});
  ASSERT_FALSE(r.fault) << r.fault->ToString();
  EXPECT_LT(MaxStretch(r), kLightStretchTol);
}

}  // namespace
}  // namespace tethersim
