#include "tethersim/math/spatial_force.h"

#include <Eigen/Geometry>

namespace tethersim {
namespace {

Eigen::Matrix3d Hat(const Eigen::Vector3d& p) {
  Eigen::Matrix3d S;
  S << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return S;
}

}  // namespace

Matrix6d WrenchTransform(const Eigen::Matrix3d& R_OC, const Eigen::Vector3d& p_OC) {
  Matrix6d A = Matrix6d::Zero();
  A.topLeftCorner<3, 3>() = R_OC;
  A.bottomLeftCorner<3, 3>() = Hat(p_OC) * R_OC;
  A.bottomRightCorner<3, 3>() = R_OC;
  return A;
}

Wrench ShiftWrench(const Wrench& F_P, const Eigen::Vector3d& p_QP) {
  Wrench F_Q = F_P;
  F_Q.tail<3>() += p_QP.cross(F_P.head<3>());
  return F_Q;
}

Wrench ForceAt(const Eigen::Vector3d& f, const Eigen::Vector3d& p) {
  Wrench F;
  F << f, p.cross(f);
  return F;
}

}  // namespace tethersim
