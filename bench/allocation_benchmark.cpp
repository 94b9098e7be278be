// Solve time of the LP tension allocation per control step (Google
// Benchmark): n tethers spread around a box tipped on its -x edge, the two
// edge contacts sticking (8-facet cones) and the four base corners when flat,
// at 2, 4, 8 and 16 tethers; the wrench tips and slides it; each with COIN-OR
// CLP and with GLPK (the third argument: 0 CLP, 1 GLPK).
#include <benchmark/benchmark.h>

#include <cmath>

#include "tethersim/math/spatial_grasp_map.h"
#include "tethersim/math/wrench_allocation.h"

namespace tethersim {
namespace {

AllocationProblem Problem(int n, bool flat) {
  std::vector<SpatialContact> tethers;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * (i + 0.5) / n;
    SpatialContact c;
    c.p_OC = Eigen::Vector3d(0.15 + 0.15 * std::cos(a), 0.15 * std::sin(a), 0.25 + 0.2 * std::sin(3 * a));
    c.n_O = Eigen::Vector3d(std::cos(a), std::sin(a), -0.2).normalized();
    tethers.push_back(c);
  }
  std::vector<SpatialContact> ground;
  for (double sx : flat ? std::vector<double>{0.0, 0.3} : std::vector<double>{0.0})
    for (double sy : {-0.15, 0.15}) {
      SpatialContact g;
      g.model = SpatialContactModel::kFrictionCone;
      g.p_OC = Eigen::Vector3d(sx, sy, 0);
      g.mu = 0.25;
      g.facets = 8;
      ground.push_back(g);
    }
  AllocationProblem p;
  p.tethers = SpatialGraspMap(tethers);
  p.contacts = SpatialGraspMap(ground);
  p.min_N = Eigen::VectorXd::Constant(n, 0.1);
  p.max_N = Eigen::VectorXd::Constant(n, 1.4);
  p.wrench << 0.05, 0.0, 0.981, 0.0, -0.1, 0.02;
  p.previous_N = Eigen::VectorXd::Constant(n, 0.3);
  p.smooth_weight = 0.05;
  return p;
}

void BM_AllocateWrench(benchmark::State& state) {
  AllocationProblem p = Problem(static_cast<int>(state.range(0)), state.range(1) != 0);
  p.solver = state.range(2) != 0 ? LpSolver::kGlpk : LpSolver::kClp;
  state.SetLabel(ToString(p.solver));
  int infeasible = 0;
  for (auto _ : state) {
    const WrenchAllocation a = AllocateWrench(p);
    infeasible += a.status != AllocationStatus::kOk;
    benchmark::DoNotOptimize(a.tension_N.data());
  }
  state.counters["infeasible"] = infeasible;
}
BENCHMARK(BM_AllocateWrench)->ArgsProduct({{2, 4, 8, 16}, {0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tethersim

BENCHMARK_MAIN();
