// A multibody constraint made of unilateral rows that each keep a gap >= 0
// (a rope's slack, a drum's distance to its bound): the base of RopeConstraint
// and DrumLimit. A row with the gap open acts only if the bodies would close
// it within the step; a row past its bound corrects the error at erp, in the
// velocity target (multibody rows never apply Bullet's split impulse).
// Internal to the world library.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace tethersim {

class UnilateralRowConstraint : public btMultiBodyConstraint {
 public:
  using btMultiBodyConstraint::btMultiBodyConstraint;
  void debugDraw(btIDebugDraw*) override {}

 protected:
  // One row: jac_a/jac_b the Jacobians on body A and B (null: A's from the
  // point p_a and the direction n_a, as Bullet's point constraints), the
  // impulse in [0, max applied impulse], recorded as row `index`.
  void AddRow(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data, const btContactSolverInfo& info,
              int index, btScalar* jac_a, btScalar* jac_b, const btVector3& n_a, const btVector3& p_a,
              const btVector3& p_b, double gap);
};

}  // namespace tethersim
