// Spatial forces (wrenches) as 6-vectors F = (f_x, f_y, f_z, tau_x, tau_y, tau_z)
// [N, N m]: the force and the moment about a named point, both expressed in one
// frame. Pure Eigen.
#pragma once

#include <Eigen/Core>

namespace tethersim {

using Wrench = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Ad^T of g_OC (thesis eq. 3.1, in SE(3)): takes a wrench expressed in frame C
// about C's origin to frame O about O's origin, F_O = [[R, 0], [p^ R, R]] F_C,
// where R = R_OC and p = p_OC (C's origin in O).
Matrix6d WrenchTransform(const Eigen::Matrix3d& R_OC, const Eigen::Vector3d& p_OC);

// The same wrench about another point: F about P to F about Q, with p_QP the
// vector from Q to P (tau_Q = tau_P + p_QP x f).
Wrench ShiftWrench(const Wrench& F_P, const Eigen::Vector3d& p_QP);

// The wrench of a force f applied at p, about the origin: (f, p x f).
Wrench ForceAt(const Eigen::Vector3d& f, const Eigen::Vector3d& p);

}  // namespace tethersim
