// Runs scenario files through Simulation, the code path of `tethersim run`,
// and keeps what the physics tests compare against closed forms.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tethersim/app/simulation.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim::testing {

inline std::string SourcePath(const std::string& rel) { return std::string(TETHERSIM_SOURCE_DIR) + "/" + rel; }

// Every solver row warm-started from its whole last impulse (joints too) and
// the early exit at 1e-4 N (docs/tether-construction.md, "The early exit").
inline std::vector<std::string> WholeWarmStartsWithEarlyExit() {
  return {"solver.complete_warmstarting=true", "solver.articulated_warmstarting=true",
          "solver.warmstarting_factor=1",      "solver.pin_erp=0.02",
          "solver.joint_warmstarting_factor=1", "solver.force_tolerance_N=1e-4"};
}

// The contacts and joints iterated to convergence: 50 iterations, where the
// default 10 (enough for the tethers, whose pins are solved directly) leave a
// body's redundant contacts and a robot's wheel hinges short of it by a few
// parts in 1e4 (docs/tether-construction.md, direct pins). The tests of a
// contact or winch model's exactness run here; their known-failing copies at
// the defaults say how far those stay.
inline const std::string kConvergedRows = "solver.iterations=50";

// One sample of the world after a step.
struct Sample {
  double t_s;
  BlockState block;
  std::vector<TetherReading> tethers;
  std::vector<RobotState> robots;
};

// Runs the scenario, sampling every `every` output rows (output.rate_hz sets the row rate).
struct Recorded {
  Scenario scenario;
  RunResult result;
  std::vector<Sample> samples;
};

inline Recorded RunAndRecord(const Scenario& scenario) {
  Recorded r;
  r.scenario = scenario;
  Simulation sim(r.scenario);
  World& w = sim.world();
  r.result = sim.Run(
      [&](const std::vector<double>&) {
        Sample s{w.time_s(), w.Block(), {}, {}};
        for (int i = 0; i < w.num_tethers(); ++i) s.tethers.push_back(w.Tether(i));
        for (int i = 0; i < w.num_robots(); ++i) s.robots.push_back(w.Robot(i));
        r.samples.push_back(s);
      },
      {}, {});
  return r;
}

inline Recorded RunAndRecord(const std::string& rel_path, const std::vector<std::string>& overrides = {}) {
  return RunAndRecord(LoadScenario(SourcePath(rel_path), overrides));
}

// Mean and std/mean of a quantity over samples with t >= t0.
struct Stat {
  double mean = 0, rel_std = 0, max = 0;
};
inline Stat StatOf(const Recorded& r, double t0, const std::function<double(const Sample&)>& f) {
  double sum = 0, sq = 0, mx = -1e300;
  int n = 0;
  for (const Sample& s : r.samples) {
    if (s.t_s < t0) continue;
    const double v = f(s);
    sum += v;
    sq += v * v;
    mx = std::max(mx, v);
    ++n;
  }
  Stat st;
  if (n == 0) return st;
  st.mean = sum / n;
  st.rel_std = std::sqrt(std::max(0.0, sq / n - st.mean * st.mean)) / std::abs(st.mean);
  st.max = mx;
  return st;
}

}  // namespace tethersim::testing
