#include "tethersim/math/spatial_grasp_map.h"

#include <Eigen/Geometry>
#include <cmath>

namespace tethersim {

Eigen::Matrix3d ContactFrame(const Eigen::Vector3d& n, const Eigen::Vector3d& t) {
  const Eigen::Vector3d z = n.normalized();
  Eigen::Vector3d x = t - t.dot(z) * z;
  if (x.norm() < 1e-9) {
    const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    x = helper - helper.dot(z) * z;
  }
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

Eigen::MatrixXd SpatialWrenchBasis(const SpatialContact& c) {
  switch (c.model) {
    case SpatialContactModel::kTether:
    case SpatialContactModel::kFrictionless: {
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, 1);
      B(2, 0) = 1.0;
      return B;
    }
    case SpatialContactModel::kFrictional: {
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, 3);
      B.topRows<3>().setIdentity();
      return B;
    }
    case SpatialContactModel::kFrictionCone: {
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, c.facets);
      for (int k = 0; k < c.facets; ++k) {
        const double phi = 2.0 * M_PI * k / c.facets;
        B(0, k) = c.mu * std::cos(phi);
        B(1, k) = c.mu * std::sin(phi);
        B(2, k) = 1.0;
      }
      return B;
    }
    case SpatialContactModel::kSliding: {
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, 1);
      B(0, 0) = -c.mu;
      B(2, 0) = 1.0;
      return B;
    }
  }
  return Eigen::MatrixXd::Zero(6, 1);
}

Eigen::MatrixXd SpatialGraspMap(const std::vector<SpatialContact>& contacts) {
  std::vector<Eigen::MatrixXd> blocks;
  int cols = 0;
  for (const SpatialContact& c : contacts) {
    blocks.push_back(WrenchTransform(ContactFrame(c.n_O, c.t_O), c.p_OC) * SpatialWrenchBasis(c));
    cols += static_cast<int>(blocks.back().cols());
  }
  Eigen::MatrixXd G(6, cols);
  int at = 0;
  for (const Eigen::MatrixXd& b : blocks) {
    G.middleCols(at, b.cols()) = b;
    at += static_cast<int>(b.cols());
  }
  return G;
}

}  // namespace tethersim
