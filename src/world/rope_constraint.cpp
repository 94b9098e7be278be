#include "world/rope_constraint.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>

namespace tethersim {

RopeConstraint::RopeConstraint(btMultiBody* body, int link, const btVector3& pivot, btMultiBody* drum, int drum_link,
                               double drum_radius_m, double length_at_zero_m)
    : UnilateralRowConstraint(body, drum, link, drum_link, 1, true, MULTIBODY_CONSTRAINT_LIMIT),
      pivot_(pivot),
      drum_link_(drum_link),
      radius_(drum_radius_m),
      length_at_zero_(length_at_zero_m),
      base_at_start_(drum->getWorldToBaseRot()) {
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

double RopeConstraint::PaidOut_m() const {
  double turned_rad = m_bodyB->getJointPos(drum_link_);
  if (!m_bodyB->hasFixedBase()) turned_rad += BaseTwist_rad();
  return length_at_zero_ + radius_ * turned_rad;
}

double RopeConstraint::BaseTwist_rad() const {
  // The base's rotation since the start, in its own frame, and its twist
  // about the drum's axis (the swing-twist split).
  const btQuaternion q = base_at_start_ * m_bodyB->getWorldToBaseRot().inverse();
  const btVector3 a = m_bodyB->getLink(drum_link_).getAxisTop(0);
  double s = btVector3(q.x(), q.y(), q.z()).dot(a), w = q.w();
  if (w < 0) {
    s = -s;
    w = -w;
  }
  return 2.0 * std::atan2(s, w);
}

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
  // slack = paid out - distance >= 0; its rate is r theta_dot - u . v_point,
  // on a moving base also + u . v_centre + r (omega_base . axis): the drum
  // winds by its turn in the world, the joint's and the base's.
  if (!m_bodyB->hasFixedBase()) {
    const std::size_t n = jac_drum_.size();
    const btVector3 axis = m_bodyB->localDirToWorld(drum_link_, m_bodyB->getLink(drum_link_).getAxisTop(0));
    jac_base_.assign(n, 0.0);
    m_bodyB->fillConstraintJacobianMultiDof(-1, c, radius_ * axis, u, jac_base_.data(), data.scratch_r,
                                            data.scratch_v, data.scratch_m);
    for (std::size_t i = 0; i < n; ++i) jac_base_[i] += jac_drum_[i];
  }
  btScalar* jac_b = m_bodyB->hasFixedBase() ? jac_drum_.data() : jac_base_.data();
  AddRow(rows, data, info, 0, nullptr, jac_b, -u, p, c, PaidOut_m() - dist);
}

}  // namespace tethersim
