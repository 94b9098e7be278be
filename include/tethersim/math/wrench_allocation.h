// Tension allocation by a linear programme (COIN-OR CLP, or GLPK): the tether tensions,
// each within its own [min, max], and the ground-contact forces (non-negative
// magnitudes of friction-cone generators, sliding or frictionless contacts)
// that together apply a desired wrench, with the least total tension and, if
// asked, tensions close to the last ones. When no such forces exist it returns
// the closest wrench they can apply (weighted L1), the residual and a status.
// Forces in N, moments in N m, all about one reference point in one frame.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tethersim/math/linear_programme.h"
#include "tethersim/math/spatial_force.h"

namespace tethersim {

struct AllocationProblem {
  Eigen::MatrixXd tethers;      // 6 x n: the wrench of each tether per N of tension
  Eigen::VectorXd min_N;        // n: lower bounds
  Eigen::VectorXd max_N;        // n: upper bounds (raised to min_N if below it)
  Eigen::MatrixXd contacts;     // 6 x m: the wrench of each contact generator per unit (each >= 0); may be empty
  Wrench wrench = Wrench::Zero();  // what tethers and contacts together must apply
  Eigen::VectorXd previous_N;   // n, or empty: the last tensions, for smoothing
  double smooth_weight = 0.0;   // objective weight of sum |t - previous| against sum t (>= 0)
  // Objective weight of each axis of the wrench residual per N (forces) or N m
  // (moments), against 1 per N of tension: large, so that the residual is
  // minimised first.
  Wrench residual_weight = (Wrench() << 1e3, 1e3, 1e3, 1e4, 1e4, 1e4).finished();
  double residual_tolerance = 1e-7;   // above this on any axis: kInfeasible
  LpSolver solver = LpSolver::kClp;   // as control.lp_solver's default
};

enum class AllocationStatus {
  kOk = 0,          // the wrench is met within the tolerance
  kInfeasible = 1,  // not possible within the bounds and cones: the closest wrench is returned
  kFailed = 2,      // the solver failed (bad input: non-finite numbers, no tethers); tension_N = min_N
};

struct WrenchAllocation {
  AllocationStatus status = AllocationStatus::kFailed;
  Eigen::VectorXd tension_N;       // n
  Eigen::VectorXd contact;         // m: generator magnitudes
  Wrench achieved = Wrench::Zero();  // tethers * tension + contacts * contact
  Wrench residual = Wrench::Zero();  // wrench - achieved
  double force_residual_N = 0.0;     // |residual force|
  double moment_residual_N_m = 0.0;  // |residual moment|
  std::vector<int> at_max;           // tethers whose tension sits at its upper bound
};

WrenchAllocation AllocateWrench(const AllocationProblem& p);

const char* ToString(AllocationStatus s);

// The largest s such that tensions within their bounds and contact forces
// apply p.wrench + s * direction (smoothing is not used; p's residual weights
// price the round-off slack, and a residual above p.residual_tolerance means
// the other axes cannot be balanced). A cable robot's wrench-feasibility along one direction: s > 0 means
// the tethers can push the object that way beyond what holds it.
struct WrenchMargin {
  bool solved = false;         // false: no tensions balance the other axes at all (s is then -infinity)
  double s = 0.0;              // in the direction's units per unit of direction
  Eigen::VectorXd tension_N;   // at the optimum
  std::vector<int> at_max;     // tethers at their upper bound there
};
WrenchMargin MaxWrenchAlong(const AllocationProblem& p, const Wrench& direction);

}  // namespace tethersim
