#include "tethersim/math/friction_allocation.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <vector>

namespace tethersim {
namespace {

// One linear inequality a . t <= b.
struct Row {
  Eigen::RowVectorXd a;
  double b;
};

std::vector<Row> Inequalities(const PivotFrictionProblem& p) {
  const int n = static_cast<int>(p.tethers.cols());
  std::vector<Row> rows;
  for (int i = 0; i < n; ++i) {
    Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(n);
    e(i) = -1.0;
    rows.push_back({e, -p.min_N});
    e(i) = 1.0;
    rows.push_back({e, p.max_N});
  }
  // f_t = W_x - gx . t, N = weight + W_y - gy . t.
  const Eigen::RowVectorXd gx = p.tethers.row(0);
  const Eigen::RowVectorXd gy = p.tethers.row(1);
  const double n0 = p.weight_N + p.wrench(1);
  rows.push_back({gy, n0});                                            // N >= 0
  rows.push_back({-gx + p.mu * gy, p.mu * n0 - p.wrench(0)});          // f_t <= mu N
  rows.push_back({gx + p.mu * gy, p.mu * n0 + p.wrench(0)});           // -f_t <= mu N
  return rows;
}

}  // namespace

PivotFrictionAllocation AllocateWithPivotFriction(const PivotFrictionProblem& p) {
  PivotFrictionAllocation out;
  const int n = static_cast<int>(p.tethers.cols());
  if (n == 0) return out;
  const std::vector<Row> rows = Inequalities(p);
  const int m = static_cast<int>(rows.size());
  const Eigen::RowVectorXd torque = p.tethers.row(2);
  constexpr double kTol = 1e-9;

  double best = std::numeric_limits<double>::infinity();
  // Choose n - 1 active inequalities (a combination as a sorted index list).
  std::vector<int> pick(static_cast<std::size_t>(n - 1));
  for (int i = 0; i < n - 1; ++i) pick[static_cast<std::size_t>(i)] = i;
  while (true) {
    if (n - 1 <= m) {
      Eigen::MatrixXd A(n, n);
      Eigen::VectorXd b(n);
      A.row(0) = torque;
      b(0) = p.wrench(2);
      for (int k = 0; k < n - 1; ++k) {
        A.row(k + 1) = rows[static_cast<std::size_t>(pick[static_cast<std::size_t>(k)])].a;
        b(k + 1) = rows[static_cast<std::size_t>(pick[static_cast<std::size_t>(k)])].b;
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
      if (lu.isInvertible()) {
        const Eigen::VectorXd t = lu.solve(b);
        bool ok = t.allFinite() && std::abs(torque.dot(t) - p.wrench(2)) <= kTol * (1.0 + std::abs(p.wrench(2)));
        for (int r = 0; ok && r < m; ++r)
          ok = rows[static_cast<std::size_t>(r)].a.dot(t) <= rows[static_cast<std::size_t>(r)].b + kTol;
        if (ok && t.sum() < best - kTol) {
          best = t.sum();
          out.tension_N = t;
          out.feasible = true;
        }
      }
    }
    // Next combination of n - 1 out of m.
    int k = n - 2;
    while (k >= 0 && pick[static_cast<std::size_t>(k)] == m - (n - 1) + k) --k;
    if (k < 0) break;
    ++pick[static_cast<std::size_t>(k)];
    for (int j = k + 1; j < n - 1; ++j) pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j - 1)] + 1;
  }
  if (out.feasible) {
    out.friction_N = p.wrench(0) - p.tethers.row(0).dot(out.tension_N);
    out.normal_N = p.weight_N + p.wrench(1) - p.tethers.row(1).dot(out.tension_N);
  }
  return out;
}

}  // namespace tethersim
