#include "tethersim/math/wrench_allocation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tethersim/math/linear_programme.h"

namespace tethersim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

WrenchAllocation AllocateWrench(const AllocationProblem& p) {
  WrenchAllocation out;
  const int n = static_cast<int>(p.tethers.cols());
  const int m = static_cast<int>(p.contacts.cols());
  out.tension_N = p.min_N.size() == n ? p.min_N : Eigen::VectorXd::Zero(n);
  out.contact = Eigen::VectorXd::Zero(m);
  const bool smooth = p.smooth_weight > 0 && p.previous_N.size() == n;
  if (n == 0 || p.tethers.rows() != 6 || (m > 0 && p.contacts.rows() != 6) || p.min_N.size() != n ||
      p.max_N.size() != n || !p.tethers.allFinite() || !p.contacts.allFinite() || !p.wrench.allFinite() ||
      !p.min_N.allFinite() || !p.max_N.allFinite() || (smooth && !p.previous_N.allFinite()))
    return out;

  // Columns: t (n), contact generators (m), smoothing s (n, if smoothing),
  // residual e+ (6) and e- (6). Rows: the 6 wrench equations, then
  // s_i - t_i >= -prev_i and s_i + t_i >= prev_i.
  const int rows = 6 + (smooth ? 2 * n : 0);
  LinearProgramme c;
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<int, double>> e;
    for (int r = 0; r < 6; ++r) e.push_back({r, p.tethers(r, i)});
    if (smooth) {
      e.push_back({6 + 2 * i, -1.0});
      e.push_back({6 + 2 * i + 1, 1.0});
    }
    c.AddColumn(e, p.min_N(i), std::max(p.min_N(i), p.max_N(i)), 1.0);
  }
  for (int j = 0; j < m; ++j) {
    std::vector<std::pair<int, double>> e;
    for (int r = 0; r < 6; ++r) e.push_back({r, p.contacts(r, j)});
    c.AddColumn(e, 0.0, kInf, 0.0);
  }
  if (smooth) {
    for (int i = 0; i < n; ++i) c.AddColumn({{6 + 2 * i, 1.0}, {6 + 2 * i + 1, 1.0}}, 0.0, kInf, p.smooth_weight);
  }
  const int first_residual = c.columns();
  for (int sign : {1, -1})
    for (int r = 0; r < 6; ++r) c.AddColumn({{r, static_cast<double>(sign)}}, 0.0, kInf, p.residual_weight(r));

  std::vector<double> row_lo(static_cast<std::size_t>(rows)), row_hi(static_cast<std::size_t>(rows));
  for (int r = 0; r < 6; ++r) row_lo[static_cast<std::size_t>(r)] = row_hi[static_cast<std::size_t>(r)] = p.wrench(r);
  for (int i = 0; smooth && i < n; ++i) {
    row_lo[static_cast<std::size_t>(6 + 2 * i)] = -p.previous_N(i);
    row_lo[static_cast<std::size_t>(6 + 2 * i + 1)] = p.previous_N(i);
    row_hi[static_cast<std::size_t>(6 + 2 * i)] = row_hi[static_cast<std::size_t>(6 + 2 * i + 1)] = kInf;
  }

  c.rows = rows;
  c.row_lower = row_lo;
  c.row_upper = row_hi;
  const LpSolution sol = SolveLinearProgramme(c, p.solver);
  if (sol.status != LpStatus::kOptimal) return out;
  const double* x = sol.x.data();
  for (int i = 0; i < n; ++i) out.tension_N(i) = std::clamp(x[i], p.min_N(i), std::max(p.min_N(i), p.max_N(i)));
  for (int j = 0; j < m; ++j) out.contact(j) = std::max(0.0, x[n + j]);
  out.achieved = p.tethers * out.tension_N;
  if (m > 0) out.achieved += p.contacts * out.contact;
  out.residual = p.wrench - out.achieved;
  out.force_residual_N = out.residual.head<3>().norm();
  out.moment_residual_N_m = out.residual.tail<3>().norm();
  double worst = 0.0;
  for (int k = 0; k < 12; ++k) worst = std::max(worst, x[first_residual + k]);
  out.status = worst > p.residual_tolerance ? AllocationStatus::kInfeasible : AllocationStatus::kOk;
  for (int i = 0; i < n; ++i)
    if (p.max_N(i) > p.min_N(i) && out.tension_N(i) >= p.max_N(i) - 1e-9) out.at_max.push_back(i);
  return out;
}

WrenchMargin MaxWrenchAlong(const AllocationProblem& p, const Wrench& direction) {
  WrenchMargin out;
  out.s = -std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(p.tethers.cols());
  const int m = static_cast<int>(p.contacts.cols());
  if (n == 0 || p.tethers.rows() != 6 || (m > 0 && p.contacts.rows() != 6) || p.min_N.size() != n ||
      p.max_N.size() != n || !p.tethers.allFinite() || !p.contacts.allFinite() || !p.wrench.allFinite() ||
      !direction.allFinite() || direction.norm() == 0)
    return out;
  // Columns: t (n), contact generators (m), s (free), residuals e+ and e-
  // (6 each, weighted as in AllocateWrench, so that rows that only round-off
  // makes inconsistent do not make the programme infeasible); minimise
  // -s + w . (e+ + e-) subject to tethers t + contacts c - s direction + e+ - e- = wrench.
  LinearProgramme c;
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<int, double>> e;
    for (int r = 0; r < 6; ++r) e.push_back({r, p.tethers(r, i)});
    c.AddColumn(e, p.min_N(i), std::max(p.min_N(i), p.max_N(i)), 0.0);
  }
  for (int j = 0; j < m; ++j) {
    std::vector<std::pair<int, double>> e;
    for (int r = 0; r < 6; ++r) e.push_back({r, p.contacts(r, j)});
    c.AddColumn(e, 0.0, kInf, 0.0);
  }
  std::vector<std::pair<int, double>> e;
  for (int r = 0; r < 6; ++r) e.push_back({r, -direction(r)});
  c.AddColumn(e, -kInf, kInf, -1.0);
  const int first_residual = c.columns();
  for (int sign : {1, -1})
    for (int r = 0; r < 6; ++r) c.AddColumn({{r, static_cast<double>(sign)}}, 0.0, kInf, p.residual_weight(r));
  c.rows = 6;
  c.row_lower.assign(p.wrench.data(), p.wrench.data() + 6);
  c.row_upper = c.row_lower;
  const LpSolution sol = SolveLinearProgramme(c, p.solver, /*primal_first=*/true);
  if (sol.status == LpStatus::kUnbounded) {   // the tethers' cone spans the direction without limit (no upper bounds bind)
    out.solved = true;
    out.s = std::numeric_limits<double>::infinity();
    return out;
  }
  if (sol.status != LpStatus::kOptimal) return out;
  const double* x = sol.x.data();
  double worst = 0.0;
  for (int k = 0; k < 12; ++k) worst = std::max(worst, x[first_residual + k]);
  if (worst > p.residual_tolerance) return out;   // the other axes cannot be balanced
  out.solved = true;
  out.s = x[n + m];
  out.tension_N = Eigen::Map<const Eigen::VectorXd>(x, n);
  for (int i = 0; i < n; ++i)
    if (p.max_N(i) > p.min_N(i) && x[i] >= p.max_N(i) - 1e-9) out.at_max.push_back(i);
  return out;
}

const char* ToString(AllocationStatus s) {
  switch (s) {
    case AllocationStatus::kOk: return "ok";
    case AllocationStatus::kInfeasible: return "infeasible";
    case AllocationStatus::kFailed: return "failed";
  }
  return "?";
}

}  // namespace tethersim
