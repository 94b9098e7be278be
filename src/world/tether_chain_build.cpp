// Building one tether (world/tether_chain.h): its links' mass and inertia,
// their bodies and joints in the chosen construction (its own multibody,
// rigid bodies with point-to-point joints, or a branch of the block's tree),
// the pins at the block and at the far end, a winch's drum; and taking them
// out of the world again. World frame, metres, kilograms, seconds.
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

}  // namespace tethersim
