#include "tethersim/math/linear_programme.h"

#include <ClpConfig.h>
#include <ClpSimplex.hpp>
#include <glpk.h>

#include <cmath>
#include <limits>

namespace tethersim {
namespace {

double ToCoin(double v) { return std::isinf(v) ? (v > 0 ? COIN_DBL_MAX : -COIN_DBL_MAX) : v; }

LpSolution SolveClp(const LinearProgramme& p, bool primal_first) {
  LpSolution out;
  std::vector<CoinBigIndex> start(p.start.begin(), p.start.end());
  std::vector<double> cl, cu, rl, ru;
  for (double v : p.col_lower) cl.push_back(ToCoin(v));
  for (double v : p.col_upper) cu.push_back(ToCoin(v));
  for (double v : p.row_lower) rl.push_back(ToCoin(v));
  for (double v : p.row_upper) ru.push_back(ToCoin(v));
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(p.columns(), p.rows, start.data(), p.index.data(), p.value.data(), cl.data(), cu.data(),
                 p.cost.data(), rl.data(), ru.data());
  if (primal_first) {
    lp.primal();
  } else {
    lp.dual();
    if (lp.status() != 0) lp.primal();
  }
  if (lp.status() == 2) {
    out.status = LpStatus::kUnbounded;
    return out;
  }
  if (lp.status() != 0) return out;
  const double* x = lp.primalColumnSolution();
  out.x.assign(x, x + p.columns());
  out.status = LpStatus::kOptimal;
  return out;
}

// GLPK's bound type for [lo, hi].
int GlpBounds(double lo, double hi) {
  const bool has_lo = !std::isinf(lo), has_hi = !std::isinf(hi);
  if (has_lo && has_hi) return lo == hi ? GLP_FX : GLP_DB;
  if (has_lo) return GLP_LO;
  if (has_hi) return GLP_UP;
  return GLP_FR;
}

// GLPK keeps an environment per thread (thread-local storage) that it never
// frees by itself: freed when the thread ends.
struct GlpkEnvironment {
  ~GlpkEnvironment() { glp_free_env(); }
};

LpSolution SolveGlpk(const LinearProgramme& p, bool primal_first) {
  static thread_local GlpkEnvironment environment;
  (void)environment;
  LpSolution out;
  glp_term_out(GLP_OFF);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  if (p.rows > 0) glp_add_rows(lp, p.rows);
  const int n = p.columns();
  if (n > 0) glp_add_cols(lp, n);
  for (int r = 0; r < p.rows; ++r)
    glp_set_row_bnds(lp, r + 1, GlpBounds(p.row_lower[r], p.row_upper[r]), p.row_lower[r], p.row_upper[r]);
  std::vector<int> ind;
  std::vector<double> val;
  for (int j = 0; j < n; ++j) {
    glp_set_col_bnds(lp, j + 1, GlpBounds(p.col_lower[j], p.col_upper[j]), p.col_lower[j], p.col_upper[j]);
    glp_set_obj_coef(lp, j + 1, p.cost[j]);
    ind.assign(1, 0);   // GLPK's arrays are 1-based
    val.assign(1, 0.0);
    for (int k = p.start[j]; k < p.start[j + 1]; ++k) {
      ind.push_back(p.index[k] + 1);
      val.push_back(p.value[k]);
    }
    glp_set_mat_col(lp, j + 1, static_cast<int>(ind.size()) - 1, ind.data(), val.data());
  }
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.meth = primal_first ? GLP_PRIMAL : GLP_DUALP;
  glp_scale_prob(lp, GLP_SF_AUTO);
  const int rc = glp_simplex(lp, &parm);
  const int st = glp_get_status(lp);
  if (rc == 0 && st == GLP_UNBND) {
    out.status = LpStatus::kUnbounded;
  } else if (rc == 0 && st == GLP_OPT) {
    out.x.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) out.x[static_cast<std::size_t>(j)] = glp_get_col_prim(lp, j + 1);
    out.status = LpStatus::kOptimal;
  }
  glp_delete_prob(lp);
  return out;
}

}  // namespace

void LinearProgramme::AddColumn(const std::vector<std::pair<int, double>>& entries, double lower, double upper,
                                double c, double drop) {
  for (const auto& [row, v] : entries) {
    if (std::abs(v) < drop) continue;
    index.push_back(row);
    value.push_back(v);
  }
  start.push_back(static_cast<int>(index.size()));
  col_lower.push_back(lower);
  col_upper.push_back(upper);
  cost.push_back(c);
}

LpSolution SolveLinearProgramme(const LinearProgramme& lp, LpSolver solver, bool primal_first) {
  const bool sized = lp.rows >= 0 && !lp.start.empty() && lp.start.front() == 0 &&
                     static_cast<int>(lp.row_lower.size()) == lp.rows &&
                     static_cast<int>(lp.row_upper.size()) == lp.rows &&
                     static_cast<int>(lp.start.size()) == lp.columns() + 1 &&
                     static_cast<int>(lp.col_upper.size()) == lp.columns() &&
                     static_cast<int>(lp.cost.size()) == lp.columns() && lp.index.size() == lp.value.size();
  if (!sized) return {};
  for (int i : lp.index)
    if (i < 0 || i >= lp.rows) return {};
  // What either code would reject by aborting (GLPK) or asserting (CLP):
  // non-finite coefficients or costs, NaN bounds, empty or inverted ranges,
  // a row named twice in one column.
  for (const std::vector<double>* v : {&lp.value, &lp.cost})
    for (double d : *v)
      if (!std::isfinite(d)) return {};
  const auto bad_range = [](double lo, double hi) {
    return std::isnan(lo) || std::isnan(hi) || lo > hi || lo == std::numeric_limits<double>::infinity() ||
           hi == -std::numeric_limits<double>::infinity();
  };
  for (int j = 0; j < lp.columns(); ++j)
    if (bad_range(lp.col_lower[j], lp.col_upper[j])) return {};
  for (int r = 0; r < lp.rows; ++r)
    if (bad_range(lp.row_lower[r], lp.row_upper[r])) return {};
  std::vector<int> seen(static_cast<std::size_t>(lp.rows), -1);
  for (int j = 0; j < lp.columns(); ++j) {
    if (lp.start[j] > lp.start[j + 1] || lp.start[j + 1] > static_cast<int>(lp.index.size())) return {};
    for (int k = lp.start[j]; k < lp.start[j + 1]; ++k) {
      if (seen[static_cast<std::size_t>(lp.index[k])] == j) return {};
      seen[static_cast<std::size_t>(lp.index[k])] = j;
    }
  }
  return solver == LpSolver::kGlpk ? SolveGlpk(lp, primal_first) : SolveClp(lp, primal_first);
}

const char* ToString(LpSolver s) { return s == LpSolver::kGlpk ? "glpk" : "clp"; }

std::string LpSolverVersion(LpSolver s) {
  return s == LpSolver::kGlpk ? std::string(glp_version()) : std::string(CLP_VERSION);
}

}  // namespace tethersim
