// Reading one tether after a step (world/tether_chain.h): where its links and
// joints are, the forces at its two ends (a branch's block end from its
// momentum balance), the sensors' readings with their noise, the stretch, and
// the check for a link gone non-finite or too fast. World frame; metres,
// newtons, seconds.
#include "world/tether_chain.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

#include <algorithm>
#include <cmath>

#include <random>
#include <string>

#include "world/bullet_util.h"

namespace tethersim {
namespace {

bool Finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace

btTransform TetherChain::BlockTransform() const {
  return tree_ ? tree_->getBaseWorldTransform() : block_->getCenterOfMassTransform();
}

btVector3 TetherChain::LinkPoint(int i, double along) const {
  const btVector3 local(0.5 * link_len_ * along, 0, 0);
  // The link colliders carry each link's world frame after every step (O(1);
  // btMultiBody::localPosToWorld walks the chain to the base).
  if (mb_) return colliders_[static_cast<std::size_t>(i)]->getWorldTransform() * local;
  return links_[static_cast<std::size_t>(i)]->getCenterOfMassTransform() * local;
}

btVector3 TetherChain::LinkCom(int i) const { return LinkPoint(i, 0.0); }

btVector3 TetherChain::LinkVelocity(int i) const {
  return links_[static_cast<std::size_t>(i)]->getLinearVelocity();
}

btVector3 TetherChain::BranchMomentum() const {
  const int nl = mb_->getNumLinks();
  scratch_w_.resize(nl + 1);
  scratch_v_.resize(nl + 1);
  mb_->compTreeLinkVelocities(&scratch_w_[0], &scratch_v_[0]);
  btVector3 p(0, 0, 0);
  for (int i = 0; i < n_; ++i)
    p += colliders_[static_cast<std::size_t>(i)]->getWorldTransform().getBasis() * scratch_v_[MbLink(i) + 1];
  return link_mass_ * p;
}

btVector3 TetherChain::BranchContactForce(double dt) const {
  btVector3 f(0, 0, 0);
  if (!collide_) return f;
  auto link_of = [this](const btCollisionObject* o) {
    const btMultiBodyLinkCollider* c = btMultiBodyLinkCollider::upcast(o);
    return c && c->m_multiBody == mb_ && c->m_link >= first_link_ && c->m_link < first_link_ + n_;
  };
  btDispatcher* d = world_->getDispatcher();
  for (int k = 0; k < d->getNumManifolds(); ++k) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(k);
    const double sign = link_of(m->getBody0()) ? 1.0 : link_of(m->getBody1()) ? -1.0 : 0.0;
    if (sign == 0.0) continue;
    for (int j = 0; j < m->getNumContacts(); ++j) {
      const btManifoldPoint& p = m->getContactPoint(j);
      // Body 0 receives +impulse along the normal and the friction directions.
      f += sign * (p.m_normalWorldOnB * p.m_appliedImpulse + p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                   p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2);
    }
  }
  return f / dt;
}

void TetherChain::PostStep(double dt_s) {
  if (!branch_) return;
  // The block's force on the branch from the branch's momentum balance over
  // the step: dP/dt = weight + drag + far-end force + contacts + block force.
  // Bullet's multibody joint-force read-outs are not used (bullet3 issue 4451).
  const btVector3 p = BranchMomentum();
  const btVector3 weight = n_ * link_mass_ * world_->getGravity();
  block_force_on_link_ =
      (p - momentum_) / dt_s - weight - drag_N_ - FarEndForceOnLink(dt_s) - BranchContactForce(dt_s);
  momentum_ = p;
}

btVector3 TetherChain::BlockEndForceOnLink(double dt) const {
  if (branch_) return block_force_on_link_;
  if (mb_block_c_)
    return -btVector3(mb_block_c_->getAppliedImpulse(0), mb_block_c_->getAppliedImpulse(1),
                      mb_block_c_->getAppliedImpulse(2)) / dt;
  if (block_fb_) return block_fb_->m_appliedForceBodyA;
  return btVector3(0, 0, 0);
}

btVector3 TetherChain::FarEndForceOnLink(double dt) const {
  if (winch_) return winch_->ForceOnChain(dt);
  if (mb_far_c_)
    return -btVector3(mb_far_c_->getAppliedImpulse(0), mb_far_c_->getAppliedImpulse(1),
                      mb_far_c_->getAppliedImpulse(2)) / dt;
  if (far_fb_) return far_fb_->m_appliedForceBodyA;
  return applied_end_force_;
}

void TetherChain::Read(double dt_s, double noise_std_N, std::mt19937_64& rng, TetherReading* out) const {
  const btVector3 pa = BlockTransform() * block_pivot_;
  const btVector3 start = LinkPoint(0, -1.0);
  btVector3 f_block;
  if (spring_.enabled) {
    btVector3 d = start - pa;
    f_block = d.length() > 1e-12 ? d.normalized() * last_spring_force_ : btVector3(0, 0, 0);
    out->spring_extension_m = d.length() - spring_.rest_length_m;
  } else {
    f_block = -BlockEndForceOnLink(dt_s);
    out->spring_extension_m = 0.0;
  }
  const btVector3 f_far = FarEndForceOnLink(dt_s);
  double nb = f_block.length(), nf = f_far.length();
  if (noise_std_N > 0) {
    std::normal_distribution<double> noise(0.0, noise_std_N);
    nb += noise(rng);
    nf += noise(rng);
  }
  out->block_end_N = nb;
  out->far_end_N = nf;
  out->tension_N = 0.5 * (nb + nf);
  out->f_block_N = ToEigen(f_block);
  const btVector3 first_dir = spring_.enabled ? (start - pa) : (LinkPoint(0, 1.0) - start);
  out->u_block = ToEigen(first_dir.length() > 1e-12 ? first_dir.normalized() : btVector3(1, 0, 0));
  out->p_block_attach_m = ToEigen(pa);

  // Stretch: every gap between points that should coincide, over the length.
  double gaps = spring_.enabled ? 0.0 : (start - pa).length();
  for (int i = 1; i < n_; ++i) gaps += (LinkPoint(i, -1.0) - LinkPoint(i - 1, 1.0)).length();
  const btVector3 last = LinkPoint(n_ - 1, 1.0);
  btVector3 far = last;
  double length = nominal_length_;
  if (far_body_ || world_anchor_) {
    far = far_body_ ? far_body_->getCenterOfMassTransform() * far_pivot_ : far_pivot_;
    gaps += (far - last).length();
  }
  if (winch_) {
    // The rope stretches only beyond its paid-out length; the tether's length
    // is what the drum has paid out now.
    far = winch_->centre();
    gaps += std::max(0.0, winch_->Distance_m() - winch_->PaidOut_m());
    length = nominal_length_ - winch_segment_m_ + winch_->PaidOut_m();
    out->winch_length_m = length;
    out->winch_speed_m_s = winch_->Speed_rad_s() * winch_->config().drum_radius_m;
    out->winch_torque_N_m = winch_->MotorTorque_N_m(dt_s);
  }
  out->p_far_attach_m = ToEigen(far);
  out->stretch = gaps / length;
}

std::vector<Eigen::Vector3d> TetherChain::JointPoints() const {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<std::size_t>(n_) + 1);
  pts.push_back(ToEigen(LinkPoint(0, -1.0)));
  for (int i = 0; i < n_; ++i) pts.push_back(ToEigen(LinkPoint(i, 1.0)));
  return pts;
}

std::optional<Fault> TetherChain::Check(double t_s, double max_speed_m_s, double max_distance_m) const {
  for (int i = 0; i < n_; ++i) {
    const btVector3 p = LinkCom(i);
    const std::string body = name_ + " link " + std::to_string(i);
    if (!Finite(p)) return Fault{t_s, body, "position", std::nan("")};
    if (p.length() > max_distance_m) return Fault{t_s, body, "distance_m", p.length()};
  }
  if (mb_) {
    if (!branch_) {
      for (int k = 0; k < mb_->getNumDofs() + 6; ++k) {
        const double v = mb_->getVelocityVector()[k];
        if (!std::isfinite(v)) return Fault{t_s, name_, "velocity", v};
      }
      const double v = mb_->getBaseVel().length();
      if (v > max_speed_m_s) return Fault{t_s, name_ + " link 0", "speed_m_s", v};
    }
    // Link speeds: finite differences are not kept; bound joint rates instead.
    for (int i = branch_ ? 0 : 1; i < n_; ++i) {
      const btScalar* w = mb_->getJointVelMultiDof(MbLink(i));
      const double rate = btVector3(w[0], w[1], w[2]).length() * link_len_;
      if (!std::isfinite(rate)) return Fault{t_s, name_ + " link " + std::to_string(i), "velocity", rate};
      if (rate > max_speed_m_s) return Fault{t_s, name_ + " link " + std::to_string(i), "speed_m_s", rate};
    }
  } else {
    for (int i = 0; i < n_; ++i) {
      const double v = LinkVelocity(i).length();
      if (!std::isfinite(v) || v > max_speed_m_s)
        return Fault{t_s, name_ + " link " + std::to_string(i), "speed_m_s", v};
    }
  }
  return std::nullopt;
}

}  // namespace tethersim
