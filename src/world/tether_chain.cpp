#include "world/tether_chain.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

#include <algorithm>
#include <cmath>

#include "tethersim/scenario/initial_pose.h"
#include "world/bullet_util.h"

namespace tethersim {
namespace {

// A rod's rotational inertia about its centre (x along the rod), times
// scale (tether.link_inertia_scale; the mass is not scaled), and all three
// raised by one factor so that the chain's fastest transverse mode under
// tension T (neighbouring links turning against each other, their centres
// still: omega^2 = T l / I, I a link's transverse moment) turns at most
// `phase` per step of dt (tether.stable_tension_N, stable_mode_phase_rad).
btVector3 LinkInertia(double m, double len, double r, double scale, double tension, double phase, double dt) {
  const double axial = 0.5 * m * r * r;
  const double lateral = m * (3.0 * r * r + len * len) / 12.0;
  const double floor = tension * len * dt * dt / (phase * phase);
  return std::max(scale, floor / lateral) * btVector3(axial, lateral, lateral);
}

bool Finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace

TetherChain::TetherChain(btDiscreteDynamicsWorld* world, btMultiBodyDynamicsWorld* mb_world, const Scenario& s,
                         int index, btRigidBody* block, btRigidBody* far_body, const btVector3& far_pivot_local,
                         btMultiBody* tree, int first_link)
    : world_(world),
      mb_world_(mb_world),
      block_(block),
      tree_(tree),
      first_link_(first_link),
      far_body_(far_body),
      far_pivot_(far_pivot_local) {
  const TetherSpec& spec = s.tethers.at(static_cast<std::size_t>(index));
  name_ = spec.name;
  end_ = spec.end;
  if (end_.type == TetherEndType::kWinch) {
    // A drum on a robot: the chassis carries the drum; no pin joins the chain to it.
    winch_mount_ = far_body_;
    far_body_ = nullptr;
  }
  spring_ = s.tether.spring;
  n_ = s.tether.links;
  radius_ = s.tether.radius_m;
  ground_mu_ = s.tether.ground_mu;
  damping_ = s.tether.damping_1_s;
  collide_ = s.tether.collide_with_ground && s.ground_enabled;
  nominal_length_ = spec.length_m;
  const bool winch = end_.type == TetherEndType::kWinch;
  winch_segment_m_ = winch ? end_.winch.reel_in_max_m : 0.0;
  const double chain_len = spec.length_m - (spring_.enabled ? spring_.rest_length_m : 0.0) - winch_segment_m_;
  link_len_ = chain_len / n_;
  link_mass_ = s.tether.mass_kg / n_;
  link_inertia_ = LinkInertia(link_mass_, link_len_, radius_, s.tether.link_inertia_scale, s.tether.stable_tension_N,
                              s.tether.stable_mode_phase_rad, s.solver.time_step_s);

  // The block attachment, in the block's centre-of-mass frame.
  const Eigen::Vector3d a = InitialBlockAttachment(s, index);
  Eigen::Vector3d b = InitialFarAttachment(s, index);
  if (winch) {
    // The chain ends on the line from the drum to the block attachment, the
    // rope's length from the drum.
    winch_centre_ = ToBt(b);
    const Eigen::Vector3d back = a - b;
    b += winch_segment_m_ * (back.norm() > 1e-12 ? Eigen::Vector3d(back.normalized()) : Eigen::Vector3d(1, 0, 0));
  }
  block_pivot_ = BlockTransform().inverse() * ToBt(a);
  Eigen::Vector3d chain_start = a;
  if (spring_.enabled) {
    const Eigen::Vector3d dir = (b - a).norm() > 1e-12 ? Eigen::Vector3d((b - a).normalized())
                                                       : Eigen::Vector3d(1, 0, 0);
    chain_start = a + spring_.rest_length_m * dir;
  }
  const std::vector<Eigen::Vector3d> pts = ChainPoints(chain_start, b, chain_len, n_, radius_);

  // Fixed and path ends are pinned to a world point (far_pivot_, world frame).
  world_anchor_ = end_.type == TetherEndType::kFixed || end_.type == TetherEndType::kPath;
  if (world_anchor_) far_pivot_ = ToBt(end_.point_m);

  const double len = std::max(link_len_ - 2.0 * radius_, 1e-4);
  link_shape_ = std::make_unique<btCapsuleShapeX>(radius_, len);
  branch_ = tree_ != nullptr && s.tether.construction == TetherConstruction::kTree && !spring_.enabled;
  if (branch_) {
    SetupBranch(pts);
  } else if (tree_ || s.tether.construction == TetherConstruction::kMultibody) {
    BuildMultibody(pts);
  } else {
    BuildRigid(pts);
  }
  if (winch && !branch_) AttachWinch();
}

void TetherChain::AttachWinch() {
  const btVector3 half(0.5 * link_len_, 0, 0);
  winch_ = std::make_unique<WinchDrum>(mb_world_, end_.winch, winch_centre_, mb_, MbLink(n_ - 1), half,
                                       winch_segment_m_, winch_mount_, far_pivot_);
}

btTransform TetherChain::BlockTransform() const {
  return tree_ ? tree_->getBaseWorldTransform() : block_->getCenterOfMassTransform();
}

void TetherChain::ApplyBlockForce(const btVector3& f, const btVector3& at) {
  if (tree_) {
    tree_->addBaseForce(f);
    tree_->addBaseTorque((at - tree_->getBasePos()).cross(f));
  } else {
    block_->applyForce(f, at - block_->getCenterOfMassPosition());
  }
}

void TetherChain::SetupBranch(const std::vector<Eigen::Vector3d>& pts) {
  mb_ = tree_;
  const btVector3& inertia = link_inertia_;
  const btVector3 half(0.5 * link_len_, 0, 0);
  btQuaternion parent_q = BlockTransform().getRotation();
  for (int i = 0; i < n_; ++i) {
    const btQuaternion q = FrameAlongX(pts[i + 1] - pts[i]);
    const int parent = i == 0 ? -1 : MbLink(i - 1);
    // The first link hangs from the block attachment (block frame), the others from their parent's end.
    mb_->setupSpherical(MbLink(i), link_mass_, inertia, parent, q.inverse() * parent_q, i == 0 ? block_pivot_ : half,
                        half, true);
    initial_X_.emplace_back(q, ToBt(0.5 * (pts[i] + pts[i + 1])));
    parent_q = q;
  }
}

void TetherChain::AttachBranch() {
  const int mask = collide_ ? kGroundGroup : 0;
  for (int i = 0; i < n_; ++i) {
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb_, MbLink(i));
    col->setCollisionShape(link_shape_.get());
    col->setFriction(ground_mu_);
    col->setRestitution(0);
    col->setWorldTransform(initial_X_[static_cast<std::size_t>(i)]);
    mb_world_->addCollisionObject(col.get(), kTetherGroup, mask);
    mb_->getLink(MbLink(i)).m_collider = col.get();
    colliders_.push_back(std::move(col));
  }
  if (far_body_ || world_anchor_) {
    const btVector3 half(0.5 * link_len_, 0, 0);
    mb_far_c_ = std::make_unique<btMultiBodyPoint2Point>(mb_, MbLink(n_ - 1), far_body_, half, far_pivot_);
    mb_world_->addMultiBodyConstraint(mb_far_c_.get());
  }
  if (end_.type == TetherEndType::kWinch) AttachWinch();
}

void TetherChain::BuildMultibody(const std::vector<Eigen::Vector3d>& pts) {
  const btVector3& inertia = link_inertia_;
  own_mb_ = std::make_unique<btMultiBody>(n_ - 1, link_mass_, inertia, false, false);
  mb_ = own_mb_.get();
  std::vector<btQuaternion> q(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) q[static_cast<std::size_t>(i)] = FrameAlongX(pts[i + 1] - pts[i]);
  const btVector3 half(0.5 * link_len_, 0, 0);
  mb_->setBasePos(ToBt(0.5 * (pts[0] + pts[1])));
  mb_->setWorldToBaseRot(q[0].inverse());
  for (int i = 1; i < n_; ++i) {
    const btQuaternion rot_parent_to_this = q[i].inverse() * q[i - 1];
    mb_->setupSpherical(i - 1, link_mass_, inertia, i - 2, rot_parent_to_this, half, half, true);
  }
  mb_->finalizeMultiDof();
  mb_->setLinearDamping(damping_);
  mb_->setAngularDamping(damping_);
  mb_->setHasSelfCollision(false);
  mb_->setUseGyroTerm(true);
  mb_->setMaxCoordinateVelocity(1e3);
  mb_world_->addMultiBody(mb_);

  const int mask = collide_ ? kGroundGroup : 0;
  for (int i = 0; i < n_; ++i) {
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb_, i - 1);
    col->setCollisionShape(link_shape_.get());
    col->setFriction(ground_mu_);
    col->setRestitution(0);
    btTransform X(q[static_cast<std::size_t>(i)], ToBt(0.5 * (pts[i] + pts[i + 1])));
    col->setWorldTransform(X);
    mb_world_->addCollisionObject(col.get(), kTetherGroup, mask);
    if (i == 0) {
      mb_->setBaseCollider(col.get());
    } else {
      mb_->getLink(i - 1).m_collider = col.get();
    }
    colliders_.push_back(std::move(col));
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  mb_->forwardKinematics(scratch_q, scratch_v);
  mb_->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);

  if (!spring_.enabled) {
    mb_block_c_ = tree_ ? std::make_unique<btMultiBodyPoint2Point>(mb_, -1, tree_, -1, -half, block_pivot_)
                        : std::make_unique<btMultiBodyPoint2Point>(mb_, -1, block_, -half, block_pivot_);
    mb_world_->addMultiBodyConstraint(mb_block_c_.get());
  }
  if (far_body_ || world_anchor_) {
    // A null body B pins the link to the world point far_pivot_.
    mb_far_c_ = std::make_unique<btMultiBodyPoint2Point>(mb_, n_ - 2, far_body_, half, far_pivot_);
    mb_world_->addMultiBodyConstraint(mb_far_c_.get());
  }
}

void TetherChain::BuildRigid(const std::vector<Eigen::Vector3d>& pts) {
  const btVector3& inertia = link_inertia_;
  const int mask = collide_ ? kGroundGroup : 0;
  const btVector3 half(0.5 * link_len_, 0, 0);
  for (int i = 0; i < n_; ++i) {
    btTransform X(FrameAlongX(pts[i + 1] - pts[i]), ToBt(0.5 * (pts[i] + pts[i + 1])));
    auto st = std::make_unique<btDefaultMotionState>(X);
    btRigidBody::btRigidBodyConstructionInfo info(link_mass_, st.get(), link_shape_.get(), inertia);
    info.m_friction = ground_mu_;
    info.m_restitution = 0;
    auto rb = std::make_unique<btRigidBody>(info);
    rb->setActivationState(DISABLE_DEACTIVATION);
    rb->setDamping(1.0 - std::exp(-damping_), 1.0 - std::exp(-damping_));
    world_->addRigidBody(rb.get(), kTetherGroup, mask);
    states_.push_back(std::move(st));
    links_.push_back(std::move(rb));
  }
  for (int i = 1; i < n_; ++i) {
    auto c = std::make_unique<btPoint2PointConstraint>(*links_[i - 1], *links_[i], half, -half);
    world_->addConstraint(c.get(), true);
    joints_.push_back(std::move(c));
  }
  if (!spring_.enabled) {
    rb_block_c_ = std::make_unique<btPoint2PointConstraint>(*links_.front(), *block_, -half, block_pivot_);
    block_fb_ = std::make_unique<btJointFeedback>();
    rb_block_c_->enableFeedback(true);
    rb_block_c_->setJointFeedback(block_fb_.get());
    world_->addConstraint(rb_block_c_.get(), true);
  }
  if (far_body_ || world_anchor_) {
    rb_far_c_ = far_body_ ? std::make_unique<btPoint2PointConstraint>(*links_.back(), *far_body_, half, far_pivot_)
                          : std::make_unique<btPoint2PointConstraint>(*links_.back(), half);
    if (!far_body_) rb_far_c_->setPivotB(far_pivot_);
    far_fb_ = std::make_unique<btJointFeedback>();
    rb_far_c_->enableFeedback(true);
    rb_far_c_->setJointFeedback(far_fb_.get());
    world_->addConstraint(rb_far_c_.get(), true);
  }
}

TetherChain::~TetherChain() {
  winch_.reset();
  if (mb_) {
    if (mb_far_c_) mb_world_->removeMultiBodyConstraint(mb_far_c_.get());
    if (mb_block_c_) mb_world_->removeMultiBodyConstraint(mb_block_c_.get());
    for (auto& c : colliders_) mb_world_->removeCollisionObject(c.get());
    if (own_mb_) mb_world_->removeMultiBody(mb_);
  }
  if (rb_far_c_) world_->removeConstraint(rb_far_c_.get());
  if (rb_block_c_) world_->removeConstraint(rb_block_c_.get());
  for (auto& j : joints_) world_->removeConstraint(j.get());
  for (auto& l : links_) world_->removeRigidBody(l.get());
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

void TetherChain::ApplyForce(int i, const btVector3& f, const btVector3& at) {
  const btVector3 torque = (at - LinkCom(i)).cross(f);
  if (mb_) {
    if (MbLink(i) < 0) {
      mb_->addBaseForce(f);
      mb_->addBaseTorque(torque);
    } else {
      mb_->addLinkForce(MbLink(i), f);
      mb_->addLinkTorque(MbLink(i), torque);
    }
  } else {
    links_[static_cast<std::size_t>(i)]->applyForce(f, at - LinkCom(i));
  }
}

btVector3 TetherChain::PathPoint(double t_s) const {
  const auto& p = end_.path;
  if (t_s <= p.front().t_s) return ToBt(p.front().p_m);
  for (std::size_t k = 1; k < p.size(); ++k) {
    if (t_s <= p[k].t_s) {
      const double w = (t_s - p[k - 1].t_s) / (p[k].t_s - p[k - 1].t_s);
      return ToBt(p[k - 1].p_m + w * (p[k].p_m - p[k - 1].p_m));
    }
  }
  return ToBt(p.back().p_m);
}

bool TetherChain::CommandEndForce(const Eigen::Vector3d& f_N) {
  if (end_.type != TetherEndType::kForce) return false;
  end_.force_N = f_N;
  end_.ramp_s = 0.0;
  return true;
}

bool TetherChain::CommandEndPoint(const Eigen::Vector3d& p_m) {
  if (!world_anchor_) return false;
  end_.type = TetherEndType::kFixed;
  end_.point_m = p_m;
  far_pivot_ = ToBt(p_m);
  if (mb_far_c_) mb_far_c_->setPivotInB(far_pivot_);
  if (rb_far_c_) rb_far_c_->setPivotB(far_pivot_);
  return true;
}

bool TetherChain::CommandWinchTorque(double torque_N_m) {
  if (!winch_) return false;
  winch_->CommandTorque(torque_N_m);
  return true;
}

bool TetherChain::CommandWinchSpeed(double speed_rad_s) {
  if (!winch_) return false;
  winch_->CommandSpeed(speed_rad_s);
  return true;
}

bool TetherChain::CommandWinchBrake(bool on) {
  if (!winch_) return false;
  winch_->CommandBrake(on);
  return true;
}

btVector3 TetherChain::ForceAt(double t_s) const {
  const double w = end_.ramp_s > 0 ? std::min(1.0, t_s / end_.ramp_s) : 1.0;
  return ToBt(end_.force_N * w);
}

void TetherChain::PreStep(double t_s, double dt_s) {
  if (winch_) winch_->PreStep(dt_s);
  if (end_.type == TetherEndType::kPath) {
    // The constraint pulls the end to where the path is at the end of the step.
    far_pivot_ = PathPoint(t_s + dt_s);
    if (mb_far_c_) mb_far_c_->setPivotInB(far_pivot_);
    if (rb_far_c_) rb_far_c_->setPivotB(far_pivot_);
  }
  if (end_.type == TetherEndType::kForce) {
    applied_end_force_ = ForceAt(t_s);
    ApplyForce(n_ - 1, applied_end_force_, LinkPoint(n_ - 1, 1.0));
  }
  if (branch_) {
    // Drag as explicit forces (the tree's own damping is off): known exactly
    // for the momentum balance of PostStep.
    const int nl = mb_->getNumLinks();
    scratch_w_.resize(nl + 1);
    scratch_v_.resize(nl + 1);
    mb_->compTreeLinkVelocities(&scratch_w_[0], &scratch_v_[0]);
    const btVector3& inertia = link_inertia_;
    drag_N_.setZero();
    for (int i = 0; i < n_; ++i) {
      const int l = MbLink(i);
      const btMatrix3x3& R = colliders_[static_cast<std::size_t>(i)]->getWorldTransform().getBasis();
      const btVector3 f = -damping_ * link_mass_ * (R * scratch_v_[l + 1]);
      mb_->addLinkForce(l, f);
      mb_->addLinkTorque(l, R * (-damping_ * inertia * scratch_w_[l + 1]));
      drag_N_ += f;
    }
  }
  if (spring_.enabled) {
    const btVector3 pa = BlockTransform() * block_pivot_;
    const btVector3 pb = LinkPoint(0, -1.0);
    const btVector3 d = pb - pa;
    const double len = d.length();
    const double ext = len - spring_.rest_length_m;
    const double rate = (ext - last_extension_) / dt_s;
    last_extension_ = ext;
    double f = spring_.stiffness_N_m * ext + spring_.damping_N_s_m * rate;
    if (f < 0) f = 0;  // a tether does not push
    last_spring_force_ = f;
    if (len > 1e-12) {
      const btVector3 u = d / len;
      ApplyBlockForce(f * u, pa);
      ApplyForce(0, -f * u, pb);
    }
  }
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
