// The Bullet objects of one world: solver, ground, block, tethers, robots.
// World frame W (z up, the ground at z = 0), SI units. Internal to the world
// library.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "tethersim/scenario/scenario.h"
#include "tethersim/state/sim_state.h"
#include "world/robot_body.h"
#include "world/tether_chain.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;
class btMLCPSolverInterface;

namespace tethersim {

class MultiBodySolver;

class BulletScene {
 public:
  explicit BulletScene(const Scenario& s);
  ~BulletScene();

  void Step();
  BlockState Block() const;
  // The block's contact points with the ground after the last step.
  std::vector<GroundContact> BlockGroundContacts() const;
  std::optional<Fault> Check() const;
  // The block's collision object (a rigid body, or the multibody's base collider).
  const btCollisionObject* block_object() const;

  const Scenario scenario;
  double dt_s;
  long steps = 0;
  double t_s = 0.0;
  int solver_iterations = 0;   // of the last step (the iterative multibody solver only; else 0)
  std::vector<TetherReading> readings;
  std::optional<Fault> fault;
  std::vector<std::unique_ptr<RobotBody>> robots;
  std::vector<std::unique_ptr<TetherChain>> tethers;

 private:
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMLCPSolverInterface> mlcp_;
  std::unique_ptr<btConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  btMultiBodyDynamicsWorld* mb_world_ = nullptr;   // world_ when it is a multibody world
  MultiBodySolver* mb_solver_ = nullptr;           // solver_ when it is the iterative multibody solver

  std::unique_ptr<btCollisionShape> ground_shape_;
  std::unique_ptr<btRigidBody> ground_;
  std::unique_ptr<btCollisionShape> block_shape_;
  std::vector<std::unique_ptr<btCollisionShape>> block_parts_;   // a compound shape's children
  btTransform X_BP_ = btTransform::getIdentity();                // Bullet's block frame (principal axes) in the body frame
  std::unique_ptr<btDefaultMotionState> block_state_;
  std::unique_ptr<btRigidBody> block_;   // block.body rigid; else null
  // block.body multibody: the block as a floating Featherstone base; in the
  // tree construction the tethers are its branches, else it has no links
  std::unique_ptr<btMultiBody> block_mb_;
  std::unique_ptr<btMultiBodyLinkCollider> block_collider_;
  double block_damping_1_s_ = 0.0;

  btTransform BlockTransform() const;   // Bullet's block frame P in the world (the body frame B turned by X_BP_)
  btVector3 BlockVelocity() const;
  btVector3 BlockOmega() const;
  void AddRobots(const Scenario& s);
  // The robot chassis a tether's far end is pinned to (and the hitch in its frame), or null.
  btRigidBody* FarBody(const Scenario& s, int i, btVector3* pivot);
  // The block as a multibody base (and, in the tree construction, the tethers as its branches).
  void BuildBlockMultibody(const Scenario& s, const btVector3& inertia);
  std::mt19937_64 rng_;
};

}  // namespace tethersim
