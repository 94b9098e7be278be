// The static-friction pivot allocation against a brute-force search over a
// fine tension grid, and its constraints one by one.
#include <gtest/gtest.h>

#include <cmath>

#include "tethersim/math/friction_allocation.h"
#include "tethersim/math/grasp_map.h"

namespace tethersim {
namespace {

// Two tethers about a pivot at the origin, as in the thesis's set-up at a
// tilt: tether 1 at the top pulling left and down, tether 2 at the raised
// lower corner pulling right and slightly down.
PivotFrictionProblem TwoTethers(double tau, double fx = 0.0) {
  PivotFrictionProblem p;
  const std::vector<PlanarContact> c = {
      {{-0.24, 0.44}, TetherContactAngle(Eigen::Vector2d(-0.78, -0.62).normalized()), ContactModel::kTether},
      {{0.26, 0.14}, TetherContactAngle(Eigen::Vector2d(0.98, -0.17).normalized()), ContactModel::kTether}};
  p.tethers = GraspMap(c);
  p.wrench = Eigen::Vector3d(fx, 0.0, tau);
  p.weight_N = 0.981;
  p.mu = 0.25;
  p.min_N = 0.1;
  p.max_N = 3.0;
  return p;
}

bool Feasible(const PivotFrictionProblem& p, const Eigen::VectorXd& t, double torque_tol) {
  if (std::abs(p.tethers.row(2).dot(t) - p.wrench(2)) > torque_tol) return false;
  if (t.minCoeff() < p.min_N - 1e-12 || t.maxCoeff() > p.max_N + 1e-12) return false;
  const double ft = p.wrench(0) - p.tethers.row(0).dot(t);
  const double n = p.weight_N + p.wrench(1) - p.tethers.row(1).dot(t);
  return n >= 0 && std::abs(ft) <= p.mu * n + 1e-12;
}

TEST(PivotFriction, MeetsEveryConstraintAndIsTheLeastTotalTension) {
  for (double tau : {-0.2, -0.05, 0.0, 0.03, 0.1, 0.25}) {
    for (double fx : {-0.1, 0.0, 0.1}) {
      const PivotFrictionProblem p = TwoTethers(tau, fx);
      const PivotFrictionAllocation a = AllocateWithPivotFriction(p);
      // Brute force: walk tension 2 on a fine grid, tension 1 from the torque row.
      double best = INFINITY;
      for (double t2 = p.min_N; t2 <= p.max_N; t2 += 1e-4) {
        const double t1 = (p.wrench(2) - p.tethers(2, 1) * t2) / p.tethers(2, 0);
        const Eigen::Vector2d t(t1, t2);
        if (Feasible(p, t, 1e-9)) best = std::min(best, t.sum());
      }
      SCOPED_TRACE("tau " + std::to_string(tau) + " fx " + std::to_string(fx));
      ASSERT_EQ(a.feasible, std::isfinite(best));
      if (!a.feasible) continue;
      EXPECT_TRUE(Feasible(p, a.tension_N, 1e-9));
      EXPECT_NEAR(a.tension_N.sum(), best, 2e-4);  // the grid's resolution
      EXPECT_LE(a.tension_N.sum(), best + 1e-9);
      EXPECT_NEAR(a.friction_N, p.wrench(0) - p.tethers.row(0).dot(a.tension_N), 1e-12);
    }
  }
}

TEST(PivotFriction, OneTetherAtItsMinimumWhenFrictionAllows) {
  // A tipping torque with ample friction: tether 1 pulls, tether 2 only
  // keeps its minimum.
  PivotFrictionProblem p = TwoTethers(0.05);
  p.mu = 1.0;
  const PivotFrictionAllocation tip = AllocateWithPivotFriction(p);
  ASSERT_TRUE(tip.feasible);
  EXPECT_NEAR(tip.tension_N(1), 0.1, 1e-12);
  EXPECT_GT(tip.tension_N(0), 0.1);
  // A restoring torque: the other way round.
  p = TwoTethers(-0.05);
  p.mu = 1.0;
  const PivotFrictionAllocation back = AllocateWithPivotFriction(p);
  ASSERT_TRUE(back.feasible);
  EXPECT_NEAR(back.tension_N(0), 0.1, 1e-12);
  EXPECT_GT(back.tension_N(1), 0.1);
}

TEST(PivotFriction, WithLittleFrictionTheConeBindsInstead) {
  // A larger tipping torque with mu = 0.05: tether 2 at its minimum would
  // leave more horizontal force than the pivot can hold, so it pulls more and
  // the pivot works at the edge of its cone.
  PivotFrictionProblem p = TwoTethers(0.2);
  p.mu = 0.05;
  const PivotFrictionAllocation a = AllocateWithPivotFriction(p);
  ASSERT_TRUE(a.feasible);
  EXPECT_GT(a.tension_N(1), 0.1 + 1e-6);
  EXPECT_NEAR(std::abs(a.friction_N), p.mu * a.normal_N, 1e-9);
}

TEST(PivotFriction, ReportsInfeasibleWithoutFriction) {
  // With mu = 0 and a horizontal force asked that the tethers cannot give
  // while keeping the torque inside the tension limits.
  PivotFrictionProblem p = TwoTethers(0.0, 5.0);
  p.mu = 0.0;
  const PivotFrictionAllocation a = AllocateWithPivotFriction(p);
  EXPECT_FALSE(a.feasible);
  EXPECT_EQ(a.tension_N.size(), 0);
}

TEST(PivotFriction, ThreeTethersMatchTheGridToo) {
  PivotFrictionProblem p = TwoTethers(0.08);
  p.tethers.conservativeResize(3, 3);
  p.tethers.col(2) = GraspMap({{{0.1, 0.3}, TetherContactAngle(Eigen::Vector2d(0.6, -0.8)), ContactModel::kTether}});
  const PivotFrictionAllocation a = AllocateWithPivotFriction(p);
  ASSERT_TRUE(a.feasible);
  EXPECT_TRUE(Feasible(p, a.tension_N, 1e-9));
  double best = INFINITY;
  for (double t2 = p.min_N; t2 <= 1.5; t2 += 2e-3)
    for (double t3 = p.min_N; t3 <= 1.5; t3 += 2e-3) {
      const double t1 = (p.wrench(2) - p.tethers(2, 1) * t2 - p.tethers(2, 2) * t3) / p.tethers(2, 0);
      const Eigen::Vector3d t(t1, t2, t3);
      if (Feasible(p, t, 1e-9)) best = std::min(best, t.sum());
    }
  ASSERT_TRUE(std::isfinite(best));
  EXPECT_LE(a.tension_N.sum(), best + 1e-9);
  EXPECT_NEAR(a.tension_N.sum(), best, 1e-2);
}

}  // namespace
}  // namespace tethersim
