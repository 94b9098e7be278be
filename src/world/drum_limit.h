// Bounds on a winch drum's angle (pay-out positive, rad): the end stop below
// and the ratchet's pawl above, as UnilateralRowConstraint rows (Bullet's
// btMultiBodyJointLimitConstraint puts its position error into the
// split-impulse term, which multibody rows never apply, so a loaded limit
// drifted). Internal to the world library.
#pragma once

#include "world/unilateral_row.h"

#include <vector>

namespace tethersim {

class DrumLimit : public UnilateralRowConstraint {
 public:
  // No bound on a side: +-infinity.
  DrumLimit(btMultiBody* drum, int link, double lower_rad, double upper_rad);

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

  void SetUpper(double upper_rad) { upper_ = upper_rad; }

 private:
  double lower_, upper_;
  std::vector<btScalar> jac_up_, jac_down_, zero_;
};

}  // namespace tethersim
