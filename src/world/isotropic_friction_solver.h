// Bullet's multibody constraint solver with one step size for both friction
// rows of a contact. Internal to the world library.
//
// Bullet solves a multibody contact's two friction rows (along world-fixed
// tangents) as a pair and projects the pair onto the friction cone, but each
// row takes its own step, the inverse of its own effective mass. Where a
// contact's effective masses along the two tangents differ (a corner of a
// body turned on the ground, a tether link lying across a tangent), the
// fixed point of that iteration is a friction force that does not oppose the
// slip: the body slides off the pull and turns toward the world's axes
// (docs/control.md, "ground friction"). With one step for both rows (the
// smaller, so each row still converges) the fixed point is Coulomb's: at the
// cone's edge the force opposes the slip velocity.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

namespace tethersim {

class IsotropicFrictionSolver : public btMultiBodyConstraintSolver {
 public:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                                        int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info, btIDebugDraw* debug_draw) override;
};

}  // namespace tethersim
