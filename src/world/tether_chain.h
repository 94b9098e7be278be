// One tether in Bullet: a chain of equal links joined by spherical joints,
// pinned to the block and to its far end, with a force sensor at each end.
// Built either as a Featherstone btMultiBody or as rigid bodies with
// point-to-point constraints (scenario key tether.construction). Internal.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tethersim/scenario/scenario.h"
#include "tethersim/state/sim_state.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyPoint2Point;
class btMultiBodyLinkCollider;

namespace tethersim {

class TetherChain {
 public:
  // far_body: the robot chassis for a robot end (pivot in its frame), null
  // otherwise; fixed and path ends are pinned to world points.
  TetherChain(btDiscreteDynamicsWorld* world, btMultiBodyDynamicsWorld* mb_world, const Scenario& s, int index,
              btRigidBody* block, btRigidBody* far_body, const btVector3& far_pivot_local);
  ~TetherChain();
  TetherChain(const TetherChain&) = delete;
  TetherChain& operator=(const TetherChain&) = delete;

  // Before a step at time t_s: forces of a force end, the spring, joint
  // damping; the position of a path anchor.
  void PreStep(double t_s, double dt_s);
  // After a step: the end sensors and the geometry.
  void Read(double dt_s, double noise_std_N, std::mt19937_64& rng, TetherReading* out) const;
  // Joint points from the block end to the far end (links + 1 of them).
  std::vector<Eigen::Vector3d> JointPoints() const;
  // The first link whose state is not finite or moves faster than max_speed.
  std::optional<Fault> Check(double t_s, double max_speed_m_s, double max_distance_m) const;

  const std::string& name() const { return name_; }

 private:
  btVector3 LinkPoint(int i, double along) const;   // along in [-1, 1]: start to end of link i
  btVector3 LinkVelocity(int i) const;   // rigid construction only
  btVector3 LinkCom(int i) const;
  void ApplyForce(int i, const btVector3& f, const btVector3& at);
  btVector3 BlockEndForceOnLink(double dt) const;
  btVector3 FarEndForceOnLink(double dt) const;
  btVector3 PathPoint(double t_s) const;
  btVector3 ForceAt(double t_s) const;
  void BuildMultibody(const std::vector<Eigen::Vector3d>& pts);
  void BuildRigid(const std::vector<Eigen::Vector3d>& pts);

  std::string name_;
  TetherEnd end_;
  SpringConfig spring_;
  int n_;
  double link_len_;
  double link_mass_;
  double radius_;
  double ground_mu_;
  double damping_;   // mass-proportional drag on each link [1/s]
  double nominal_length_;   // chain + spring rest length
  bool collide_;

  btDiscreteDynamicsWorld* world_;
  btMultiBodyDynamicsWorld* mb_world_;
  btRigidBody* block_;
  btVector3 block_pivot_;   // in the block's centre-of-mass frame
  btRigidBody* far_body_;
  btVector3 far_pivot_;     // in far_body's frame, or the world point of a fixed or path end
  bool world_anchor_ = false;
  double last_spring_force_ = 0.0;
  double last_extension_ = 0.0;
  btVector3 applied_end_force_{0, 0, 0};

  std::unique_ptr<btCollisionShape> link_shape_;

  // multibody construction
  std::unique_ptr<btMultiBody> mb_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::unique_ptr<btMultiBodyPoint2Point> mb_block_c_;
  std::unique_ptr<btMultiBodyPoint2Point> mb_far_c_;

  // rigid construction
  std::vector<std::unique_ptr<btDefaultMotionState>> states_;
  std::vector<std::unique_ptr<btRigidBody>> links_;
  std::vector<std::unique_ptr<btPoint2PointConstraint>> joints_;
  std::unique_ptr<btPoint2PointConstraint> rb_block_c_;
  std::unique_ptr<btPoint2PointConstraint> rb_far_c_;
  std::unique_ptr<btJointFeedback> block_fb_;
  std::unique_ptr<btJointFeedback> far_fb_;
};

}  // namespace tethersim
