#include "world/unilateral_row.h"

namespace tethersim {

void UnilateralRowConstraint::AddRow(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                     const btContactSolverInfo& info, int index, btScalar* jac_a, btScalar* jac_b,
                                     const btVector3& n_a, const btVector3& p_a, const btVector3& p_b, double gap) {
  btMultiBodySolverConstraint& r = rows.expandNonInitializing();
  r.m_orgConstraint = this;
  r.m_orgDofIndex = index;
  r.m_multiBodyA = m_bodyA;
  r.m_multiBodyB = m_bodyB;
  r.m_linkA = m_linkA;
  r.m_linkB = m_linkB;
  r.m_solverBodyIdA = data.m_fixedBodyId;
  r.m_solverBodyIdB = data.m_fixedBodyId;
  const double pos_error = gap > 0 ? 0.0 : gap;
  const double desired_velocity = gap > 0 ? -gap / info.m_timeStep : 0.0;
  fillMultiBodyConstraint(r, data, jac_a, jac_b, btVector3(0, 0, 0), n_a, p_a, p_b, pos_error, info, 0.0,
                          m_maxAppliedImpulse, false, 1.0, false, desired_velocity);
}

}  // namespace tethersim
