#include "world/isotropic_friction_solver.h"

#include <algorithm>

namespace tethersim {

btScalar IsotropicFrictionSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                                               btPersistentManifold** manifolds, int num_manifolds,
                                                               btTypedConstraint** constraints, int num_constraints,
                                                               const btContactSolverInfo& info,
                                                               btIDebugDraw* debug_draw) {
  const btScalar r = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, debug_draw);
  // Bullet projects a contact's two friction rows onto the cone only with two
  // directions (the multibody world's default) and implicit cone friction.
  if (!(info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) || (info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION))
    return r;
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
  return r;
}

}  // namespace tethersim
