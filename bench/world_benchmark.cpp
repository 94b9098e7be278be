// Speed of the physics loop (Google Benchmark). Each iteration simulates
// kSimulated_s of a scene through Simulation::Run, the code path of `run`.
// Counters: steps_per_s, real_time_factor, ns_per_link_step (and
// max_stretch_pct for the peers' scene).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>
#include <algorithm>

#include "tethersim/app/simulation.h"
#include "tethersim/app/timeseries_writer.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {
namespace {

constexpr double kSimulated_s = 1.0;
// The thesis's set-up without control, which the cases switch on with their own targets.
const std::string kPassive = std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/passive.yaml";

// Benchmark arguments naming a construction and a solver, for side-by-side rows.
std::string Construction(int64_t c) { return c == 1 ? "tree" : "multibody"; }
// 0 sequential impulse (the defaults: every row warm-started whole, the pins
// solved directly, 10 iterations), 1 Dantzig, 2 the defaults with the early
// exit at 1e-4 N (docs/tether-construction.md, "The early exit"), 3 the
// defaults before commit 4dffcdf as the paper scenes ran them (Bullet's own
// warm starting, the pins row by row, 100 iterations), 4 the defaults of
// commit 4dffcdf (every row warm-started, the joints at 0.8, the pins row by row at
// pin_erp 0.02, 50 iterations).
std::vector<std::string> Solver(int64_t v) {
  if (v == 1) return {"solver.type=dantzig"};
  if (v == 2) return {"solver.force_tolerance_N=1e-4"};
  if (v == 3)
    return {"solver.warmstarting_factor=0.85", "solver.articulated_warmstarting=false",
            "solver.complete_warmstarting=false", "solver.pin_erp=0.2", "solver.iterations=100",
            "solver.direct_pins=false"};
  if (v == 4)
    return {"solver.direct_pins=false", "solver.iterations=50", "solver.joint_warmstarting_factor=0.8",
            "solver.pin_erp=0.02"};
  return {"solver.type=sequential_impulse"};
}

std::vector<std::string> Join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void Report(benchmark::State& state, const Scenario& s, long steps_per_iter) {
  const double steps = static_cast<double>(steps_per_iter) * static_cast<double>(state.iterations());
  int links = 0;
  for (std::size_t i = 0; i < s.tethers.size(); ++i) links += s.tether.links;
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(steps * s.solver.time_step_s, benchmark::Counter::kIsRate);
  // kInvert turns a rate into time per unit: (link steps / 1e9) gives ns.
  state.counters["ns_per_link_step"] = benchmark::Counter(
      steps * std::max(links, 1) / 1e9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Returns the largest stretch of any tether over the last run (at the output rate).
double RunScene(benchmark::State& state, const Scenario& s) {
  long steps = 0;
  double stretch = 0.0, iterations = 0.0;
  for (auto _ : state) {
    Simulation sim(s);
    const RunResult r = sim.Run({}, {}, {});
    if (r.fault) state.SkipWithError(r.fault->ToString().c_str());
    steps = r.steps;
    iterations = r.metrics.solver_iterations.mean();
    stretch = 0.0;
    for (const TetherMetrics& t : r.metrics.tethers) stretch = std::max(stretch, t.stretch.max());
  }
  Report(state, s, steps);
  state.counters["solver_iterations"] = iterations;
  return stretch;
}

// The thesis scene: 2 robots, 2 tethers, block, ground, controller on.
// Arguments: links per tether, construction (0 multibody, 1 tree), solver (as Solver).
void BM_ThesisScene(benchmark::State& state) {
  const Scenario s =
      LoadScenario(kPassive, Join({"control.enabled=true", "control.target_angle_rad=-0.5",
                                   "tether.links=" + std::to_string(state.range(0)),
                                   "tether.construction=" + Construction(state.range(1)),
                                   "duration_s=" + std::to_string(kSimulated_s)},
                                  Solver(state.range(2))));
  RunScene(state, s);
}
BENCHMARK(BM_ThesisScene)
    ->ArgsProduct({{10, 20, 40, 80}, {0, 1}, {0}})
    ->Args({20, 0, 4})
    ->Unit(benchmark::kMillisecond);

// The tether-only scene: the block tipped by two 20-link tethers whose far
// ends move along prescribed paths.
void BM_TetherOnly(benchmark::State& state) {
  const std::string yaml = R"(
name: tether_only
tethers:
  - name: left
    length_m: 0.7419
    block_point_m: [-0.15, 0.0, 0.25]
    end: {type: path, path: [[0, -0.60, 0, 0.45], [1, -0.75, 0, 0.35]]}
  - name: right
    length_m: 0.5527
    block_point_m: [0.15, 0.0, -0.25]
    end: {type: path, path: [[0, 0.70, 0, 0.025], [1, 0.68, 0, 0.025]]}
)";
  const Scenario s = LoadScenarioText(yaml, "tether_only", {"tether.links=" + std::to_string(state.range(0)),
                                                            "duration_s=" + std::to_string(kSimulated_s)});
  RunScene(state, s);
}
BENCHMARK(BM_TetherOnly)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);

// The peers' scene of issue 10 (bench/peer_scene.yaml): 60 s, tether-ground
// contact on. Arguments: construction (0 multibody, 1 tree), solver (as Solver).
void BM_PeerScene(benchmark::State& state) {
  const Scenario s = LoadScenario(std::string(TETHERSIM_SOURCE_DIR) + "/bench/peer_scene.yaml",
                                  Join({"tether.construction=" + Construction(state.range(0))}, Solver(state.range(1))));
  const double stretch = RunScene(state, s);
  state.counters["max_stretch_pct"] = 100.0 * stretch;
}
BENCHMARK(BM_PeerScene)->ArgsProduct({{0, 1}, {0, 1, 2, 4}})->Unit(benchmark::kMillisecond)->Iterations(1);

// The paper scenes' hold (scenarios/control/hold_velocity.yaml, controller on):
// the block held at -0.5 rad for 20 s, the state the ten 200 s experiments
// spend most of their time in. Argument: solver (as Solver).
void BM_HoldScene(benchmark::State& state) {
  const Scenario s = LoadScenario(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/control/hold_velocity.yaml",
                                  Join({"duration_s=20"}, Solver(state.range(0))));
  RunScene(state, s);
}
BENCHMARK(BM_HoldScene)->Arg(0)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(1);

// 1, 2, 4, 8 tethers from fixed anchors on a circle above the hanging block.
void BM_FixedAnchors(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::ostringstream y;
  y << "name: anchors\nblock: {z_m: 1.0}\ntethers:\n";
  y.precision(12);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    const double bx = 0.1 * std::cos(a), by = 0.1 * std::sin(a);
    y << "  - {name: t" << i << ", length_m: 0.5, block_point_m: [" << bx << ", " << by << ", 0.25], end: {type: fixed, point_m: ["
      << bx + 0.25 * std::cos(a) << ", " << by + 0.25 * std::sin(a) << ", " << 1.5 + 0.5 * std::cos(M_PI / 6) - 0.0001
      << "]}}\n";
  }
  const Scenario s = LoadScenarioText(y.str(), "anchors", {"duration_s=" + std::to_string(kSimulated_s)});
  RunScene(state, s);
}
BENCHMARK(BM_FixedAnchors)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

// A run with its CSV written at the default rate, against none.
void BM_RunOutput(benchmark::State& state) {
  const bool write = state.range(0) != 0;
  const Scenario s = LoadScenario(kPassive, {"control.enabled=true", "control.target_angle_rad=-0.5",
                                       "duration_s=" + std::to_string(kSimulated_s)});
  long steps = 0;
  const std::string path = "/tmp/tethersim_bench_" + std::to_string(::getpid()) + ".csv";
  for (auto _ : state) {
    Simulation sim(s);
    if (write) {
      TimeseriesWriter out(path, sim.columns());
      steps = sim.Run([&](const std::vector<double>& row) { out.Row(row); }, {}, {}).steps;
      out.Commit();
    } else {
      steps = sim.Run({}, {}, {}).steps;
    }
  }
  std::remove(path.c_str());
  Report(state, s, steps);
}
BENCHMARK(BM_RunOutput)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tethersim

BENCHMARK_MAIN();
