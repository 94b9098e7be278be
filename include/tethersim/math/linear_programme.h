// A linear programme in column form, min cost . x subject to
// row_lower <= A x <= row_upper and col_lower <= x <= col_upper (infinite
// bounds as +-infinity), solved by one of two Debian-packaged simplex codes:
// COIN-OR CLP (the default) or GLPK. Both are deterministic; the allocation benchmark
// compares them (docs/control.md).
#pragma once

#include <string>
#include <vector>

namespace tethersim {

enum class LpSolver { kClp, kGlpk };

struct LinearProgramme {
  int rows = 0;
  // A, column-major: column j's entries are index/value[start[j], start[j+1]).
  std::vector<int> start{0};
  std::vector<int> index;
  std::vector<double> value;
  std::vector<double> col_lower, col_upper, cost;
  std::vector<double> row_lower, row_upper;

  // Appends a column; entries with |value| below `drop` are left out (round-off
  // that a simplex code's row scaling would turn into a hard row).
  void AddColumn(const std::vector<std::pair<int, double>>& entries, double lower, double upper, double c,
                 double drop = 1e-12);
  int columns() const { return static_cast<int>(col_lower.size()); }
};

enum class LpStatus { kOptimal, kUnbounded, kFailed };

struct LpSolution {
  LpStatus status = LpStatus::kFailed;
  std::vector<double> x;   // columns() values when kOptimal
};

// primal_first: start from the primal simplex (a programme whose start is
// primal feasible); else the dual, then the primal if the dual fails.
// Malformed input (sizes that disagree, a row index out of range or twice in
// a column, non-finite coefficients or costs, NaN or inverted bounds) is
// kFailed, never passed to the code.
LpSolution SolveLinearProgramme(const LinearProgramme& lp, LpSolver solver, bool primal_first = false);

const char* ToString(LpSolver s);
std::string LpSolverVersion(LpSolver s);   // "5.0" (GLPK), "1.17.6" (CLP)

}  // namespace tethersim
