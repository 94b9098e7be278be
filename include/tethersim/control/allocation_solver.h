// The scenario's choice of simplex code (control.lp_solver) as the math
// layer's LpSolver.
#pragma once

#include "tethersim/math/linear_programme.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim {

inline LpSolver ToLpSolver(LpSolverType t) { return t == LpSolverType::kGlpk ? LpSolver::kGlpk : LpSolver::kClp; }

}  // namespace tethersim
