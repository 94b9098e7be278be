// SolveLinearProgramme with each simplex code: every bound type GLPK and CLP
// distinguish, an unbounded and an infeasible programme, and malformed input
// refused without reaching the code (GLPK would abort the process).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <ostream>

#include "tethersim/math/linear_programme.h"

namespace tethersim {

void PrintTo(LpSolver s, std::ostream* os) { *os << ToString(s); }

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

class Lp : public ::testing::TestWithParam<LpSolver> {};

// min x0 - x1 + 2 x2 + x3 - 0.5 x4 subject to x0 + x1 + x2 + x3 + x4 = 4
// (fixed row) and x0 - x4 >= -1 (lower-bounded row), with x0 in [1, inf)
// (lower), x1 in (-inf, 2] (upper), x2 in [0.5, 0.5] (fixed), x3 in [0, 3]
// (double), x4 free. With x3 = 3.5 - x0 - x1 - x4 the cost is
// 4.5 - 2 x1 - 1.5 x4: x1 to its bound 2, x0 to its bound 1, x3 to 0, so
// x4 = 0.5 (x4 <= x0 + 1 holds).
LinearProgramme Bounds() {
  LinearProgramme lp;
  lp.rows = 2;
  lp.AddColumn({{0, 1.0}, {1, 1.0}}, 1.0, kInf, 1.0);
  lp.AddColumn({{0, 1.0}}, -kInf, 2.0, -1.0);
  lp.AddColumn({{0, 1.0}}, 0.5, 0.5, 2.0);
  lp.AddColumn({{0, 1.0}}, 0.0, 3.0, 1.0);
  lp.AddColumn({{0, 1.0}, {1, -1.0}}, -kInf, kInf, -0.5);
  lp.row_lower = {4.0, -1.0};
  lp.row_upper = {4.0, kInf};
  return lp;
}

TEST_P(Lp, HonoursEveryBoundType) {
  const LpSolution s = SolveLinearProgramme(Bounds(), GetParam());
  ASSERT_EQ(s.status, LpStatus::kOptimal);
  ASSERT_EQ(s.x.size(), 5u);
  EXPECT_NEAR(s.x[0], 1.0, 1e-12);
  EXPECT_NEAR(s.x[1], 2.0, 1e-12);
  EXPECT_NEAR(s.x[2], 0.5, 1e-12);
  EXPECT_NEAR(s.x[3], 0.0, 1e-12);
  EXPECT_NEAR(s.x[4], 0.5, 1e-12);
  // Primal first, the same optimum.
  const LpSolution p = SolveLinearProgramme(Bounds(), GetParam(), true);
  ASSERT_EQ(p.status, LpStatus::kOptimal);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(p.x[static_cast<std::size_t>(j)], s.x[static_cast<std::size_t>(j)], 1e-12);
}

TEST_P(Lp, SaysUnboundedAndInfeasible) {
  LinearProgramme up;   // min -x subject to x - y = 0, x, y >= 0
  up.rows = 1;
  up.AddColumn({{0, 1.0}}, 0.0, kInf, -1.0);
  up.AddColumn({{0, -1.0}}, 0.0, kInf, 0.0);
  up.row_lower = up.row_upper = {0.0};
  EXPECT_EQ(SolveLinearProgramme(up, GetParam(), true).status, LpStatus::kUnbounded);
  LinearProgramme none;   // x + y = 3 with x, y in [0, 1]
  none.rows = 1;
  none.AddColumn({{0, 1.0}}, 0.0, 1.0, 1.0);
  none.AddColumn({{0, 1.0}}, 0.0, 1.0, 1.0);
  none.row_lower = none.row_upper = {3.0};
  EXPECT_EQ(SolveLinearProgramme(none, GetParam()).status, LpStatus::kFailed);
}

TEST_P(Lp, RefusesMalformedInput) {
  const auto fails = [&](LinearProgramme lp) { return SolveLinearProgramme(lp, GetParam()).status == LpStatus::kFailed; };
  LinearProgramme twice = Bounds();   // row 0 twice in column 0
  twice.index[1] = 0;
  EXPECT_TRUE(fails(twice));
  LinearProgramme inf_coef = Bounds();
  inf_coef.value[0] = kInf;
  EXPECT_TRUE(fails(inf_coef));
  LinearProgramme nan_cost = Bounds();
  nan_cost.cost[0] = std::nan("");
  EXPECT_TRUE(fails(nan_cost));
  LinearProgramme inverted = Bounds();
  inverted.col_lower[3] = 4.0;
  EXPECT_TRUE(fails(inverted));
  LinearProgramme at_inf = Bounds();   // a column fixed at +infinity
  at_inf.col_lower[0] = kInf;
  EXPECT_TRUE(fails(at_inf));
  LinearProgramme out_of_range = Bounds();
  out_of_range.index.back() = 2;
  EXPECT_TRUE(fails(out_of_range));
  LinearProgramme short_rows = Bounds();
  short_rows.row_upper.pop_back();
  EXPECT_TRUE(fails(short_rows));
  // The well-formed programme still solves.
  EXPECT_FALSE(fails(Bounds()));
}

TEST(LpSolverNames, AreTheScenarioChoices) {
  EXPECT_STREQ(ToString(LpSolver::kGlpk), "glpk");
  EXPECT_STREQ(ToString(LpSolver::kClp), "clp");
  EXPECT_FALSE(LpSolverVersion(LpSolver::kGlpk).empty());
  EXPECT_FALSE(LpSolverVersion(LpSolver::kClp).empty());
}

std::string Name(const ::testing::TestParamInfo<LpSolver>& i) { return ToString(i.param); }
INSTANTIATE_TEST_SUITE_P(Codes, Lp, ::testing::Values(LpSolver::kGlpk, LpSolver::kClp), Name);

}  // namespace
}  // namespace tethersim
