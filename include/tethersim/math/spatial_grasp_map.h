// Spatial grasp maps (thesis eq. 3.1-3.3 in SE(3)): G = [G_C1 ... G_Ck],
// G_Ci = Ad^T_{g_OCi} B_Ci, 6 x (sum of the contacts' basis columns), mapping
// contact force magnitudes to the wrench on the object about O's origin in O.
// Pure Eigen. The planar maps of grasp_map.h are its x-z slice: rows
// (f_x, f_z, -tau_y) with the plane's (x, y) = world (x, z).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tethersim/math/spatial_force.h"

namespace tethersim {

enum class SpatialContactModel {
  kTether,        // a unilateral pull along n: B = e_fz
  kFrictionless,  // a unilateral push along the normal n: B = e_fz
  kFrictional,    // point contact with friction, the thesis's B = [e_fx e_fy e_fz]; the cone |f_t| <= mu f_n is the caller's
  kFrictionCone,  // point contact with friction, the cone linearised: `facets` generators n + mu (cos phi t + sin phi b)
  kSliding,       // sliding along t with friction mu: B = (-mu, 0, 1) (friction opposes the slide)
};

struct SpatialContact {
  SpatialContactModel model = SpatialContactModel::kTether;
  Eigen::Vector3d p_OC = Eigen::Vector3d::Zero();  // contact point in O [m]
  Eigen::Vector3d n_O = Eigen::Vector3d::UnitZ();  // unit: a tether's pull on the object, else the normal into it
  Eigen::Vector3d t_O = Eigen::Vector3d::UnitX();  // first tangent (projected off n); kSliding: the slide direction
  double mu = 0.0;                                 // kFrictionCone, kSliding
  int facets = 4;                                  // kFrictionCone: generators of the pyramid (>= 3)
};

// R_OC of the contact frame: z along n, x along t projected off n (any
// perpendicular when t is parallel to n), y = z x x.
Eigen::Matrix3d ContactFrame(const Eigen::Vector3d& n, const Eigen::Vector3d& t);
// The wrench basis B of a contact in its own frame, 6 x columns.
Eigen::MatrixXd SpatialWrenchBasis(const SpatialContact& c);
// G for the contacts, 6 x (sum of their basis columns).
Eigen::MatrixXd SpatialGraspMap(const std::vector<SpatialContact>& contacts);

}  // namespace tethersim
