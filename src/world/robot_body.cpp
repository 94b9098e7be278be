#include "world/robot_body.h"

#include <algorithm>
#include <cmath>

#include "tethersim/scenario/initial_pose.h"
#include "world/bullet_util.h"

namespace tethersim {
namespace {
// Wheel order: front-left, front-right, rear-left, rear-right.
constexpr double kForward[4] = {1, 1, -1, -1};
constexpr double kLeft[4] = {1, -1, 1, -1};
bool IsLeft(int w) { return kLeft[w] > 0; }
bool Finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
}  // namespace

RobotBody::RobotBody(btDiscreteDynamicsWorld* world, const Scenario& s, int index)
    : name_(s.robots.at(static_cast<std::size_t>(index)).name), model_(s.robot), world_(world) {
  const RobotModel& m = model_;
  const Eigen::Isometry3d X_WC = InitialRobotPose(s, index);
  const btTransform X = ToBt(X_WC);

  auto box = std::make_unique<btBoxShape>(ToBt(0.5 * m.chassis_size_m));
  box->setMargin(std::min(0.001, 0.25 * m.chassis_size_m.minCoeff()));
  chassis_shape_ = std::move(box);
  btVector3 chassis_inertia;
  chassis_shape_->calculateLocalInertia(m.chassis_mass_kg, chassis_inertia);
  chassis_state_ = std::make_unique<btDefaultMotionState>(X);
  btRigidBody::btRigidBodyConstructionInfo ci(m.chassis_mass_kg, chassis_state_.get(), chassis_shape_.get(),
                                              chassis_inertia);
  ci.m_friction = 0.0;
  ci.m_restitution = 0.0;
  chassis_ = std::make_unique<btRigidBody>(ci);
  chassis_->setActivationState(DISABLE_DEACTIVATION);
  world_->addRigidBody(chassis_.get(), kRobotGroup, kGroundGroup | kBlockGroup | kRobotGroup);

  // Wheels touch the ground at one point: a sphere for contact, the inertia of
  // a disc for dynamics.
  wheel_shape_ = std::make_unique<btSphereShape>(m.wheel_radius_m);
  const double r = m.wheel_radius_m, w = m.wheel_width_m, mw = m.wheel_mass_kg;
  const btVector3 wheel_inertia(mw * (3 * r * r + w * w) / 12.0, 0.5 * mw * r * r, mw * (3 * r * r + w * w) / 12.0);
  for (int k = 0; k < 4; ++k) {
    const btVector3 axle(kForward[k] * 0.5 * m.wheelbase_m, kLeft[k] * 0.5 * m.track_m, 0.0);
    wheel_states_[k] = std::make_unique<btDefaultMotionState>(X * btTransform(btQuaternion::getIdentity(), axle));
    btRigidBody::btRigidBodyConstructionInfo wi(mw, wheel_states_[k].get(), wheel_shape_.get(), wheel_inertia);
    wi.m_friction = m.wheel_ground_mu;
    wi.m_restitution = 0.0;
    wheels_[k] = std::make_unique<btRigidBody>(wi);
    wheels_[k]->setActivationState(DISABLE_DEACTIVATION);
    world_->addRigidBody(wheels_[k].get(), kRobotGroup, kGroundGroup | kBlockGroup);
    hinges_[k] = std::make_unique<btHingeConstraint>(*chassis_, *wheels_[k], axle, btVector3(0, 0, 0),
                                                      btVector3(0, 1, 0), btVector3(0, 1, 0));
    // The hinge's own error reduction: the world's is the multibody pins' (solver.pin_erp).
    hinges_[k]->setParam(BT_CONSTRAINT_ERP, s.solver.erp);
    feedback_[k] = std::make_unique<btJointFeedback>();
    hinges_[k]->enableFeedback(true);
    hinges_[k]->setJointFeedback(feedback_[k].get());
    world_->addConstraint(hinges_[k].get(), true);
  }
  if (s.robots[static_cast<std::size_t>(index)].drive.mode == DriveMode::kTorque) {
    const double tq = s.robots[static_cast<std::size_t>(index)].drive.wheel_torque_N_m;
    CommandTorques(tq, tq);
  } else {
    const double v = s.robots[static_cast<std::size_t>(index)].drive.wheel_speed_rad_s;
    CommandSpeeds(v, v);
  }
}

RobotBody::~RobotBody() {
  for (auto& h : hinges_) world_->removeConstraint(h.get());
  for (auto& w : wheels_) world_->removeRigidBody(w.get());
  world_->removeRigidBody(chassis_.get());
}

btVector3 RobotBody::hitch_local() const { return ToBt(model_.hitch_m); }

void RobotBody::CommandSpeeds(double left_rad_s, double right_rad_s) {
  torque_mode_ = false;
  const double lim = model_.max_wheel_speed_rad_s;
  for (int k = 0; k < 4; ++k) command_[k] = std::clamp(IsLeft(k) ? left_rad_s : right_rad_s, -lim, lim);
}

void RobotBody::CommandTorques(double left_N_m, double right_N_m) {
  torque_mode_ = true;
  const double lim = model_.max_wheel_torque_N_m;
  for (int k = 0; k < 4; ++k) command_[k] = std::clamp(IsLeft(k) ? left_N_m : right_N_m, -lim, lim);
}

void RobotBody::PreStep(double dt_s) {
  const btVector3 axis = chassis_->getWorldTransform().getBasis().getColumn(1);
  for (int k = 0; k < 4; ++k) {
    if (torque_mode_) {
      hinges_[k]->enableAngularMotor(false, 0, 0);
      // Beyond the speed limit the motor gives no more torque in that direction.
      const double spin = (wheels_[k]->getAngularVelocity() - chassis_->getAngularVelocity()).dot(axis);
      double tq = command_[k];
      if (std::abs(spin) >= model_.max_wheel_speed_rad_s && tq * spin > 0) tq = 0;
      wheels_[k]->applyTorque(axis * tq);
      chassis_->applyTorque(-axis * tq);
    } else {
      // The hinge measures B relative to A about -y here: forward is a negative target.
      const double dv = model_.max_wheel_accel_rad_s2 * dt_s;
      target_[k] += std::clamp(command_[k] - target_[k], -dv, dv);
      hinges_[k]->enableAngularMotor(true, -target_[k], model_.max_wheel_torque_N_m * dt_s);
    }
  }
}

RobotState RobotBody::State() const {
  RobotState s;
  const btTransform& X = chassis_->getCenterOfMassTransform();
  s.p_m = ToEigen(X.getOrigin());
  const btVector3 fwd = X.getBasis().getColumn(0);
  const btVector3 axis = X.getBasis().getColumn(1);
  s.heading_rad = std::atan2(fwd.y(), fwd.x());
  s.forward_speed_m_s = chassis_->getLinearVelocity().dot(fwd);
  s.yaw_rate_rad_s = chassis_->getAngularVelocity().z();
  s.p_hitch_m = ToEigen(X * hitch_local());
  for (int k = 0; k < 4; ++k) {
    s.wheel_speed_rad_s[k] = (wheels_[k]->getAngularVelocity() - chassis_->getAngularVelocity()).dot(axis);
    if (torque_mode_) {
      s.wheel_torque_N_m[k] = command_[k];
    } else {
      // The hinge's reaction about its axis is the motor's torque.
      s.wheel_torque_N_m[k] = feedback_[k]->m_appliedTorqueBodyB.dot(axis);
    }
  }
  return s;
}

std::optional<Fault> RobotBody::Check(double t_s, double max_speed_m_s, double max_distance_m) const {
  auto check = [&](const btRigidBody* b, const std::string& part) -> std::optional<Fault> {
    const btVector3 p = b->getCenterOfMassPosition();
    const btVector3 v = b->getLinearVelocity();
    if (!Finite(p)) return Fault{t_s, name_ + " " + part, "position", std::nan("")};
    if (!Finite(v) || !Finite(b->getAngularVelocity())) return Fault{t_s, name_ + " " + part, "velocity", std::nan("")};
    if (v.length() > max_speed_m_s) return Fault{t_s, name_ + " " + part, "speed_m_s", v.length()};
    if (p.length() > max_distance_m) return Fault{t_s, name_ + " " + part, "distance_m", p.length()};
    return std::nullopt;
  };
  if (auto f = check(chassis_.get(), "chassis")) return f;
  for (int k = 0; k < 4; ++k)
    if (auto f = check(wheels_[k].get(), "wheel " + std::to_string(k))) return f;
  return std::nullopt;
}

}  // namespace tethersim
