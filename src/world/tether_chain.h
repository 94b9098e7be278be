// One tether in Bullet: a chain of equal links joined by spherical joints,
// pinned to the block and to its far end, with a force sensor at each end.
// Built as its own Featherstone btMultiBody, as rigid bodies with
// point-to-point constraints, or as a branch of the block's Featherstone tree
// (scenario key tether.construction). A winch end (WinchDrum) pulls the
// chain's far end through a straight rope of variable length. World frame
// (+z up); metres, kilograms, newtons, seconds. Internal to the world library:
// built in tether_chain_build.cpp, stepped and commanded in
// tether_chain_step.cpp, read in tether_chain_read.cpp.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tethersim/scenario/scenario.h"
#include "tethersim/state/sim_state.h"
#include "world/winch_drum.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyPoint2Point;
class btMultiBodyLinkCollider;

namespace tethersim {

class TetherChain {
 public:
  // far_body: the robot chassis for a robot end or a drum on a robot (pivot
  // in its frame), null otherwise; fixed and path ends are pinned to world points.
  // tree: the block's multibody (the block is its base; block is then null).
  // In the tree construction a tether without a spring becomes the tree's
  // links first_link .. first_link + links - 1 (set up here, before the tree
  // is finalised; then AttachBranch); otherwise it is its own multibody,
  // pinned (or, with a spring, pulling) on the tree's base.
  TetherChain(btDiscreteDynamicsWorld* world, btMultiBodyDynamicsWorld* mb_world, const Scenario& s, int index,
              btRigidBody* block, btRigidBody* far_body, const btVector3& far_pivot_local,
              btMultiBody* tree = nullptr, int first_link = 0);
  ~TetherChain();
  TetherChain(const TetherChain&) = delete;
  TetherChain& operator=(const TetherChain&) = delete;

  // Before a step at time t_s: forces of a force end, the spring, joint
  // damping; the position of a path anchor.
  void PreStep(double t_s, double dt_s);
  // A branch, after the tree is finalised and added to the world: colliders and the far pin.
  void AttachBranch();
  bool is_branch() const { return branch_; }
  int num_links() const { return n_; }
  // After a step, before Read: a branch's block-end force from its momentum balance.
  void PostStep(double dt_s);
  // After a step: the end sensors and the geometry.
  void Read(double dt_s, double noise_std_N, std::mt19937_64& rng, TetherReading* out) const;
  // Joint points from the block end to the far end (links + 1 of them).
  std::vector<Eigen::Vector3d> JointPoints() const;
  // The first link whose state is not finite or moves faster than max_speed.
  std::optional<Fault> Check(double t_s, double max_speed_m_s, double max_distance_m) const;

  const std::string& name() const { return name_; }

  // Commands from outside that replace the scenario's far end from the next
  // step on: a force end's force (world frame, N; no ramp), a fixed or path
  // end's anchor (world point, m; held, the path no longer followed).
  // Return false, changing nothing, for an end of another type.
  bool CommandEndForce(const Eigen::Vector3d& f_N);
  bool CommandEndPoint(const Eigen::Vector3d& p_m);
  // A winch end's motor torque or drum speed (reel-in positive) and brake.
  bool CommandWinchTorque(double torque_N_m);
  bool CommandWinchSpeed(double speed_rad_s);
  bool CommandWinchBrake(bool on);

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
  void SetupBranch(const std::vector<Eigen::Vector3d>& pts);
  void AttachWinch();
  int MbLink(int i) const { return branch_ ? first_link_ + i : i - 1; }   // -1: the base
  btTransform BlockTransform() const;
  void ApplyBlockForce(const btVector3& f, const btVector3& at);
  btVector3 BranchMomentum() const;
  btVector3 BranchContactForce(double dt) const;

  std::string name_;
  TetherEnd end_;
  SpringConfig spring_;
  int n_;
  double link_len_;
  double link_mass_;
  double radius_;
  double ground_mu_;
  double damping_;   // mass-proportional drag on each link [1/s]
  btVector3 link_inertia_;   // each link's principal moments (kg m^2; x along the link)
  double nominal_length_;   // chain + spring rest length (+ a winch's rope at the start)
  bool collide_;

  btDiscreteDynamicsWorld* world_;
  btMultiBodyDynamicsWorld* mb_world_;
  btRigidBody* block_;      // null when the block is tree_'s base
  btMultiBody* tree_;       // the block's multibody (block.body multibody), or null
  bool branch_ = false;     // this tether's links are tree_'s links
  int first_link_ = 0;
  btVector3 block_pivot_;   // in the block's centre-of-mass frame
  btRigidBody* far_body_;
  btVector3 far_pivot_;     // in far_body's frame, or the world point of a fixed or path end
  bool world_anchor_ = false;
  double last_spring_force_ = 0.0;
  double last_extension_ = 0.0;
  btVector3 applied_end_force_{0, 0, 0};

  std::unique_ptr<btCollisionShape> link_shape_;

  // winch end: the drum, the rope's length at the start, the drum's config
  std::unique_ptr<WinchDrum> winch_;
  double winch_segment_m_ = 0.0;
  btVector3 winch_centre_{0, 0, 0};   // at the start
  btRigidBody* winch_mount_ = nullptr;   // the chassis a drum is on (pivot far_pivot_), or null

  // branch: initial link frames, the drag applied before the step, the
  // momentum after the last step, and the block-end force it gives
  std::vector<btTransform> initial_X_;
  btVector3 drag_N_{0, 0, 0};
  btVector3 momentum_{0, 0, 0};
  btVector3 block_force_on_link_{0, 0, 0};
  mutable btAlignedObjectArray<btVector3> scratch_w_, scratch_v_;

  // multibody construction (own_mb_), or the tree (mb_ == tree_)
  std::unique_ptr<btMultiBody> own_mb_;
  btMultiBody* mb_ = nullptr;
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
