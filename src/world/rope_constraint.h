// A rope between a point of a multibody link and a winch drum: the straight
// distance d from the point to the drum's centre (the drum multibody's base,
// fixed or moving) stays at most the paid-out length l0 + r theta (theta the
// drum's turn in the world since the start, pay-out positive). One unilateral
// row: its tension pulls the point toward the drum, the drum's base toward
// the point, turns the drum toward pay-out, and it never pushes. World frame, SI. Internal to the
// world library.
#pragma once

#include "world/unilateral_row.h"

#include <vector>

namespace tethersim {

class RopeConstraint : public UnilateralRowConstraint {
 public:
  // body/link: the rope's point (pivot, in the link's frame; link -1 the base);
  // drum: a multibody whose base is at the drum's centre and whose link
  // drum_link is the drum's revolute joint.
  RopeConstraint(btMultiBody* body, int link, const btVector3& pivot, btMultiBody* drum, int drum_link,
                 double drum_radius_m, double length_at_zero_m);

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override;
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

  // The rope's point in the world and the straight distance to the drum.
  btVector3 PointWorld() const;
  btVector3 DrumCentre() const;
  double Distance_m() const { return (PointWorld() - DrumCentre()).length(); }
  // The paid-out length l0 + r theta, theta the drum's turn: its joint angle,
  // plus on a moving base the base's twist about the axis since the start.
  double PaidOut_m() const;
  // The tension of the last step [N] (the row's impulse over the step).
  double Tension_N(double dt_s) const { return const_cast<RopeConstraint*>(this)->getAppliedImpulse(0) / dt_s; }

 private:
  int IslandOf(btMultiBody* mb, int link) const;
  double BaseTwist_rad() const;

  btVector3 pivot_;
  int drum_link_;
  double radius_;
  double length_at_zero_;
  btQuaternion base_at_start_;   // the drum base's world-to-base rotation at the start
  std::vector<btScalar> jac_drum_;   // the drum joint's part: r at its dof
  std::vector<btScalar> jac_base_;   // a moving base's: u at the centre, plus jac_drum_
};

}  // namespace tethersim
