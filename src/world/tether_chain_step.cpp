// One tether's part of a step (world/tether_chain.h): before it, the forces of
// a force end, the spring and the branch's drag, and a path end's anchor; the
// commands that replace the scenario's far end. World frame; metres, newtons,
// seconds.
#include "world/tether_chain.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyPoint2Point.h>

#include <algorithm>
#include <cmath>

#include "world/bullet_util.h"

namespace tethersim {

void TetherChain::ApplyBlockForce(const btVector3& f, const btVector3& at) {
  if (tree_) {
    tree_->addBaseForce(f);
    tree_->addBaseTorque((at - tree_->getBasePos()).cross(f));
  } else {
    block_->applyForce(f, at - block_->getCenterOfMassPosition());
  }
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

}  // namespace tethersim
