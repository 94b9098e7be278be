// Solve time of the LP tension allocation per control step (Google
// Benchmark): n tethers spread around a box tipped on its -x edge, the two
// edge contacts sticking (8-facet cones) and the four base corners when flat,
// at 2, 4, 8 and 16 tethers; the wrench tips and slides it; each with COIN-OR
// CLP and with GLPK (the third argument: 0 CLP, 1 GLPK).
#include <benchmark/benchmark.h>

#include <cmath>

#include "allocation_problems.h"

namespace tethersim {
namespace {

void BM_AllocateWrench(benchmark::State& state) {
  AllocationProblem p = SpreadTethersProblem(static_cast<int>(state.range(0)), state.range(1) != 0);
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
