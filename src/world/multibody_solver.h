// Bullet's multibody constraint solver with its corrections and additions,
// each a scenario key (docs/tether-construction.md): isotropic friction,
// complete warm starting, the early exit and the pins' direct solve. Internal
// to the world library.
//
// Isotropic friction (solver.isotropic_friction). Bullet solves a multibody
// contact's two friction rows (along world-fixed tangents) as a pair and
// projects the pair onto the friction cone, but each row takes its own step,
// the inverse of its own effective mass. Where a contact's effective masses
// along the two tangents differ (a corner of a body turned on the ground), the
// fixed point of that iteration is a friction force that does not oppose the
// slip: the body slides off the pull and turns toward the world's axes
// (docs/control.md, "ground friction"). With one step for both rows (the
// smaller, so each row still converges) the fixed point is Coulomb's.
//
// Complete warm starting (solver.complete_warmstarting). An iterative solver
// under a steady load leaks, each step, the part of each row's impulse it has
// not rebuilt within its iterations: held bodies creep. Bullet 3.24 starts
// contact normals (and, with solver.articulated_warmstarting, multibody pins)
// from the last step's impulse but every friction row and every joint row
// (the robots' wheel hinges) from zero. This starts those from the last
// step's impulse as well: a friction row from the last friction impulse
// projected onto its new direction (clamped to the cone of its warm-started
// normal), at solver.warmstarting_factor; a joint row from its own last
// impulse, at solver.joint_warmstarting_factor. A robot's four wheel hinges
// and contacts are redundant: a share below one lets the internal stress
// among them, which the rows do not determine, die away instead of persisting,
// but leaks what it drops; with the pins solved directly the default is 1.
//
// Early exit (solver.force_tolerance_N). Bullet's own residual is a sum of
// squared velocity changes, which the tethers' light links keep large after
// the impulses have settled; this ends a step's iterations once no row's
// impulse changed, in the last iteration, by more than the tolerance times the
// time step (a force, N; N m for angular rows: joints, torsional friction).
// Bullet's split-impulse passes for rigid contacts keep their own count.
//
// Direct pins (solver.direct_pins). Each pin row touches every degree of
// freedom of its chain, and one by one the iterations pass the chain's load
// from pin to pin slowly: what a step leaves undone is the tether's stretch.
// This solves the pins' rows (btMultiBodyPoint2Point, btMultiBodyFixedConstraint)
// together, exactly, once per iteration, against the other rows' current
// impulses: their coupling matrix (the response of each row's velocity to a
// unit impulse on each, J M^-1 J^T over the bodies they share) is built and
// factored (LDL^T) once per step; the contacts and joints iterate as before.
//
// Always, with articulated warm starting: Bullet applies a multibody pin's
// warm-start impulse to the multibody side only, not to a rigid body at its
// other end (a robot's chassis), which creates momentum and tears the tether;
// this applies it to the rigid body too.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include "world/direct_row_solve.h"

#include <unordered_map>
#include <utility>
#include <vector>

class btManifoldPoint;
class btTypedConstraint;

namespace tethersim {

// The world sets every field from the scenario's solver keys (config/solver.yaml).
struct MultiBodySolverOptions {
  bool isotropic_friction;
  bool complete_warmstarting;
  double joint_warmstarting_factor;
  // A solve ends once no row's impulse changed in an iteration by more than
  // this x the time step (N; N m for angular rows); 0: all iterations.
  double force_tolerance_N;
  bool direct_pins;
};

class MultiBodySolver : public btMultiBodyConstraintSolver {
 public:
  explicit MultiBodySolver(const MultiBodySolverOptions& options) : options_(options) {}

  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                        int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debug_draw) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int num_bodies,
                                         const btContactSolverInfo& info) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds, btTypedConstraint** constraints,
                                int num_constraints, const btContactSolverInfo& info,
                                btIDebugDraw* debug_draw) override;

  // The most iterations any solve (Bullet solves batches of simulation
  // islands apart) ran since the last call, which starts the count again.
  int TakeIterations() { return std::exchange(iterations_, 0); }

 private:
  using FrictionImpulses = std::unordered_map<const btManifoldPoint*, btVector3>;

  void RecordJointImpulses();
  // A rigid contact's friction impulses are solved along its slip, but the next
  // collision pass gives a re-detected point a fixed basis about its normal
  // (btPlaneSpace1) and keeps the impulses: re-express them in that basis.
  static void KeepFrictionImpulseInFixedBasis(btManifoldPoint& cp);
  // World-frame friction impulse of each contact point at the end of the last step.
  static FrictionImpulses LastFrictionImpulses(btPersistentManifold** manifolds, int num_manifolds);
  void EqualiseFrictionSteps(const btContactSolverInfo& info);
  void WarmStartRigidSideOfMultiBodyRows();
  void WarmStartFriction(const FrictionImpulses& last, const btContactSolverInfo& info);
  // One pool of normal rows and their friction rows (rigid or multibody).
  template <typename Rows>
  void WarmStartContactFriction(const Rows& normals, Rows& frictions, const FrictionImpulses& last, btScalar factor,
                                int directions);
  void WarmStartJoints();
  // Side 0 (body A) or 1 (body B) of a multibody row, over the solver's
  // arrays as they are during this solve.
  DirectRowSolve::Side RowSide(const btMultiBodySolverConstraint& row, int side);
  void ApplyRowImpulse(const btMultiBodySolverConstraint& row, btScalar impulse);
  void ApplyRowImpulse(btSolverConstraint& row, btScalar impulse);

  // Collects the pins' rows, factors their coupling and takes them out of
  // Bullet's pass; leaves them to Bullet if there are none or the coupling is
  // singular.
  void SetUpDirectRows();
  // The rows back into Bullet's pool for its write-back.
  void RestoreDirectRows();

  // Stores every row's impulse, pool after pool, in impulses_; with
  // `compare`, returns the largest change from what impulses_ held (N s).
  btScalar UpdateImpulses(bool compare);

  MultiBodySolverOptions options_;
  std::vector<btScalar> impulses_;
  DirectRowSolve direct_;
  // The multibody pool's size with the direct rows (moved to its end, out of
  // its size during the iterations), and scratch for the move.
  int direct_pool_size_ = 0;
  std::vector<btMultiBodySolverConstraint> rest_rows_, pin_rows_;
  int iterations_ = 0;
  // Each joint's row impulses at the end of the last step it was solved in.
  std::unordered_map<const btTypedConstraint*, std::vector<btScalar>> joint_impulses_;
};

}  // namespace tethersim
