// The physics against closed forms (thesis ch. 3 Examples 1 and 2, a hanging
// tether), each a real simulation through Simulation, as `tethersim run` does.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sim_fixture.h"
#include "tethersim/math/grasp_map.h"
#include "validation_record.h"

namespace tethersim {
namespace {

using testing::RecordBound;
using testing::RecordRelativeError;
using testing::RunAndRecord;
using testing::StatOf;

constexpr double kG = 9.81;
// The defaults (multibody chains, their pins solved directly, 10 iterations),
// measured on the symmetric block: +0.0064 % tension, 0.40 % noise (the
// block's slow swing), 1.1e-6 stretch (docs/tether-construction.md's table:
// +0.006 %, 0.0001 %); on the hanging line the CSV's five digits of either
// sensor's tension exact and stretch 4e-15. Before the pins were solved directly
// (50 iterations, row by row): -0.08 %, 0.47 %, 0.115 %, tested at 0.3 %, 1 %
// and 0.2 %.
constexpr double kTensionTol = 2e-4;     // 0.02 %: against the statics answer
constexpr double kNoiseTol = 0.006;      // std/mean over the last 5 s
constexpr double kStretchTol = 1e-5;     // 0.001 % of the length
constexpr double kSettle_s = 1.0;        // samples before this are the release transient
// The 3x2 system leaves the tethers' weight out: measured 0.46 % off (asymmetric block).
constexpr double kMasslessModelTol = 0.01;

// The exact heavy-chain (catenary) tension at the block end of one tether of
// the symmetric suspended block: each tether carries half the block's weight
// at its lower end, its own weight along it, and spans span_x horizontally
// (fixed by symmetry). Bisection on the horizontal tension H in
// span_x = (H / w) (asinh(V1 / H) - asinh(V0 / H)), w the weight per length.
double HeavyChainBlockEnd_N(double block_kg, double tether_kg, double length_m, double span_x_m) {
  const double w = tether_kg * kG / length_m, v0 = 0.5 * block_kg * kG, v1 = v0 + tether_kg * kG;
  auto span = [&](double h) { return h / w * (std::asinh(v1 / h) - std::asinh(v0 / h)); };
  double lo = 1e-9, hi = 1e3;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (span(mid) > span_x_m ? hi : lo) = mid;
  }
  return std::hypot(0.5 * (lo + hi), v0);
}

double SymmetricExact_N(const Scenario& s) {
  const TetherSpec& t = s.tethers[0];
  return HeavyChainBlockEnd_N(s.block.mass_kg, s.tether.mass_kg, t.length_m,
                              std::abs(t.end.point_m.x() - t.block_point_m.x()));
}

// Bounds on the symmetric suspended block: each block end's mean tension
// relative to the catenary, the largest stretch of the length, and the
// tension's std/mean over the last 5 s.
struct CatenaryTolerances {
  double block_end, stretch, noise;
};

// Runs the symmetric suspended block with `set` and checks both tethers
// against the heavy-chain answer; returns the run for the caller's own checks.
testing::Recorded ExpectSymmetricMatchesCatenary(const std::vector<std::string>& set, const CatenaryTolerances& tol) {
  testing::Recorded r = RunAndRecord("scenarios/statics/suspended_symmetric.yaml", set);
  if (r.result.fault) {
    ADD_FAILURE() << r.result.fault->ToString();
    return r;
  }
  const double exact = SymmetricExact_N(r.scenario);
  for (int i = 0; i < 2; ++i) {
    const auto be = StatOf(r, kSettle_s, [i](const auto& s) { return s.tethers[i].block_end_N; });
    EXPECT_NEAR(be.mean, exact, tol.block_end * exact) << "tether " << i;
    const std::string tether = ", tether " + std::to_string(i + 1);
    RecordRelativeError("block-end tension" + tether, "heavy chain (catenary)", be.mean, exact, tol.block_end, "N");
    const auto st = StatOf(r, kSettle_s, [i](const auto& s) { return s.tethers[i].stretch; });
    EXPECT_LT(st.max, tol.stretch) << "tether " << i;
    RecordBound("largest stretch" + tether, "0 (inextensible)", st.max, tol.stretch, "of the length");
    const auto n = StatOf(r, r.scenario.duration_s - 5.0, [i](const auto& s) { return s.tethers[i].tension_N; });
    EXPECT_LT(n.rel_std, tol.noise) << "tether " << i;
    RecordBound("tension std/mean, last 5 s" + tether, "0 (static)", n.rel_std, tol.noise, "of the mean");
    std::printf("tether %d: %+.5f %%, stretch %.2e, noise %.4f %%\n", i, 100 * (be.mean / exact - 1), st.max,
                100 * n.rel_std);
  }
  return r;
}

// The 3x2 system of Example 1 in the world frame about the block's centre:
// G t = (0, M g, 0), G's columns from the measured tether directions at the
// block; least squares.
Eigen::VectorXd Example1Tensions(const testing::Sample& s, double mass_kg) {
  std::vector<PlanarContact> contacts;
  for (const TetherReading& r : s.tethers) {
    const Eigen::Vector2d p(r.p_block_attach_m.x() - s.block.p_WB_m.x(), r.p_block_attach_m.z() - s.block.p_WB_m.z());
    const Eigen::Vector2d u(r.u_block.x(), r.u_block.z());
    contacts.push_back({p, TetherContactAngle(u.normalized()), ContactModel::kTether});
  }
  const Eigen::MatrixXd G = GraspMap(contacts);
  return SolveContactForces(G, Eigen::Vector3d(0, mass_kg * kG, 0), 1e9, {0, 1}).f;
}

TEST(Example1, SymmetricMatchesHeavyChainClosedForm) {
  const auto r = RunAndRecord("scenarios/statics/suspended_symmetric.yaml");
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  // Heavy-chain (catenary) answer at the block end, 0.01 kg tethers: 0.58077 N.
  const double exact = SymmetricExact_N(r.scenario);
  for (int i = 0; i < 2; ++i) {
    const auto st = StatOf(r, kSettle_s, [i](const auto& s) { return s.tethers[i].block_end_N; });
    EXPECT_NEAR(st.mean, exact, kTensionTol * exact) << "tether " << i;
    RecordRelativeError("block-end tension, tether " + std::to_string(i + 1), "heavy chain (catenary)", st.mean, exact,
                        kTensionTol, "N");
  }
}

// The early exit (solver.force_tolerance_N 1e-4 N) with every row
// warm-started from its whole last impulse: the block-end tension keeps the
// heavy-chain answer while a step needs a few iterations of the 50. Measured
// before the pins were solved directly (as asserted): block ends +0.0016 /
// +0.0058 %, stretch 0.0027 %, tension noise 0.870 / 0.866 % against the
// issue's 1 %, 7.6 iterations a step.
TEST(Example1, SymmetricMatchesHeavyChainWithTheEarlyExit) {
  constexpr double kMeanIterationsBelow = 15;
  std::vector<std::string> solver = testing::WholeWarmStartsWithEarlyExit();
  solver.push_back("solver.iterations=50");
  // 0.02 %, 0.01 %, the 1 %.
  const auto r = ExpectSymmetricMatchesCatenary(solver, {2e-4, 1e-4, 0.01});
  EXPECT_LT(r.result.metrics.solver_iterations.mean(), kMeanIterationsBelow);
}

// The pins iterated row by row (solver.direct_pins false) at the defaults of
// commit 4dffcdf, the settings that path needs: 50 iterations, the joints'
// share 0.8, pin_erp 0.02 (docs/tether-construction.md: at the defaults'
// pin_erp 0.1 the pins ring). Measured at those settings: +0.006 %, stretch
// 0.0008 %, noise 0.43 %.
TEST(Example1, SymmetricMatchesHeavyChainWithThePinsRowByRow) {
  ExpectSymmetricMatchesCatenary({"solver.direct_pins=false", "solver.iterations=50",
                                  "solver.joint_warmstarting_factor=0.8", "solver.pin_erp=0.02"},
                                 {kTensionTol, 2e-5, kNoiseTol});
}

TEST(Example1, SymmetricAndAsymmetricMatchThe3x2System) {
  for (const char* file : {"scenarios/statics/suspended_symmetric.yaml", "scenarios/statics/suspended_asymmetric.yaml"}) {
    const auto r = RunAndRecord(file);
    ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
    const auto& last = r.samples.back();
    const Eigen::VectorXd t = Example1Tensions(last, r.scenario.block.mass_kg);
    for (int i = 0; i < 2; ++i) {
      const auto st = StatOf(r, r.scenario.duration_s - 2.0, [i](const auto& s) { return s.tethers[i].block_end_N; });
      EXPECT_NEAR(st.mean, t(i), kMasslessModelTol * t(i)) << file << " tether " << i;
      RecordRelativeError(std::string(std::strstr(file, "asym") ? "asymmetric" : "symmetric") +
                              " block: block-end tension, tether " + std::to_string(i + 1),
                          "massless 3x2 system G t = (0, M g, 0)", st.mean, t(i), kMasslessModelTol, "N");
    }
  }
}

TEST(HangingTether, TopSensorReadsTetherPlusLoad) {
  const auto r = RunAndRecord("scenarios/statics/hanging.yaml");
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const double M = r.scenario.block.mass_kg, m = r.scenario.tether.mass_kg;
  const auto top = StatOf(r, kSettle_s, [](const auto& s) { return s.tethers[0].far_end_N; });
  const auto bottom = StatOf(r, kSettle_s, [](const auto& s) { return s.tethers[0].block_end_N; });
  EXPECT_NEAR(top.mean, (M + m) * kG, kTensionTol * (M + m) * kG);
  EXPECT_NEAR(bottom.mean, M * kG, kTensionTol * M * kG);
  RecordRelativeError("top sensor", "(M + m) g", top.mean, (M + m) * kG, kTensionTol, "N");
  RecordRelativeError("bottom sensor", "M g", bottom.mean, M * kG, kTensionTol, "N");
}

TEST(TetherQuality, StretchUnderOneNewtonAndNoise) {
  // ~1 N: the hanging line carries 0.98 N at the bottom and 1.08 N at the top.
  const auto h = RunAndRecord("scenarios/statics/hanging.yaml");
  ASSERT_FALSE(h.result.fault);
  const auto stretch = StatOf(h, kSettle_s, [](const auto& s) { return s.tethers[0].stretch; });
  EXPECT_LT(stretch.max, kStretchTol);
  RecordBound("hanging line: largest stretch", "0 (inextensible)", stretch.max, kStretchTol, "of the length");
  // Noise of the measured tension over the last 5 s of the suspended block.
  const auto r = RunAndRecord("scenarios/statics/suspended_symmetric.yaml");
  ASSERT_FALSE(r.result.fault);
  for (int i = 0; i < 2; ++i) {
    const auto n = StatOf(r, r.scenario.duration_s - 5.0, [i](const auto& s) { return s.tethers[i].tension_N; });
    EXPECT_LT(n.rel_std, kNoiseTol) << "tether " << i;
    const std::string tether = ", tether " + std::to_string(i + 1);
    RecordBound("suspended block: tension std/mean, last 5 s" + tether, "0 (static)", n.rel_std, kNoiseTol,
                "of the mean");
    const auto st = StatOf(r, kSettle_s, [i](const auto& s) { return s.tethers[i].stretch; });
    EXPECT_LT(st.max, kStretchTol) << "tether " << i;
    RecordBound("suspended block: largest stretch" + tether, "0 (inextensible)", st.max, kStretchTol, "of the length");
  }
}

TEST(Example2, SlidesOnlyAboveMuTimesNormalForce) {
  const auto r = RunAndRecord("scenarios/statics/friction_onset.yaml");
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const double mu = r.scenario.block.ground_mu, M = r.scenario.block.mass_kg;
  const double x0 = r.samples.front().block.p_WB_m.x();
  // Onset: the first sample where the block has moved 0.5 mm.
  const testing::Sample* onset = nullptr;
  for (const auto& s : r.samples) {
    if (s.block.p_WB_m.x() - x0 > 5e-4) {
      onset = &s;
      break;
    }
  }
  ASSERT_NE(onset, nullptr) << "the block never slid";
  // Statics at onset: pull_x = mu (M g - f_z), f_z the tether's vertical pull on the block.
  const Eigen::Vector3d f = onset->tethers[0].f_block_N;
  const double limit = mu * (M * kG - f.z());
  EXPECT_NEAR(f.x(), limit, 0.05 * limit) << "onset at t = " << onset->t_s;
  RecordRelativeError("pull at breakaway (first 0.5 mm of slide)", "mu (M g - f_z)", f.x(), limit, 0.05, "N");
  // Thesis Example 2 in its own terms: t > mu M g (within 5 %, tether weight included above).
  EXPECT_GT(f.x(), 0.95 * mu * M * kG);
  // Until breakaway, wherever the pull is below 95 % of the limit the block stays put.
  for (const auto& s : r.samples) {
    if (&s == onset) break;
    if (s.tethers[0].f_block_N.x() < 0.95 * mu * (M * kG - s.tethers[0].f_block_N.z())) {
      ASSERT_LT(std::abs(s.block.p_WB_m.x() - x0), 2e-4) << "crept at t = " << s.t_s;
    }
  }
}

// The tree construction (the block as the base of one multibody, each tether
// a branch pinned at its far end only), at the iterative solver's defaults
// (the far pins solved directly, 10 iterations) and with the MLCP (Dantzig)
// solve of every row. Measured on the symmetric block: +0.007 % and 0.0001 %
// stretch either way (docs/tether-construction.md; -0.036 % and 0.057 % at 50
// iterations row by row); noise 0.44 % (the block's swing).
struct TreeCase {
  const char* solver;
  double tension_tol, stretch_tol;
};

class TreeConstruction : public ::testing::TestWithParam<TreeCase> {};

TEST_P(TreeConstruction, SymmetricBlockEndAndStretch) {
  const TreeCase& c = GetParam();
  ExpectSymmetricMatchesCatenary({"tether.construction=tree", std::string("solver.type=") + c.solver},
                                 {c.tension_tol, c.stretch_tol, kNoiseTol});
}

TEST_P(TreeConstruction, HangingTopReadsTetherPlusLoadBottomLoad) {
  const TreeCase& c = GetParam();
  const auto r = RunAndRecord("scenarios/statics/hanging.yaml",
                              {"tether.construction=tree", std::string("solver.type=") + c.solver});
  ASSERT_FALSE(r.result.fault) << r.result.fault->ToString();
  const double M = r.scenario.block.mass_kg, m = r.scenario.tether.mass_kg;
  const auto top = StatOf(r, kSettle_s, [](const auto& s) { return s.tethers[0].far_end_N; });
  const auto bottom = StatOf(r, kSettle_s, [](const auto& s) { return s.tethers[0].block_end_N; });
  EXPECT_NEAR(top.mean, (M + m) * kG, c.tension_tol * (M + m) * kG);
  EXPECT_NEAR(bottom.mean, M * kG, c.tension_tol * M * kG);
  RecordRelativeError("top sensor", "(M + m) g", top.mean, (M + m) * kG, c.tension_tol, "N");
  RecordRelativeError("bottom sensor (the branch's momentum balance)", "M g", bottom.mean, M * kG, c.tension_tol, "N");
}

// Light tethers (1 g; 0.2 g, a fishing line) on the symmetric block. With
// the links' own inertia they tear at 1 ms with every construction and
// solver (the explicit integration of the light links is unstable there;
// docs/tether-construction.md). First the tree with the direct MLCP solve,
// each link's rotational inertia scaled by 20 and no floor (as measured
// before the floor): block end within 0.001 % of the catenary, stretch below
// 1e-7, noise 0.05 % (1 g) and 0.01 % (0.2 g).
class LightTether : public ::testing::TestWithParam<double> {};

void ExpectLightTetherMatchesCatenary(double tether_kg, std::vector<std::string> set, const CatenaryTolerances& tol) {
  set.push_back("tether.mass_kg=" + std::to_string(tether_kg));
  ExpectSymmetricMatchesCatenary(set, tol);
}

TEST_P(LightTether, SymmetricBlockEndMatchesCatenary) {
  ExpectLightTetherMatchesCatenary(GetParam(),
                                   {"tether.construction=tree", "solver.type=dantzig", "tether.link_inertia_scale=20",
                                    "tether.stable_tension_N=0"},
                                   {2e-4, 1e-5, 0.002});
}

// The same at the defaults: multibody chains, the pins solved directly, and
// no inertia set by hand, the links' raised by the default floor
// (tether.stable_tension_N; by 8.9 at 1 g and 45 at 0.2 g). Measured: block
// end +2.6e-6 and -2e-7 of the catenary, stretch 9.1e-8 and 1.5e-8, noise
// 0.048 % and 0.0093 %.
TEST_P(LightTether, SymmetricBlockEndMatchesCatenaryAtTheDefaults) {
  ExpectLightTetherMatchesCatenary(GetParam(), {}, {1e-5, 5e-7, 0.001});
}

INSTANTIATE_TEST_SUITE_P(Masses, LightTether, ::testing::Values(0.001, 0.0002), [](const auto& info) {
  return info.param > 0.0005 ? std::string("OneGram") : std::string("FifthOfAGram");
});

INSTANTIATE_TEST_SUITE_P(Solvers, TreeConstruction,
                         ::testing::Values(TreeCase{"sequential_impulse", 0.0003, 1e-5},
                                           TreeCase{"dantzig", 0.0003, 1e-5}),
                         [](const auto& info) { return std::string(info.param.solver); });

}  // namespace
}  // namespace tethersim
