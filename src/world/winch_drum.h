// A winch at a tether's far end: a drum on a revolute joint, its own
// multibody, whose base is fixed at a world point or is a housing welded to a
// robot's chassis (btMultiBodyFixedConstraint); its motor (a torque, or a
// speed held with a limited torque), Coulomb friction, a brake and a ratchet,
// and the rope from the drum to the chain's last link (RopeConstraint). The drum's
// angle is pay-out positive inside; commands and read-outs are reel-in
// positive, as the scenario's keys. The drum stops when the chain's end
// reaches its rim. Internal to the world library.
#pragma once

#include <memory>

#include "tethersim/scenario/scenario.h"
#include "world/drum_limit.h"
#include "world/rope_constraint.h"

class btCollisionShape;
class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyFixedConstraint;
class btMultiBodyJointMotor;
class btRigidBody;
class btMultiBodyLinkCollider;

namespace tethersim {

class WinchDrum {
 public:
  // chain/link/pivot: the rope's point on the tether's last link; segment_m
  // the rope's straight length at the start (its paid-out length then).
  // mount: null for a drum at the world point `centre`; else the chassis the
  // drum's housing is welded to, at mount_pivot (its centre-of-mass frame),
  // the drum turning about the chassis's y axis.
  WinchDrum(btMultiBodyDynamicsWorld* world, const WinchConfig& config, const btVector3& centre, btMultiBody* chain,
            int link, const btVector3& pivot, double segment_m, btRigidBody* mount = nullptr,
            const btVector3& mount_pivot = btVector3(0, 0, 0));
  ~WinchDrum();
  WinchDrum(const WinchDrum&) = delete;
  WinchDrum& operator=(const WinchDrum&) = delete;

  // Before a step: the motor's torque or speed, friction and brake, the ratchet.
  void PreStep(double dt_s);
  // After a step: the motor torque it applied [N m, reel-in positive].
  double MotorTorque_N_m(double dt_s) const;

  // Commands from outside, from the next step on.
  void CommandTorque(double torque_N_m);
  void CommandSpeed(double speed_rad_s);
  void CommandBrake(bool on) { brake_ = on; }

  double Tension_N(double dt_s) const { return rope_->Tension_N(dt_s); }
  // The rope's force on the chain's last link (toward the drum) [N].
  btVector3 ForceOnChain(double dt_s) const;
  double PaidOut_m() const { return rope_->PaidOut_m(); }
  double Distance_m() const { return rope_->Distance_m(); }
  // The drum's speed [rad/s, reel-in positive].
  double Speed_rad_s() const;
  btVector3 centre() const { return rope_->DrumCentre(); }
  const WinchConfig& config() const { return config_; }

 private:
  double AvailableTorque_N_m(double reel_in_speed_rad_s) const;

  btMultiBodyDynamicsWorld* world_;
  WinchConfig config_;
  bool brake_;
  double motor_torque_N_m_ = 0.0;
  double ratchet_bound_rad_ = 0.0;
  std::unique_ptr<btMultiBody> drum_;
  std::unique_ptr<btCollisionShape> shape_;
  std::unique_ptr<btMultiBodyLinkCollider> collider_;
  std::unique_ptr<RopeConstraint> rope_;
  std::unique_ptr<btMultiBodyJointMotor> speed_motor_;   // speed mode
  std::unique_ptr<btMultiBodyJointMotor> friction_;      // friction and brake: a motor toward rest
  std::unique_ptr<DrumLimit> limits_;   // the end stop and the ratchet
  std::unique_ptr<btMultiBodyLinkCollider> base_collider_;   // a robot's drum: the housing's
  std::unique_ptr<btMultiBodyFixedConstraint> weld_;   // a robot's drum: its housing on the chassis
};

}  // namespace tethersim
