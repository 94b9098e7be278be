#include "world/winch_drum.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tethersim {
namespace {
constexpr double kHugeImpulse = 1e6;
constexpr double kNoBound = std::numeric_limits<double>::infinity();
}

WinchDrum::WinchDrum(btMultiBodyDynamicsWorld* world, const WinchConfig& config, const btVector3& centre,
                     btMultiBody* chain, int link, const btVector3& pivot, double segment_m, btRigidBody* mount,
                     const btVector3& mount_pivot)
    : world_(world), config_(config), brake_(config.brake) {
  const double J = config.rotor_inertia_kg_m2;
  // The base: fixed at the drum's centre (its mass and inertia then do
  // nothing), or the housing welded to a chassis, oriented as the chassis,
  // with the inertia of a solid sphere of twice the drum's radius. The drum
  // turns about the base's z axis on a fixed base (the axis does not change
  // the rope's length; only J does), about the chassis's y axis (its wheels')
  // on a robot. On a robot the housing and the drum each carry half of
  // mount_mass_kg; on a fixed base the drum's mass is on its axis.
  const bool fixed = mount == nullptr;
  if (fixed) {
    drum_ = std::make_unique<btMultiBody>(1, 1.0, btVector3(1, 1, 1), true, false);
    drum_->setBasePos(centre);
    drum_->setWorldToBaseRot(btQuaternion::getIdentity());
    drum_->setupRevolute(0, 1.0, btVector3(J, J, J), -1, btQuaternion::getIdentity(), btVector3(0, 0, 1),
                         btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  } else {
    const double m_h = 0.5 * config.mount_mass_kg;
    const double I_h = 0.4 * m_h * std::pow(2.0 * config.drum_radius_m, 2);
    drum_ = std::make_unique<btMultiBody>(1, m_h, btVector3(I_h, I_h, I_h), false, false);
    drum_->setBasePos(centre);
    drum_->setWorldToBaseRot(mount->getCenterOfMassTransform().getRotation().inverse());
    drum_->setupRevolute(0, m_h, btVector3(J, J, J), -1, btQuaternion::getIdentity(), btVector3(0, 1, 0),
                         btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  }
  drum_->finalizeMultiDof();
  drum_->setLinearDamping(0);
  drum_->setAngularDamping(0);
  drum_->setCanSleep(false);
  drum_->setMaxCoordinateVelocity(1e4);
  drum_->setHasSelfCollision(false);
  world_->addMultiBody(drum_.get());
  // A collider that touches nothing: it gives the drum an island, so that the
  // world solves its rows with the tether's.
  shape_ = std::make_unique<btSphereShape>(btScalar(config.drum_radius_m));
  collider_ = std::make_unique<btMultiBodyLinkCollider>(drum_.get(), 0);
  collider_->setCollisionShape(shape_.get());
  collider_->setWorldTransform(btTransform(btQuaternion::getIdentity(), centre));
  world_->addCollisionObject(collider_.get(), 0, 0);
  drum_->getLink(0).m_collider = collider_.get();

  if (!fixed) {
    // The housing's collider touches nothing either: the weld's island is the chassis's.
    base_collider_ = std::make_unique<btMultiBodyLinkCollider>(drum_.get(), -1);
    base_collider_->setCollisionShape(shape_.get());
    base_collider_->setWorldTransform(drum_->getBaseWorldTransform());
    world_->addCollisionObject(base_collider_.get(), 0, 0);
    drum_->setBaseCollider(base_collider_.get());
    weld_ = std::make_unique<btMultiBodyFixedConstraint>(drum_.get(), -1, mount, btVector3(0, 0, 0), mount_pivot,
                                                         btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
    weld_->setMaxAppliedImpulse(kHugeImpulse);
    world_->addMultiBodyConstraint(weld_.get());
  }
  rope_ = std::make_unique<RopeConstraint>(chain, link, pivot, drum_.get(), 0, config.drum_radius_m, segment_m);
  rope_->setMaxAppliedImpulse(kHugeImpulse);
  world_->addMultiBodyConstraint(rope_.get());
  if (config.mode == WinchMode::kSpeed) {
    CommandSpeed(config.speed_rad_s);
  } else {
    CommandTorque(config.torque_N_m);
  }
  friction_ = std::make_unique<btMultiBodyJointMotor>(drum_.get(), 0, 0.0, 0.0);
  world_->addMultiBodyConstraint(friction_.get());
  // The end stop (the chain's end at the drum's rim) and the ratchet's pawl,
  // as bounds on the drum's pay-out angle.
  const double r = config.drum_radius_m;
  limits_ = std::make_unique<DrumLimit>(drum_.get(), 0, (r - segment_m) / r, kNoBound);
  limits_->setMaxAppliedImpulse(kHugeImpulse);
  world_->addMultiBodyConstraint(limits_.get());
}

WinchDrum::~WinchDrum() {
  world_->removeMultiBodyConstraint(limits_.get());
  world_->removeMultiBodyConstraint(friction_.get());
  if (speed_motor_) world_->removeMultiBodyConstraint(speed_motor_.get());
  world_->removeMultiBodyConstraint(rope_.get());
  if (weld_) world_->removeMultiBodyConstraint(weld_.get());
  if (base_collider_) world_->removeCollisionObject(base_collider_.get());
  world_->removeCollisionObject(collider_.get());
  world_->removeMultiBody(drum_.get());
}

double WinchDrum::MotorTorque_N_m(double dt_s) const {
  if (config_.mode == WinchMode::kTorque) return motor_torque_N_m_;
  return speed_motor_ ? -speed_motor_->getAppliedImpulse(0) / dt_s : 0.0;
}

double WinchDrum::Speed_rad_s() const { return -drum_->getJointVel(0); }

btVector3 WinchDrum::ForceOnChain(double dt_s) const {
  const btVector3 d = centre() - rope_->PointWorld();
  const double n = d.length();
  return n > 1e-12 ? d / n * Tension_N(dt_s) : btVector3(0, 0, 0);
}

double WinchDrum::AvailableTorque_N_m(double reel_in_speed_rad_s) const {
  // The motor's torque-speed line in the direction it turns; a motor turned
  // against its torque (lowering a load) holds up to its full torque.
  return config_.max_torque_N_m * std::clamp(1.0 - std::abs(reel_in_speed_rad_s) / config_.max_speed_rad_s, 0.0, 1.0);
}

void WinchDrum::CommandTorque(double torque_N_m) {
  config_.mode = WinchMode::kTorque;
  config_.torque_N_m = torque_N_m;
  if (speed_motor_) speed_motor_->setMaxAppliedImpulse(0);
}

void WinchDrum::CommandSpeed(double speed_rad_s) {
  if (!speed_motor_) {
    speed_motor_ = std::make_unique<btMultiBodyJointMotor>(drum_.get(), 0, 0.0, 0.0);
    speed_motor_->finalizeMultiDof();   // its impulse is read before the first step
    world_->addMultiBodyConstraint(speed_motor_.get());
  }
  config_.mode = WinchMode::kSpeed;
  config_.speed_rad_s = std::clamp(speed_rad_s, -config_.max_speed_rad_s, config_.max_speed_rad_s);
}

void WinchDrum::PreStep(double dt_s) {
  const double w_in = Speed_rad_s();
  if (config_.mode == WinchMode::kTorque) {
    const double limit = (config_.torque_N_m >= 0) == (w_in >= 0) ? AvailableTorque_N_m(w_in) : config_.max_torque_N_m;
    motor_torque_N_m_ = std::clamp(config_.torque_N_m, -limit, limit);
    drum_->addJointTorque(0, -motor_torque_N_m_);
  } else {
    speed_motor_->setVelocityTarget(-config_.speed_rad_s);
    speed_motor_->setMaxAppliedImpulse(config_.max_torque_N_m * dt_s);
  }
  const double hold = config_.friction_N_m + (brake_ ? config_.brake_torque_N_m : 0.0);
  friction_->setVelocityTarget(0.0);
  friction_->setMaxAppliedImpulse(hold * dt_s);
  if (config_.ratchet) {
    ratchet_bound_rad_ = std::min(ratchet_bound_rad_, static_cast<double>(drum_->getJointPos(0)));
    limits_->SetUpper(ratchet_bound_rad_);
  }
}

}  // namespace tethersim
