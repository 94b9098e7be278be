#include "world/rope_constraint.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace tethersim {

RopeConstraint::RopeConstraint(btMultiBody* body, int link, const btVector3& pivot, btMultiBody* drum, int drum_link,
                               double drum_radius_m, double length_at_zero_m)
    : UnilateralRowConstraint(body, drum, link, drum_link, 1, true, MULTIBODY_CONSTRAINT_LIMIT),
      pivot_(pivot),
      drum_link_(drum_link),
      radius_(drum_radius_m),
      length_at_zero_(length_at_zero_m) {
  finalizeMultiDof();
}

void RopeConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  // d(paid out)/dt = r theta_dot: the drum's part of the row's Jacobian.
  jac_drum_.assign(static_cast<std::size_t>(6 + m_bodyB->getNumDofs()), 0.0);
  jac_drum_[static_cast<std::size_t>(6 + m_bodyB->getLink(drum_link_).m_dofOffset)] = radius_;
  m_numDofsFinalized = m_jacSizeBoth;
}

int RopeConstraint::IslandOf(btMultiBody* mb, int link) const {
  const btMultiBodyLinkCollider* c = link < 0 ? mb->getBaseCollider() : mb->getLink(link).m_collider;
  return c ? c->getIslandTag() : -1;
}

int RopeConstraint::getIslandIdA() const { return IslandOf(m_bodyA, m_linkA); }
int RopeConstraint::getIslandIdB() const { return IslandOf(m_bodyB, m_linkB); }

btVector3 RopeConstraint::PointWorld() const { return m_bodyA->localPosToWorld(m_linkA, pivot_); }

btVector3 RopeConstraint::DrumCentre() const { return m_bodyB->getBasePos(); }

double RopeConstraint::PaidOut_m() const { return length_at_zero_ + radius_ * m_bodyB->getJointPos(drum_link_); }

void RopeConstraint::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                          const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  internalSetAppliedImpulse(0, 0);
  const btVector3 p = PointWorld();
  const btVector3 c = DrumCentre();
  const btVector3 d = p - c;
  const double dist = d.length();
  if (dist < 1e-9) return;
  const btVector3 u = d / dist;
  // slack = paid out - distance >= 0; its rate is r theta_dot - u . v_point
  // + u . v_centre (the last zero on a fixed base).
  if (!m_bodyB->hasFixedBase()) {
    const std::size_t n = jac_drum_.size();
    jac_base_.assign(n, 0.0);
    m_bodyB->fillContactJacobianMultiDof(-1, c, u, jac_base_.data(), data.scratch_r, data.scratch_v, data.scratch_m);
    for (std::size_t i = 0; i < n; ++i) jac_base_[i] += jac_drum_[i];
  }
  btScalar* jac_b = m_bodyB->hasFixedBase() ? jac_drum_.data() : jac_base_.data();
  AddRow(rows, data, info, 0, nullptr, jac_b, -u, p, c, PaidOut_m() - dist);
}

}  // namespace tethersim
