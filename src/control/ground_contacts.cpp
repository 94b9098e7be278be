#include "tethersim/control/ground_contacts.h"

#include <Eigen/Geometry>

namespace tethersim {

std::vector<SpatialContact> GroundContacts(const SupportSet& support, const Eigen::Vector3d& p_pivot_W,
                                           const MotionIntent& motion, const GroundContactParams& p) {
  std::vector<SpatialContact> out;
  for (const Eigen::Vector3d& c : support.p_W) {
    const Eigen::Vector3d d = c - p_pivot_W;
    if (motion.rotation_W.cross(d).z() > p.lift_m) continue;
    const Eigen::Vector2d arm = c.head<2>() - motion.turn_centre_xy;
    const Eigen::Vector2d move = motion.slide_xy + motion.yaw_slide_rad * Eigen::Vector2d(-arm.y(), arm.x());
    SpatialContact k;
    k.p_OC = d;
    k.n_O = Eigen::Vector3d::UnitZ();
    if (move.norm() > p.slide_m && p.mu_slide > 0) {
      k.model = SpatialContactModel::kSliding;
      k.t_O = Eigen::Vector3d(move.x(), move.y(), 0.0).normalized();
      k.mu = p.mu_slide;
    } else if (p.mu_stick > 0) {
      k.model = SpatialContactModel::kFrictionCone;
      k.t_O = Eigen::Vector3d::UnitX();
      k.mu = p.mu_stick;
      k.facets = p.facets;
    } else {
      k.model = SpatialContactModel::kFrictionless;
    }
    out.push_back(k);
  }
  return out;
}

}  // namespace tethersim
