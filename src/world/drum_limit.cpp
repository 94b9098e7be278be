#include "world/drum_limit.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>

namespace tethersim {

DrumLimit::DrumLimit(btMultiBody* drum, int link, double lower_rad, double upper_rad)
    : UnilateralRowConstraint(drum, drum, link, link, 2, true, MULTIBODY_CONSTRAINT_LIMIT),
      lower_(lower_rad),
      upper_(upper_rad) {
  finalizeMultiDof();
}

void DrumLimit::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  const std::size_t n = static_cast<std::size_t>(6 + m_bodyA->getNumDofs());
  const std::size_t dof = static_cast<std::size_t>(6 + m_bodyA->getLink(m_linkA).m_dofOffset);
  jac_up_.assign(n, 0.0);
  jac_down_.assign(n, 0.0);
  zero_.assign(n, 0.0);
  jac_up_[dof] = 1.0;
  jac_down_[dof] = -1.0;
  m_numDofsFinalized = m_jacSizeBoth;
}

int DrumLimit::getIslandIdA() const {
  const btMultiBodyLinkCollider* c = m_bodyA->getLink(m_linkA).m_collider;
  return c ? c->getIslandTag() : -1;
}
int DrumLimit::getIslandIdB() const { return getIslandIdA(); }

void DrumLimit::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                     const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  const double theta = m_bodyA->getJointPos(m_linkA);
  for (int row = 0; row < 2; ++row) {
    internalSetAppliedImpulse(row, 0);
    const double bound = row == 0 ? lower_ : upper_;
    if (!std::isfinite(bound)) continue;
    // gap >= 0: the drum on the allowed side, by this much.
    const double gap = row == 0 ? theta - bound : bound - theta;
    AddRow(rows, data, info, row, row == 0 ? jac_up_.data() : jac_down_.data(), zero_.data(), btVector3(0, 0, 0),
           btVector3(0, 0, 0), btVector3(0, 0, 0), gap);
  }
}

}  // namespace tethersim
