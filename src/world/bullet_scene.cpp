#include "world/bullet_scene.h"

#include <BulletDynamics/ConstraintSolver/btNNCGConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>
#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>
#include <BulletDynamics/MLCPSolvers/btLemkeSolver.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolver.h>
#include <BulletDynamics/MLCPSolvers/btSolveProjectedGaussSeidel.h>

#include <cmath>

#include "tethersim/scenario/initial_pose.h"
#include "world/bullet_util.h"
#include "world/multibody_solver.h"
#include "world/object_shape.h"

namespace tethersim {
namespace {

std::unique_ptr<btMLCPSolverInterface> MakeMlcp(SolverType t) {
  switch (t) {
    case SolverType::kDantzig: return std::make_unique<btDantzigSolver>();
    case SolverType::kLemke: return std::make_unique<btLemkeSolver>();
    case SolverType::kPgs: return std::make_unique<btSolveProjectedGaussSeidel>();
    default: return nullptr;
  }
}

// The collision pools' initial size (see BulletScene's constructor).
constexpr int kManifoldPoolSize = 256;

bool Finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace

BulletScene::BulletScene(const Scenario& s) : scenario(s), dt_s(s.solver.time_step_s), rng_(s.seed) {
  // Bullet's pools start with 4096 manifolds and collision algorithms, zeroed
  // at construction (about 13 ms, a quarter of a short run); a scene of a
  // block, its tethers and a few robots needs far fewer, and the pools hand
  // out heap memory past their size.
  btDefaultCollisionConstructionInfo pools;
  pools.m_defaultMaxPersistentManifoldPoolSize = kManifoldPoolSize;
  pools.m_defaultMaxCollisionAlgorithmPoolSize = kManifoldPoolSize;
  config_ = std::make_unique<btDefaultCollisionConfiguration>(pools);
  dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  mlcp_ = MakeMlcp(s.solver.type);
  if (s.tether.construction != TetherConstruction::kRigidChain) {
    btMultiBodyConstraintSolver* solver = nullptr;
    if (mlcp_) {
      solver = new btMultiBodyMLCPConstraintSolver(mlcp_.get());
    } else {
      mb_solver_ = new MultiBodySolver(
          {s.solver.isotropic_friction, s.solver.complete_warmstarting, s.solver.joint_warmstarting_factor,
           s.solver.force_tolerance_N, s.solver.direct_pins});
      solver = mb_solver_;
    }
    solver_.reset(solver);
    auto* w = new btMultiBodyDynamicsWorld(dispatcher_.get(), broadphase_.get(), solver, config_.get());
    world_.reset(w);
    mb_world_ = w;
  } else {
    if (mlcp_) {
      solver_ = std::make_unique<btMLCPSolver>(mlcp_.get());
    } else if (s.solver.type == SolverType::kNncg) {
      solver_ = std::make_unique<btNNCGConstraintSolver>();
    } else {
      solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
    }
    world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                       config_.get());
  }
  world_->setGravity(btVector3(0, 0, -s.gravity_m_s2));
  btContactSolverInfo& info = world_->getSolverInfo();
  info.m_numIterations = s.solver.iterations;
  info.m_leastSquaresResidualThreshold = s.solver.residual_threshold;
  // Bullet's multibody constraints (the tethers' end pins) read the world's
  // joint error reduction; typed joints (rigid_chain, the robots' hinges) have
  // their own. pin_erp is for the warm-started iterative solver; the MLCP
  // solvers start from zero and keep solver.erp.
  info.m_erp = mb_world_ && !mlcp_ ? s.solver.pin_erp : s.solver.erp;
  info.m_erp2 = s.solver.contact_erp;
  info.m_splitImpulse = s.solver.split_impulse ? 1 : 0;
  info.m_splitImpulsePenetrationThreshold = 0.0;   // split every penetration, not only deep ones
  info.m_globalCfm = 0.0;
  info.m_timeStep = dt_s;
  info.m_warmstartingFactor = s.solver.warmstarting_factor;
  info.m_articulatedWarmstartingFactor = s.solver.warmstarting_factor;
  // Only for the iterative multibody solver, which also warm-starts the pins'
  // rigid sides; elsewhere Bullet's flag alone would warm-start one side.
  if (s.solver.articulated_warmstarting && mb_solver_) info.m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;

  if (s.ground_enabled) {
    // A thick box, so that box-box contact gives the block a full manifold.
    ground_shape_ = std::make_unique<btBoxShape>(btVector3(500, 500, 1));
    ground_shape_->setMargin(0.001);
    btRigidBody::btRigidBodyConstructionInfo gi(0.0, nullptr, ground_shape_.get());
    gi.m_startWorldTransform.setOrigin(btVector3(0, 0, -1));
    gi.m_friction = 1.0;   // every pair's mu is the other body's coefficient
    gi.m_restitution = 0.0;
    ground_ = std::make_unique<btRigidBody>(gi);
    world_->addRigidBody(ground_.get(), kGroundGroup, kBlockGroup | kRobotGroup | kTetherGroup);
  }

  ObjectShapeBt shape = MakeObjectShape(s.block);
  block_shape_ = std::move(shape.shape);
  block_parts_ = std::move(shape.children);
  X_BP_ = shape.X_BP;
  const btVector3 inertia = shape.inertia_P;
  // Hull against box: Bullet clips polyhedra (a full manifold) only when both have their features.
  if (shape.polyhedral && ground_shape_) static_cast<btBoxShape*>(ground_shape_.get())->initializePolyhedralFeatures();
  block_damping_1_s_ = s.block.damping_1_s;
  if (s.block.body == BlockBody::kMultibody) {
    // The robots first: the tethers' far pins need their chassis.
    AddRobots(s);
    BuildBlockMultibody(s, inertia);
  } else {
    block_state_ = std::make_unique<btDefaultMotionState>(ToBt(InitialBlockPose(s)) * X_BP_);
    btRigidBody::btRigidBodyConstructionInfo bi(s.block.mass_kg, block_state_.get(), block_shape_.get(), inertia);
    bi.m_friction = s.block.ground_mu;
    bi.m_restitution = 0.0;
    block_ = std::make_unique<btRigidBody>(bi);
    block_->setActivationState(DISABLE_DEACTIVATION);
    // Bullet scales velocities by (1 - d)^dt each step: d = 1 - exp(-rate).
    const double d = 1.0 - std::exp(-s.block.damping_1_s);
    block_->setDamping(d, d);
    world_->addRigidBody(block_.get(), kBlockGroup, kGroundGroup | kRobotGroup);
    AddRobots(s);
  }
  for (int i = 0; !block_mb_ && i < static_cast<int>(s.tethers.size()); ++i) {
    btVector3 pivot;
    btRigidBody* far = FarBody(s, i, &pivot);
    tethers.push_back(std::make_unique<TetherChain>(world_.get(), mb_world_, s, i, block_.get(), far, pivot));
  }
  // Geometry read-outs before the first step; the forces are zero until then.
  readings.resize(tethers.size());
  for (std::size_t i = 0; i < tethers.size(); ++i) {
    tethers[i]->Read(dt_s, 0.0, rng_, &readings[i]);
    readings[i].block_end_N = readings[i].far_end_N = readings[i].tension_N = 0.0;
    readings[i].f_block_N.setZero();
  }
}

void BulletScene::AddRobots(const Scenario& s) {
  for (int i = 0; i < static_cast<int>(s.robots.size()); ++i)
    robots.push_back(std::make_unique<RobotBody>(world_.get(), s, i));
}

btRigidBody* BulletScene::FarBody(const Scenario& s, int i, btVector3* pivot) {
  const TetherEnd& e = s.tethers[static_cast<std::size_t>(i)].end;
  pivot->setZero();
  if (e.robot_index < 0) return nullptr;
  RobotBody& r = *robots[static_cast<std::size_t>(e.robot_index)];
  *pivot = r.hitch_local();
  return r.chassis();
}

void BulletScene::BuildBlockMultibody(const Scenario& s, const btVector3& inertia) {
  // In the tree construction, tethers without a spring are branches: count their links first.
  int links = 0;
  if (s.tether.construction == TetherConstruction::kTree && !s.tether.spring.enabled)
    links = s.tether.links * static_cast<int>(s.tethers.size());
  block_mb_ = std::make_unique<btMultiBody>(links, s.block.mass_kg, inertia, false, false);
  const btTransform X = ToBt(InitialBlockPose(s)) * X_BP_;
  block_mb_->setBasePos(X.getOrigin());
  block_mb_->setWorldToBaseRot(X.getRotation().inverse());
  int first = 0;
  for (int i = 0; i < static_cast<int>(s.tethers.size()); ++i) {
    btVector3 pivot;
    btRigidBody* far = FarBody(s, i, &pivot);
    tethers.push_back(
        std::make_unique<TetherChain>(world_.get(), mb_world_, s, i, nullptr, far, pivot, block_mb_.get(), first));
    if (tethers.back()->is_branch()) first += tethers.back()->num_links();
  }
  block_mb_->finalizeMultiDof();
  // Drag is applied as explicit forces (block: Step; links: TetherChain::PreStep).
  block_mb_->setLinearDamping(0.0);
  block_mb_->setAngularDamping(0.0);
  block_mb_->setHasSelfCollision(false);
  block_mb_->setUseGyroTerm(true);
  block_mb_->setMaxCoordinateVelocity(1e3);
  mb_world_->addMultiBody(block_mb_.get());
  block_collider_ = std::make_unique<btMultiBodyLinkCollider>(block_mb_.get(), -1);
  block_collider_->setCollisionShape(block_shape_.get());
  block_collider_->setFriction(s.block.ground_mu);
  block_collider_->setRestitution(0.0);
  block_collider_->setWorldTransform(X);
  mb_world_->addCollisionObject(block_collider_.get(), kBlockGroup, kGroundGroup | kRobotGroup);
  block_mb_->setBaseCollider(block_collider_.get());
  for (auto& t : tethers)
    if (t->is_branch()) t->AttachBranch();
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  block_mb_->forwardKinematics(scratch_q, scratch_v);
  block_mb_->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
}

btTransform BulletScene::BlockTransform() const {
  return block_mb_ ? block_mb_->getBaseWorldTransform() : block_->getCenterOfMassTransform();
}
btVector3 BulletScene::BlockVelocity() const { return block_mb_ ? block_mb_->getBaseVel() : block_->getLinearVelocity(); }
btVector3 BulletScene::BlockOmega() const { return block_mb_ ? block_mb_->getBaseOmega() : block_->getAngularVelocity(); }
const btCollisionObject* BulletScene::block_object() const {
  return block_mb_ ? static_cast<const btCollisionObject*>(block_collider_.get()) : block_.get();
}

BulletScene::~BulletScene() {
  tethers.clear();
  robots.clear();
  if (block_mb_) {
    mb_world_->removeCollisionObject(block_collider_.get());
    mb_world_->removeMultiBody(block_mb_.get());
  }
  if (block_) world_->removeRigidBody(block_.get());
  if (ground_) world_->removeRigidBody(ground_.get());
  world_.reset();
  solver_.reset();
}

void BulletScene::Step() {
  for (auto& r : robots) r->PreStep(dt_s);
  for (auto& t : tethers) t->PreStep(t_s, dt_s);
  if (block_mb_ && block_damping_1_s_ > 0) {
    const btMatrix3x3 R = BlockTransform().getBasis();
    const btVector3 I = block_mb_->getBaseInertia();
    block_mb_->addBaseForce(-block_damping_1_s_ * block_mb_->getBaseMass() * BlockVelocity());
    block_mb_->addBaseTorque(R * (-block_damping_1_s_ * I * (R.transpose() * BlockOmega())));
  }
  world_->stepSimulation(dt_s, 0, dt_s);
  if (mb_solver_) solver_iterations = mb_solver_->TakeIterations();
  ++steps;
  t_s = steps * dt_s;
  for (auto& t : tethers) t->PostStep(dt_s);
  for (std::size_t i = 0; i < tethers.size(); ++i)
    tethers[i]->Read(dt_s, scenario.sensor.noise_std_N, rng_, &readings[i]);
  if (!fault) fault = Check();
}

BlockState BulletScene::Block() const {
  BlockState b;
  const btTransform X = BlockTransform() * X_BP_.inverse();
  b.p_WB_m = ToEigen(X.getOrigin());
  b.R_WB = ToEigen(X.getRotation());
  const btVector3 x_axis = X.getBasis().getColumn(0);
  b.angle_rad = std::atan2(-x_axis.z(), x_axis.x());
  btScalar yaw, pitch, roll;
  X.getBasis().getEulerYPR(yaw, pitch, roll);
  b.roll_rad = roll;
  b.pitch_rad = pitch;
  b.yaw_rad = yaw;
  b.v_WB_m_s = ToEigen(BlockVelocity());
  b.w_WB_rad_s = ToEigen(BlockOmega());
  return b;
}

std::vector<GroundContact> BulletScene::BlockGroundContacts() const {
  std::vector<GroundContact> out;
  if (!ground_) return out;
  const int n = dispatcher_->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher_->getManifoldByIndexInternal(i);
    const bool block_is_a = m->getBody0() == block_object() && m->getBody1() == ground_.get();
    const bool block_is_b = m->getBody1() == block_object() && m->getBody0() == ground_.get();
    if (!block_is_a && !block_is_b) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& pt = m->getContactPoint(k);
      // Bullet's normal points from B to A: into A.
      const btVector3 n_into_block = block_is_a ? pt.m_normalWorldOnB : -pt.m_normalWorldOnB;
      const btVector3 p = block_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
      out.push_back({ToEigen(p), ToEigen(n_into_block), pt.getAppliedImpulse() / dt_s, -pt.getDistance()});
    }
  }
  return out;
}

std::optional<Fault> BulletScene::Check() const {
  const LimitsConfig& lim = scenario.limits;
  const btVector3 p = BlockTransform().getOrigin();
  const btVector3 v = BlockVelocity();
  if (!Finite(p)) return Fault{t_s, "block", "position", std::nan("")};
  if (!Finite(v) || !Finite(BlockOmega())) return Fault{t_s, "block", "velocity", std::nan("")};
  if (v.length() > lim.max_speed_m_s) return Fault{t_s, "block", "speed_m_s", v.length()};
  if (p.length() > lim.max_distance_m) return Fault{t_s, "block", "distance_m", p.length()};
  for (const auto& r : robots)
    if (auto f = r->Check(t_s, lim.max_speed_m_s, lim.max_distance_m)) return f;
  for (std::size_t i = 0; i < tethers.size(); ++i) {
    if (auto f = tethers[i]->Check(t_s, lim.max_speed_m_s, lim.max_distance_m)) return f;
    const double st = readings[i].stretch;
    if (!std::isfinite(st) || st > lim.max_stretch) return Fault{t_s, tethers[i]->name(), "stretch", st};
    if (!std::isfinite(readings[i].tension_N)) return Fault{t_s, tethers[i]->name(), "tension_N", readings[i].tension_N};
  }
  return std::nullopt;
}

}  // namespace tethersim
