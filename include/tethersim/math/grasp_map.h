// Planar grasp maps (thesis ch. 3.1): G = [G_C1 ... G_Cn], G_Ci = Ad^T_{g_OCi} B_Ci,
// and the solution of G f = W for the contact forces f. Pure Eigen.
//
// Frames: the plane's axes are (x, y) with y up; angles are counter-clockwise.
// A wrench is (f_x [N], f_y [N], tau [N m]) about the frame's origin.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace tethersim {

enum class ContactModel {
  kTether,        // pulls along the contact's -y: B = (0, -1, 0)^T
  kFrictionless,  // pushes along the contact's +y: B = (0, 1, 0)^T
  kFrictional,    // point contact with friction: B = [e_x e_y]
  kSliding,       // sliding along x with friction mu (signed): B = (-mu, 1, 0)^T
};

struct PlanarContact {
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();   // contact position in the object frame
  double theta_rad;      // rotation of the contact frame in the object frame
  ContactModel model;
  double mu = 0.0;       // kSliding: friction coefficient times the sliding direction (+1 along +x)
};

// The wrench basis B of a contact model (3 x 1 or 3 x 2).
Eigen::MatrixXd WrenchBasis(ContactModel model, double mu = 0.0);
// Ad^T of the contact frame: [[R, 0], [(-p_y, p_x) R, 1]] (thesis eq. 3.1).
Eigen::Matrix3d AdjointTranspose(const Eigen::Vector2d& p_m, double theta_rad);
// G, 3 x (sum of the contacts' basis columns).
Eigen::MatrixXd GraspMap(const std::vector<PlanarContact>& contacts);

// The contact angle of a tether whose pull on the object is along unit u
// (object frame): R(theta) (0, -1) = u.
double TetherContactAngle(const Eigen::Vector2d& u);

enum class ForceStatus {
  kOk,
  kSingular,      // cond(G) above the limit: f is zero and must not be used
  kInfeasible,    // some tether would have to push (negative tension)
};

struct ContactForces {
  Eigen::VectorXd f;        // one entry per basis column
  double condition = 0.0;   // 2-norm condition number of G
  ForceStatus status = ForceStatus::kOk;
  double residual = 0.0;    // |G f - W| (non-zero for over-determined G)
};

// Solves G f = W (W = -F of the thesis, the wrench the contacts must apply):
// exactly for square G, in the least-squares / minimum-norm sense otherwise.
// tether_columns lists the columns that are tethers, checked for f >= 0.
// Never returns NaN.
ContactForces SolveContactForces(const Eigen::MatrixXd& G, const Eigen::Vector3d& W, double max_condition,
                                 const std::vector<int>& tether_columns);

}  // namespace tethersim
