#include "tethersim/math/grasp_map.h"

#include <Eigen/SVD>
#include <cmath>
#include <limits>

namespace tethersim {

Eigen::MatrixXd WrenchBasis(ContactModel model, double mu) {
  switch (model) {
    case ContactModel::kTether: return (Eigen::MatrixXd(3, 1) << 0, -1, 0).finished();
    case ContactModel::kFrictionless: return (Eigen::MatrixXd(3, 1) << 0, 1, 0).finished();
    case ContactModel::kFrictional: return (Eigen::MatrixXd(3, 2) << 1, 0, 0, 1, 0, 0).finished();
    case ContactModel::kSliding: return (Eigen::MatrixXd(3, 1) << -mu, 1, 0).finished();
  }
  return Eigen::MatrixXd::Zero(3, 1);
}

Eigen::Matrix3d AdjointTranspose(const Eigen::Vector2d& p_m, double theta_rad) {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  A.topLeftCorner<2, 2>() = R;
  A.bottomLeftCorner<1, 2>() = Eigen::RowVector2d(-p_m.y(), p_m.x()) * R;
  A(2, 2) = 1.0;
  return A;
}

Eigen::MatrixXd GraspMap(const std::vector<PlanarContact>& contacts) {
  int cols = 0;
  for (const auto& c : contacts) cols += static_cast<int>(WrenchBasis(c.model, c.mu).cols());
  Eigen::MatrixXd G(3, cols);
  int at = 0;
  for (const auto& c : contacts) {
    const Eigen::MatrixXd B = WrenchBasis(c.model, c.mu);
    G.middleCols(at, B.cols()) = AdjointTranspose(c.p_m, c.theta_rad) * B;
    at += static_cast<int>(B.cols());
  }
  return G;
}

double TetherContactAngle(const Eigen::Vector2d& u) { return std::atan2(u.x(), -u.y()); }

ContactForces SolveContactForces(const Eigen::MatrixXd& G, const Eigen::Vector3d& W, double max_condition,
                                 const std::vector<int>& tether_columns) {
  ContactForces out;
  out.f = Eigen::VectorXd::Zero(G.cols());
  if (G.cols() == 0 || !G.allFinite() || !W.allFinite()) {
    out.status = ForceStatus::kSingular;
    out.condition = std::numeric_limits<double>::infinity();
    return out;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(G, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  const double smax = sv(0), smin = sv(sv.size() - 1);
  out.condition = smin > 0 ? smax / smin : std::numeric_limits<double>::infinity();
  if (!(smax > 0) || !(out.condition <= max_condition)) {
    out.status = ForceStatus::kSingular;
    return out;
  }
  out.f = svd.solve(W);
  out.residual = (G * out.f - W).norm();
  for (int c : tether_columns)
    if (out.f(c) < 0) out.status = ForceStatus::kInfeasible;
  return out;
}

}  // namespace tethersim
