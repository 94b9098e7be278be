#include "world/direct_row_solve.h"

#include <algorithm>
#include <functional>
#include <tuple>
#include <type_traits>

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace tethersim {
namespace {

using Span = Eigen::Map<const Eigen::Matrix<btScalar, Eigen::Dynamic, 1>>;
static_assert(std::is_same_v<btScalar, double>, "the direct solve factors in double, as Bullet solves");

// A pivot this far below the largest diagonal entry reads as singular.
constexpr double kRelativePivotFloor = 1e-12;

using Side = DirectRowSolve::Side;

btScalar Velocity(const Side& side) {
  if (side.multibody) return Span(side.jacobian, side.ndof).dot(Span(side.delta_velocity, side.ndof));
  if (!side.body) return 0;
  return side.normal.dot(side.body->m_deltaLinearVelocity) + side.relpos_x_normal.dot(side.body->m_deltaAngularVelocity);
}

// The change of `reading`'s velocity per unit impulse on `pushing`, two sides on one body.
btScalar Coupling(const Side& reading, const Side& pushing) {
  if (reading.multibody) return Span(reading.jacobian, reading.ndof).dot(Span(pushing.unit_response, reading.ndof));
  const btSolverBody& b = *reading.body;
  // Symmetric as long as a rigid body's linear and angular factors are
  // isotropic (Bullet applies them on both sides); this project sets none.
  return reading.normal.dot(pushing.normal * b.internalGetInvMass() * b.m_linearFactor) +
         reading.relpos_x_normal.dot(pushing.angular * b.m_angularFactor);
}

}  // namespace

void DirectRowSolve::ApplyImpulse(const Side& side, btScalar impulse) {
  if (side.multibody) {
    side.multibody->applyDeltaVeeMultiDof2(side.unit_response, impulse);
    Eigen::Map<Eigen::Matrix<btScalar, Eigen::Dynamic, 1>>(side.delta_velocity, side.ndof) +=
        impulse * Span(side.unit_response, side.ndof);   // Bullet's applyDeltaVee, vectorised
  } else if (side.body) {
    side.body->internalApplyImpulse(side.normal * side.body->internalGetInvMass(), side.angular, impulse);
  }
}

namespace {

const void* BodyKey(const Side& s) {
  if (s.multibody) return s.multibody;
  if (s.body && s.body->m_originalBody) return s.body;
  return nullptr;
}

}  // namespace

bool DirectRowSolve::Factor() {
  const int n = size();
  keys_.clear();
  for (const Row& r : rows_) {
    keys_.push_back(BodyKey(r.side[0]));
    keys_.push_back(BodyKey(r.side[1]));
  }
  if (keys_ != structure_keys_) BuildStructure();
  Eigen::MatrixXd& m = matrix_;
  m.setZero(n, n);
  for (const Entry& e : entries_) {
    const auto [b0, i, ei] = on_body_[static_cast<std::size_t>(e.reading)];
    const auto [b1, j, ej] = on_body_[static_cast<std::size_t>(e.pushing)];
    const double a = Coupling(rows_[static_cast<std::size_t>(i)].side[ei], rows_[static_cast<std::size_t>(j)].side[ej]);
    m(e.row, e.col) += a;
    if (e.row != e.col) m(e.col, e.row) += a;
    if (e.twice) m(e.row, e.col) += a;
  }
  // A soft row: its impulse eases its own equation.
  for (int k = 0; k < n; ++k) {
    const Row& r = rows_[static_cast<std::size_t>(k)];
    m(k, k) += r.cfm / r.jac_diag_inv;
  }
  ldlt_.compute(m);
  const double floor = kRelativePivotFloor * m.diagonal().maxCoeff();
  if (ldlt_.info() != Eigen::Success || !ldlt_.isPositive() || !(ldlt_.vectorD().minCoeff() > floor)) {
    rows_.clear();
    return false;
  }
  residual_.resize(n);
  return true;
}

void DirectRowSolve::BuildStructure() {
  const int n = size();
  structure_keys_ = keys_;
  // The rows that share a body couple: each pair of sides on one body once.
  on_body_.clear();
  for (int k = 0; k < n; ++k)
    for (int e = 0; e < 2; ++e)
      if (const void* key = keys_[static_cast<std::size_t>(2 * k + e)]) on_body_.emplace_back(key, k, e);
  std::stable_sort(on_body_.begin(), on_body_.end(),
                   [](const auto& a, const auto& b) { return std::less<const void*>()(std::get<0>(a), std::get<0>(b)); });
  entries_.clear();
  for (std::size_t first = 0; first < on_body_.size();) {
    std::size_t last = first;
    while (last < on_body_.size() && std::get<0>(on_body_[last]) == std::get<0>(on_body_[first])) ++last;
    for (std::size_t x = first; x < last; ++x) {
      for (std::size_t y = x; y < last; ++y) {
        const int i = std::get<1>(on_body_[x]), j = std::get<1>(on_body_[y]);
        entries_.push_back({static_cast<int>(x), static_cast<int>(y), std::max(i, j), std::min(i, j),
                            i == j && x != y});
      }
    }
    first = last;
  }
}

btScalar DirectRowSolve::Solve() {
  const int n = size();
  for (int k = 0; k < n; ++k) {
    const Row& r = rows_[static_cast<std::size_t>(k)];
    residual_[k] = (r.rhs - *r.impulse * r.cfm) / r.jac_diag_inv - Velocity(r.side[0]) - Velocity(r.side[1]);
  }
  step_ = ldlt_.solve(residual_);
  btScalar largest = 0;
  for (int k = 0; k < n; ++k) {
    Row& r = rows_[static_cast<std::size_t>(k)];
    // A row at its limit is clamped and the others keep their joint step:
    // the pins' limits (Bullet's 100 N s, the welds' 1e6) are not reached.
    const btScalar impulse = std::clamp<btScalar>(*r.impulse + step_[k], r.lower, r.upper);
    const btScalar change = impulse - *r.impulse;
    *r.impulse = impulse;
    if (change != 0) {
      for (const Side& side : r.side) ApplyImpulse(side, change);
    }
    const btScalar dv = change / r.jac_diag_inv;   // in Bullet's units: the velocity change, squared
    largest = std::max(largest, dv * dv);
  }
  return largest;
}

}  // namespace tethersim
