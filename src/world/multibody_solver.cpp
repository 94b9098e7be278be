#include "world/multibody_solver.h"

#include <algorithm>

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/ConstraintSolver/btTypedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

namespace tethersim {

btScalar MultiBodySolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                                       btPersistentManifold** manifolds, int num_manifolds,
                                                       btTypedConstraint** constraints, int num_constraints,
                                                       const btContactSolverInfo& info, btIDebugDraw* debug_draw) {
  // Read before Bullet's setup overwrites each point's friction directions.
  const FrictionImpulses last =
      options_.complete_warmstarting ? LastFrictionImpulses(manifolds, num_manifolds) : FrictionImpulses{};
  const btScalar r = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_draw);
  if (options_.isotropic_friction) EqualiseFrictionSteps(info);
  if (info.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING) WarmStartRigidSideOfMultiBodyRows();
  if (options_.complete_warmstarting) {
    WarmStartFriction(last, info);
    WarmStartJoints();
  }
  if (options_.direct_pins) SetUpDirectRows();
  return r;
}

btScalar MultiBodySolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies,
                                                        const btContactSolverInfo& info) {
  RestoreDirectRows();
  if (!options_.complete_warmstarting)
    return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, num_bodies, info);
  RecordJointImpulses();
  std::vector<btManifoldPoint*> rigid_points;
  for (int n = 0; n < m_tmpSolverContactConstraintPool.size(); ++n)
    rigid_points.push_back(static_cast<btManifoldPoint*>(m_tmpSolverContactConstraintPool[n].m_originalContactPoint));
  // Bullet writes each point's friction impulses along the directions just solved.
  const btScalar r = btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, num_bodies, info);
  for (btManifoldPoint* cp : rigid_points) KeepFrictionImpulseInFixedBasis(*cp);
  return r;
}

btScalar MultiBodySolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                               btPersistentManifold** manifolds, int num_manifolds,
                                               btTypedConstraint** constraints, int num_constraints,
                                               const btContactSolverInfo& info, btIDebugDraw* debug_draw) {
  iterations_ = std::max(iterations_, iteration + 1);
  const bool exit_early = options_.force_tolerance_N > 0;
  if (exit_early && iteration == 0) UpdateImpulses(false);   // the rows as set up and warm-started
  const btScalar rows = btMultiBodyConstraintSolver::solveSingleIteration(
      iteration, bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_draw);
  const btScalar r = std::max(rows, direct_.empty() ? btScalar(0) : direct_.Solve());
  if (!exit_early) return r;
  // Bullet's loop ends the iterations once the returned residual is at most its threshold (>= 0).
  return UpdateImpulses(true) <= options_.force_tolerance_N * info.m_timeStep ? btScalar(0) : r;
}

btScalar MultiBodySolver::UpdateImpulses(bool compare) {
  std::size_t k = 0;
  btScalar largest = 0;
  const auto record = [&](btScalar impulse) {
    if (k < impulses_.size()) {
      const btScalar change = btFabs(impulse - impulses_[k]);
      if (compare && !(change <= largest)) largest = change;   // a NaN row never reads as settled
      impulses_[k] = impulse;
    } else {
      impulses_.push_back(impulse);
    }
    ++k;
  };
  const auto visit = [&](const auto& pool) {
    for (int i = 0; i < pool.size(); ++i) record(pool[i].m_appliedImpulse);
  };
  visit(m_tmpSolverContactConstraintPool);
  visit(m_tmpSolverNonContactConstraintPool);
  visit(m_tmpSolverContactFrictionConstraintPool);
  visit(m_tmpSolverContactRollingFrictionConstraintPool);
  visit(m_multiBodyNonContactConstraints);
  for (const DirectRowSolve::Row& d : direct_.rows()) record(*d.impulse);   // out of Bullet's pools meanwhile
  visit(m_multiBodyNormalContactConstraints);
  visit(m_multiBodyFrictionContactConstraints);
  visit(m_multiBodyTorsionalFrictionContactConstraints);
  visit(m_multiBodySpinningFrictionContactConstraints);
  return largest;
}

namespace {

// A tether's end pin or a winch weld: Bullet's bilateral multibody constraints.
bool IsPinRow(const btMultiBodySolverConstraint& row) {
  const btMultiBodyConstraint* c = row.m_orgConstraint;
  return row.m_jacDiagABInv > 0 &&
         (dynamic_cast<const btMultiBodyPoint2Point*>(c) || dynamic_cast<const btMultiBodyFixedConstraint*>(c));
}

// Moves the pool's pin rows to its end, the others' order kept (rest and
// pins are scratch); returns how many stay in front.
int MovePinsToEnd(btMultiBodyConstraintArray& pool, std::vector<btMultiBodySolverConstraint>& rest,
                  std::vector<btMultiBodySolverConstraint>& pins) {
  // Already at the end (a scene with no other multibody rows): nothing moves.
  int kept = pool.size();
  while (kept > 0 && IsPinRow(pool[kept - 1])) --kept;
  bool at_end = true;
  for (int i = 0; i < kept && at_end; ++i) at_end = !IsPinRow(pool[i]);
  if (at_end) return kept;
  rest.clear();
  pins.clear();
  for (int i = 0; i < pool.size(); ++i) (IsPinRow(pool[i]) ? pins : rest).push_back(pool[i]);
  for (std::size_t i = 0; i < rest.size(); ++i) pool[static_cast<int>(i)] = rest[i];
  for (std::size_t i = 0; i < pins.size(); ++i) pool[static_cast<int>(rest.size() + i)] = pins[i];
  return static_cast<int>(rest.size());
}

}  // namespace

DirectRowSolve::Side MultiBodySolver::RowSide(const btMultiBodySolverConstraint& c, int e) {
  btMultiBody* multibody = e == 0 ? c.m_multiBodyA : c.m_multiBodyB;
  const int solver_body = e == 0 ? c.m_solverBodyIdA : c.m_solverBodyIdB;
  DirectRowSolve::Side side;
  if (multibody) {
    const int jac_index = e == 0 ? c.m_jacAindex : c.m_jacBindex;
    side.multibody = multibody;
    side.ndof = multibody->getNumDofs() + 6;
    side.jacobian = &m_data.m_jacobians[jac_index];
    side.unit_response = &m_data.m_deltaVelocitiesUnitImpulse[jac_index];
    side.delta_velocity = &m_data.m_deltaVelocities[e == 0 ? c.m_deltaVelAindex : c.m_deltaVelBindex];
  } else if (solver_body >= 0) {
    side.body = &m_tmpSolverBodyPool[solver_body];
    side.normal = e == 0 ? c.m_contactNormal1 : c.m_contactNormal2;
    side.relpos_x_normal = e == 0 ? c.m_relpos1CrossNormal : c.m_relpos2CrossNormal;
    side.angular = e == 0 ? c.m_angularComponentA : c.m_angularComponentB;
  }
  return side;
}

void MultiBodySolver::SetUpDirectRows() {
  direct_.Clear();
  btMultiBodyConstraintArray& pool = m_multiBodyNonContactConstraints;
  const int kept = MovePinsToEnd(pool, rest_rows_, pin_rows_);
  for (int k = kept; k < pool.size(); ++k) {
    btMultiBodySolverConstraint& c = pool[k];
    direct_.Add({{RowSide(c, 0), RowSide(c, 1)},
                 &c.m_appliedImpulse, c.m_rhs, c.m_cfm, c.m_jacDiagABInv, c.m_lowerLimit, c.m_upperLimit});
  }
  if (direct_.empty() || !direct_.Factor()) return;
  // Bullet's pass runs over the pool without them; RestoreDirectRows puts them back.
  direct_pool_size_ = pool.size();
  pool.resizeNoInitialize(kept);
}

void MultiBodySolver::RestoreDirectRows() {
  if (!direct_.empty()) m_multiBodyNonContactConstraints.resizeNoInitialize(direct_pool_size_);
  direct_.Clear();
}

void MultiBodySolver::RecordJointImpulses() {
  // A joint's rows are consecutive in the pool, each naming its joint.
  const btTypedConstraint* joint = nullptr;
  std::vector<btScalar>* rows = nullptr;
  for (int i = 0; i < m_tmpSolverNonContactConstraintPool.size(); ++i) {
    const btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[i];
    const auto* owner = static_cast<const btTypedConstraint*>(c.m_originalContactPoint);
    if (owner != joint) {
      joint = owner;
      rows = &joint_impulses_[joint];
      rows->clear();
    }
    rows->push_back(c.m_appliedImpulse);
  }
}

void MultiBodySolver::KeepFrictionImpulseInFixedBasis(btManifoldPoint& cp) {
  const btVector3 f_W = cp.m_appliedImpulseLateral1 * cp.m_lateralFrictionDir1 +
                        cp.m_appliedImpulseLateral2 * cp.m_lateralFrictionDir2;
  btPlaneSpace1(cp.m_normalWorldOnB, cp.m_lateralFrictionDir1, cp.m_lateralFrictionDir2);
  cp.m_appliedImpulseLateral1 = f_W.dot(cp.m_lateralFrictionDir1);
  cp.m_appliedImpulseLateral2 = f_W.dot(cp.m_lateralFrictionDir2);
}

MultiBodySolver::FrictionImpulses MultiBodySolver::LastFrictionImpulses(btPersistentManifold** manifolds,
                                                                        int num_manifolds) {
  FrictionImpulses last;
  for (int m = 0; m < num_manifolds; ++m) {
    for (int k = 0; k < manifolds[m]->getNumContacts(); ++k) {
      const btManifoldPoint& cp = manifolds[m]->getContactPoint(k);
      last[&cp] = cp.m_appliedImpulseLateral1 * cp.m_lateralFrictionDir1 +
                  cp.m_appliedImpulseLateral2 * cp.m_lateralFrictionDir2;
    }
  }
  return last;
}

void MultiBodySolver::EqualiseFrictionSteps(const btContactSolverInfo& info) {
  // Bullet projects a contact's two friction rows onto the cone only with two
  // directions (the multibody world's default) and implicit cone friction.
  if (!(info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) || (info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION))
    return;
  // Each normal row names its contact's two friction rows (as Bullet's own
  // write-back reads them): m_frictionIndex and the one after it.
  btMultiBodyConstraintArray& rows = m_multiBodyFrictionContactConstraints;
  for (int n = 0; n < m_multiBodyNormalContactConstraints.size(); ++n) {
    const int j = m_multiBodyNormalContactConstraints[n].m_frictionIndex;
    if (j < 0 || j + 1 >= rows.size()) continue;
    btMultiBodySolverConstraint& a = rows[j];
    btMultiBodySolverConstraint& b = rows[j + 1];
    if (a.m_frictionIndex != n || b.m_frictionIndex != n || !(a.m_jacDiagABInv > 0) || !(b.m_jacDiagABInv > 0)) continue;
    const btScalar step = std::min(a.m_jacDiagABInv, b.m_jacDiagABInv);
    for (btMultiBodySolverConstraint* c : {&a, &b}) {
      // A row's right-hand side and softness are in units of its step.
      const btScalar s = step / c->m_jacDiagABInv;
      c->m_rhs *= s;
      c->m_rhsPenetration *= s;
      c->m_cfm *= s;
      c->m_jacDiagABInv = step;
    }
  }
}

void MultiBodySolver::WarmStartRigidSideOfMultiBodyRows() {
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i) {
    btMultiBodySolverConstraint& c = m_multiBodyNonContactConstraints[i];
    if (c.m_appliedImpulse == 0) continue;
    for (int e = 0; e < 2; ++e)
      if (!(e == 0 ? c.m_multiBodyA : c.m_multiBodyB)) DirectRowSolve::ApplyImpulse(RowSide(c, e), c.m_appliedImpulse);
  }
}

namespace {

// The last friction impulse on a contact projected onto its new directions,
// scaled by the warm-start factor and clamped to the cone of the normal row's
// warm-started impulse.
btVector3 WarmFriction(const btVector3& last_W, const btManifoldPoint& cp, btScalar factor, btScalar mu_normal) {
  btScalar f1 = factor * last_W.dot(cp.m_lateralFrictionDir1);
  btScalar f2 = factor * last_W.dot(cp.m_lateralFrictionDir2);
  const btScalar norm = btSqrt(f1 * f1 + f2 * f2);
  if (norm > mu_normal) {
    const btScalar s = mu_normal > 0 ? mu_normal / norm : btScalar(0);
    f1 *= s;
    f2 *= s;
  }
  return btVector3(f1, f2, 0);
}

}  // namespace

void MultiBodySolver::WarmStartFriction(const FrictionImpulses& last, const btContactSolverInfo& info) {
  const int directions = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) ? 2 : 1;
  WarmStartContactFriction(m_tmpSolverContactConstraintPool, m_tmpSolverContactFrictionConstraintPool, last,
                           info.m_warmstartingFactor, directions);
  WarmStartContactFriction(m_multiBodyNormalContactConstraints, m_multiBodyFrictionContactConstraints, last,
                           info.m_articulatedWarmstartingFactor, directions);
}

template <typename Rows>
void MultiBodySolver::WarmStartContactFriction(const Rows& normals, Rows& frictions, const FrictionImpulses& last,
                                               btScalar factor, int directions) {
  for (int n = 0; n < normals.size(); ++n) {
    const auto& normal = normals[n];
    const auto* cp = static_cast<const btManifoldPoint*>(normal.m_originalContactPoint);
    const auto it = last.find(cp);
    if (it == last.end() || normal.m_frictionIndex < 0 || normal.m_frictionIndex + directions > frictions.size())
      continue;
    const btVector3 f =
        WarmFriction(it->second, *cp, factor, frictions[normal.m_frictionIndex].m_friction * normal.m_appliedImpulse);
    for (int d = 0; d < directions; ++d) {
      auto& row = frictions[normal.m_frictionIndex + d];
      row.m_appliedImpulse = f[d];
      if (f[d] != 0) ApplyRowImpulse(row, f[d]);
    }
  }
}

void MultiBodySolver::WarmStartJoints() {
  const btTypedConstraint* joint = nullptr;
  const std::vector<btScalar>* rows = nullptr;
  std::size_t j = 0;
  for (int i = 0; i < m_tmpSolverNonContactConstraintPool.size(); ++i) {
    btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[i];
    const auto* owner = static_cast<const btTypedConstraint*>(c.m_originalContactPoint);
    if (owner != joint) {
      joint = owner;
      const auto it = joint_impulses_.find(joint);
      rows = it == joint_impulses_.end() ? nullptr : &it->second;
      j = 0;
    } else {
      ++j;
    }
    if (!rows || j >= rows->size()) continue;
    const btScalar impulse =
        std::clamp<btScalar>(options_.joint_warmstarting_factor * (*rows)[j], c.m_lowerLimit, c.m_upperLimit);
    c.m_appliedImpulse = impulse;
    if (impulse != 0) ApplyRowImpulse(c, impulse);
  }
}

void MultiBodySolver::ApplyRowImpulse(const btMultiBodySolverConstraint& row, btScalar impulse) {
  for (int e = 0; e < 2; ++e) DirectRowSolve::ApplyImpulse(RowSide(row, e), impulse);
}

void MultiBodySolver::ApplyRowImpulse(btSolverConstraint& row, btScalar impulse) {
  btSolverBody& a = m_tmpSolverBodyPool[row.m_solverBodyIdA];
  btSolverBody& b = m_tmpSolverBodyPool[row.m_solverBodyIdB];
  a.internalApplyImpulse(row.m_contactNormal1 * a.internalGetInvMass(), row.m_angularComponentA, impulse);
  b.internalApplyImpulse(row.m_contactNormal2 * b.internalGetInvMass(), row.m_angularComponentB, impulse);
}

}  // namespace tethersim
