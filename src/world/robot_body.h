// One robot in Bullet: a box chassis on four wheels, each a rigid body on a
// motorised hinge, driven by wheel speed targets or wheel torques. Robot
// frame: x forward, z up; world frame W for poses; rad/s, N m, metres.
// Internal.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "tethersim/scenario/scenario.h"
#include "tethersim/state/sim_state.h"

namespace tethersim {

class RobotBody {
 public:
  RobotBody(btDiscreteDynamicsWorld* world, const Scenario& s, int index);
  ~RobotBody();
  RobotBody(const RobotBody&) = delete;
  RobotBody& operator=(const RobotBody&) = delete;

  void CommandSpeeds(double left_rad_s, double right_rad_s);
  void CommandTorques(double left_N_m, double right_N_m);
  void PreStep(double dt_s);
  RobotState State() const;
  std::optional<Fault> Check(double t_s, double max_speed_m_s, double max_distance_m) const;

  btRigidBody* chassis() { return chassis_.get(); }
  btVector3 hitch_local() const;   // in the chassis centre-of-mass frame
  const std::string& name() const { return name_; }

 private:
  btVector3 AxleWorld() const;

  std::string name_;
  RobotModel model_;
  btDiscreteDynamicsWorld* world_;
  bool torque_mode_ = false;
  std::array<double, 4> command_{};   // rad/s or N m per wheel, forward positive
  std::array<double, 4> target_{};    // rate-limited speed targets [rad/s]

  std::unique_ptr<btCollisionShape> chassis_shape_;
  std::unique_ptr<btCollisionShape> wheel_shape_;
  std::unique_ptr<btDefaultMotionState> chassis_state_;
  std::unique_ptr<btRigidBody> chassis_;
  std::array<std::unique_ptr<btDefaultMotionState>, 4> wheel_states_;
  std::array<std::unique_ptr<btRigidBody>, 4> wheels_;
  std::array<std::unique_ptr<btHingeConstraint>, 4> hinges_;
  std::array<std::unique_ptr<btJointFeedback>, 4> feedback_;
};

}  // namespace tethersim
