// The block's ground support as contacts for the allocation, each put in the
// mode the asked-for motion gives it: a point the motion lifts is left out, a
// point it slides is a sliding contact (friction against the slide), the rest
// stick (a linearised friction cone, or frictionless). Positions about the
// pivot, world frame. Pure computation.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tethersim/math/spatial_grasp_map.h"
#include "tethersim/math/support_set.h"

namespace tethersim {

struct MotionIntent {
  Eigen::Vector3d rotation_W = Eigen::Vector3d::Zero();  // the rotation asked, about the pivot [rad]
  Eigen::Vector2d slide_xy = Eigen::Vector2d::Zero();    // the reference point's slide asked [m]
  double yaw_slide_rad = 0.0;                            // the turn about world +z that slides the support [rad]
  Eigen::Vector2d turn_centre_xy = Eigen::Vector2d::Zero();  // the point that turn is about (the reference point)
};

struct GroundContactParams {
  double mu_stick = 0.0;    // usable static friction (0: frictionless)
  double mu_slide = 0.0;    // sliding friction paid for
  int facets = 8;
  double lift_m = 1e-3;     // a point the asked rotation raises by more than this is lifted off
  double slide_m = 1e-9;    // a point the asked motion moves sideways by more than this slides
};

// The mode of each support point under the asked motion, and the contacts.
std::vector<SpatialContact> GroundContacts(const SupportSet& support, const Eigen::Vector3d& p_pivot_W,
                                           const MotionIntent& motion, const GroundContactParams& p);

}  // namespace tethersim
