// The LP tension allocation: on the planar pivot problem it finds the least
// total tension that a brute-force grid over the tensions finds, it returns
// the closest wrench with its residual when the wrench is out of reach,
// respects per-tether bounds, smooths, and gives wrench margins.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "tethersim/math/grasp_map.h"
#include "tethersim/math/spatial_grasp_map.h"
#include "tethersim/math/wrench_allocation.h"
#include "allocation_problems.h"

namespace tethersim {

// Test names and messages say clp or glpk.
void PrintTo(LpSolver s, std::ostream* os) { *os << ToString(s); }

namespace {

// Every case runs with both simplex codes.
class Allocation : public ::testing::TestWithParam<LpSolver> {};

// The thesis's set-up at a tilt, about the pivot at the origin: tether 1 at
// the top pulling left and down, tether 2 at the raised lower corner pulling
// right and slightly down.
const Eigen::Vector2d kU1 = Eigen::Vector2d(-0.78, -0.62).normalized();
const Eigen::Vector2d kU2 = Eigen::Vector2d(0.98, -0.17).normalized();
const Eigen::Vector2d kP1(-0.24, 0.44), kP2(0.26, 0.14);
constexpr double kWeight = 0.981, kMu = 0.25, kMin = 0.1, kMax = 3.0;

AllocationProblem Spatial(double tau_planar, double fx, LpSolver solver) {
  std::vector<SpatialContact> tethers(2);
  tethers[0].p_OC = {kP1.x(), 0, kP1.y()};
  tethers[0].n_O = {kU1.x(), 0, kU1.y()};
  tethers[1].p_OC = {kP2.x(), 0, kP2.y()};
  tethers[1].n_O = {kU2.x(), 0, kU2.y()};
  SpatialContact pivot;
  pivot.model = SpatialContactModel::kFrictionCone;
  pivot.mu = kMu;
  pivot.facets = 4;
  AllocationProblem p;
  p.tethers = SpatialGraspMap(tethers);
  p.contacts = SpatialGraspMap({pivot});
  p.min_N = Eigen::Vector2d::Constant(kMin);
  p.max_N = Eigen::Vector2d::Constant(kMax);
  p.wrench << fx, 0, kWeight, 0, -tau_planar, 0;   // the contacts carry the weight too
  p.solver = solver;
  return p;
}

// Brute force on the planar problem: walk tension 2 on a fine grid, tension 1
// from the moment row; keep the least total that meets the pivot's cone.
double GridLeastTotal(double tau, double fx) {
  const Eigen::Matrix<double, 3, 2> G = GraspMap({{kP1, TetherContactAngle(kU1), ContactModel::kTether},
                                                  {kP2, TetherContactAngle(kU2), ContactModel::kTether}});
  double best = INFINITY;
  for (double t2 = kMin; t2 <= kMax; t2 += 1e-4) {
    const double t1 = (tau - G(2, 1) * t2) / G(2, 0);
    if (t1 < kMin - 1e-12 || t1 > kMax + 1e-12) continue;
    const double ft = fx - G(0, 0) * t1 - G(0, 1) * t2;
    const double n = kWeight - G(1, 0) * t1 - G(1, 1) * t2;
    if (n >= 0 && std::abs(ft) <= kMu * n + 1e-12) best = std::min(best, t1 + t2);
  }
  return best;
}

TEST_P(Allocation, FindsTheLeastTotalTensionOfABruteForceGrid) {
  int feasible = 0;
  for (double tau : {-0.2, -0.05, 0.0, 0.03, 0.1, 0.25, 0.6, 2.0}) {
    for (double fx : {-0.1, 0.0, 0.1}) {
      SCOPED_TRACE("tau " + std::to_string(tau) + " fx " + std::to_string(fx));
      const double best = GridLeastTotal(tau, fx);
      const WrenchAllocation a = AllocateWrench(Spatial(tau, fx, GetParam()));
      ASSERT_NE(a.status, AllocationStatus::kFailed);
      EXPECT_EQ(a.status == AllocationStatus::kOk, std::isfinite(best));
      if (!std::isfinite(best)) {
        EXPECT_GT(a.force_residual_N + a.moment_residual_N_m, 1e-7);
        continue;
      }
      ++feasible;
      EXPECT_NEAR(a.tension_N.sum(), best, 2e-4);   // the grid's resolution
      EXPECT_LE(a.tension_N.sum(), best + 1e-9);
      EXPECT_LT(a.residual.cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_GE(a.tension_N.minCoeff(), kMin - 1e-12);
      EXPECT_LE(a.tension_N.maxCoeff(), kMax + 1e-12);
    }
  }
  EXPECT_GE(feasible, 12);   // the grid covers both outcomes
}

TEST_P(Allocation, MarginIsTheLargestExtraWrench) {
  // One tether along +x (at most 1.4 N) and a block on four sliding corners
  // (mu 0.5, weight 0.981 N): the largest push beyond friction is 1.4 - 0.4905 N.
  SpatialContact t;
  t.n_O = Eigen::Vector3d::UnitX();
  t.p_OC = Eigen::Vector3d(0.15, 0, 0.0);
  std::vector<SpatialContact> corners;
  for (double sx : {-0.15, 0.15})
    for (double sy : {-0.15, 0.15}) {
      SpatialContact g;
      g.model = SpatialContactModel::kSliding;
      g.t_O = Eigen::Vector3d::UnitX();
      g.mu = 0.5;
      g.p_OC = Eigen::Vector3d(sx, sy, 0);
      corners.push_back(g);
    }
  AllocationProblem p;
  p.solver = GetParam();
  p.tethers = SpatialGraspMap({t});
  p.contacts = SpatialGraspMap(corners);
  p.min_N = Eigen::VectorXd::Constant(1, 0.1);
  p.max_N = Eigen::VectorXd::Constant(1, 1.4);
  p.wrench << 0, 0, 0.981, 0, 0, 0;
  Wrench d = Wrench::Zero();
  d(0) = 1;
  const WrenchMargin m = MaxWrenchAlong(p, d);
  ASSERT_TRUE(m.solved);
  EXPECT_NEAR(m.s, 1.4 - 0.5 * 0.981, 1e-9);
  ASSERT_EQ(m.at_max.size(), 1u);
  // Sliding the other way (friction now along +x) is impossible: a negative
  // margin, the friction it lacks plus the tether's minimum.
  for (SpatialContact& g : corners) g.t_O = -Eigen::Vector3d::UnitX();
  p.contacts = SpatialGraspMap(corners);
  d(0) = -1;
  EXPECT_NEAR(MaxWrenchAlong(p, d).s, -(0.1 + 0.5 * 0.981), 1e-9);
}

TEST_P(Allocation, OutOfReachGivesTheClosestWrenchAndItsResidual) {
  // One tether along +x at the origin, at most 1 N; 2.5 N asked.
  SpatialContact t;
  t.n_O = Eigen::Vector3d::UnitX();
  AllocationProblem p;
  p.solver = GetParam();
  p.tethers = SpatialGraspMap({t});
  p.min_N = Eigen::VectorXd::Constant(1, 0.1);
  p.max_N = Eigen::VectorXd::Constant(1, 1.0);
  p.wrench << 2.5, 0, 0, 0, 0, 0;
  const WrenchAllocation a = AllocateWrench(p);
  EXPECT_EQ(a.status, AllocationStatus::kInfeasible);
  EXPECT_NEAR(a.tension_N(0), 1.0, 1e-12);
  EXPECT_NEAR(a.force_residual_N, 1.5, 1e-9);
  EXPECT_NEAR(a.residual(0), 1.5, 1e-9);
  ASSERT_EQ(a.at_max.size(), 1u);
  // A per-tether bound below the minimum is raised to it.
  p.max_N(0) = 0.05;
  EXPECT_NEAR(AllocateWrench(p).tension_N(0), 0.1, 1e-12);
}

TEST_P(Allocation, ThreeTethersTurnABlockOnTheGround) {
  // Three tethers 120 degrees apart, tangent to a 0.2 m circle, turn about z;
  // four sticking corners carry the weight. The least-tension solution is
  // symmetric and meets the moment exactly.
  std::vector<SpatialContact> tethers(3);
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * M_PI * i / 3.0;
    tethers[static_cast<std::size_t>(i)].p_OC = {0.2 * std::cos(a), 0.2 * std::sin(a), 0.0};
    tethers[static_cast<std::size_t>(i)].n_O = {-std::sin(a), std::cos(a), 0.0};
  }
  std::vector<SpatialContact> corners;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      SpatialContact c;
      c.model = SpatialContactModel::kFrictionless;
      c.p_OC = {0.15 * sx, 0.15 * sy, -0.25};
      corners.push_back(c);
    }
  AllocationProblem p;
  p.solver = GetParam();
  p.tethers = SpatialGraspMap(tethers);
  p.contacts = SpatialGraspMap(corners);
  p.min_N = Eigen::VectorXd::Constant(3, 0.1);
  p.max_N = Eigen::VectorXd::Constant(3, 3.0);
  p.wrench << 0, 0, 0.981, 0, 0, 0.12;
  const WrenchAllocation a = AllocateWrench(p);
  ASSERT_EQ(a.status, AllocationStatus::kOk);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.tension_N(i), 0.2, 1e-9);
  EXPECT_NEAR(a.contact.sum(), 0.981, 1e-9);
  // Two tethers cannot turn it without pushing it sideways.
  AllocationProblem two = p;
  two.tethers = p.tethers.leftCols(2);
  two.min_N = p.min_N.head(2);
  two.max_N = p.max_N.head(2);
  EXPECT_EQ(AllocateWrench(two).status, AllocationStatus::kInfeasible);
}

TEST_P(Allocation, SmoothingKeepsTheLastTensionsWhenTheyStillWork) {
  // Two parallel tethers share a pull: every split of 1 N is optimal for the
  // total; with smoothing the last split is kept, not a vertex.
  std::vector<SpatialContact> t(2);
  t[0].n_O = t[1].n_O = Eigen::Vector3d::UnitX();
  AllocationProblem p;
  p.solver = GetParam();
  p.tethers = SpatialGraspMap(t);
  p.min_N = Eigen::Vector2d::Constant(0.1);
  p.max_N = Eigen::Vector2d::Constant(3.0);
  p.wrench << 1.0, 0, 0, 0, 0, 0;
  p.previous_N = Eigen::Vector2d(0.37, 0.63);
  p.smooth_weight = 0.5;
  const WrenchAllocation a = AllocateWrench(p);
  ASSERT_EQ(a.status, AllocationStatus::kOk);
  EXPECT_NEAR(a.tension_N(0), 0.37, 1e-9);
  EXPECT_NEAR(a.tension_N(1), 0.63, 1e-9);
}

TEST_P(Allocation, BadInputFailsWithoutNaN) {
  AllocationProblem p;
  p.solver = GetParam();
  EXPECT_EQ(AllocateWrench(p).status, AllocationStatus::kFailed);
  SpatialContact t;
  p.tethers = SpatialGraspMap({t});
  p.min_N = Eigen::VectorXd::Constant(1, 0.1);
  p.max_N = Eigen::VectorXd::Constant(1, 1.0);
  p.wrench(0) = std::nan("");
  const WrenchAllocation a = AllocateWrench(p);
  EXPECT_EQ(a.status, AllocationStatus::kFailed);
  EXPECT_TRUE(a.tension_N.allFinite());
}

// The two codes reach the same optimum on the benchmark's problems (tethers
// around a box on its edge or flat, tipping and sliding wrenches, with
// smoothing): the same objective and the same applied wrench.
TEST(WrenchAllocationCodes, ClpAndGlpkAgree) {
  int compared = 0;
  for (int n : {2, 3, 5, 8}) {
    for (bool flat : {false, true}) {
      AllocationProblem p = SpreadTethersProblem(n, flat);
      const WrenchAllocation clp = AllocateWrench(p);
      p.solver = LpSolver::kGlpk;
      const WrenchAllocation glpk = AllocateWrench(p);
      SCOPED_TRACE("n " + std::to_string(n) + (flat ? " flat" : " tipped"));
      ASSERT_NE(clp.status, AllocationStatus::kFailed);
      EXPECT_EQ(clp.status, glpk.status);
      // Same objective; the tensions themselves may differ where the optimum is a face.
      const auto objective = [&](const WrenchAllocation& a) {
        return a.tension_N.sum() + p.smooth_weight * (a.tension_N - p.previous_N).cwiseAbs().sum() +
               (p.residual_weight.cwiseProduct(a.residual.cwiseAbs())).sum();
      };
      EXPECT_NEAR(objective(clp), objective(glpk), 1e-9);
      EXPECT_LT((clp.achieved - glpk.achieved).cwiseAbs().maxCoeff(), 1e-9);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 8);
}

std::string SolverName(const ::testing::TestParamInfo<LpSolver>& i) { return ToString(i.param); }
INSTANTIATE_TEST_SUITE_P(Codes, Allocation, ::testing::Values(LpSolver::kClp, LpSolver::kGlpk), SolverName);

}  // namespace
}  // namespace tethersim
