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
  // The rows come in pairs, one pair per contact (the multibody world solves
  // two friction directions); a pair's rows share the contact's index.
  btMultiBodyConstraintArray& rows = m_multiBodyFrictionContactConstraints;
  for (int j = 0; j + 1 < rows.size(); j += 2) {
    btMultiBodySolverConstraint& a = rows[j];
    btMultiBodySolverConstraint& b = rows[j + 1];
    if (a.m_frictionIndex != b.m_frictionIndex || !(a.m_jacDiagABInv > 0) || !(b.m_jacDiagABInv > 0)) continue;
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
