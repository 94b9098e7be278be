// `tethersim run`: load a scenario, simulate it headless, write
// DIR/timeseries.csv, DIR/scene.json and DIR/summary.json atomically.
#pragma once

#include <string>
#include <vector>

namespace tethersim {

struct RunOptions {
  std::string scenario_path;          // empty: the embedded default
  std::string scenario_as;            // if set, scenario_path is read as this file (LoadScenarioNamed)
  std::vector<std::string> overrides; // "key.path=value"
  std::string out_dir;                // empty: out/<scenario name>
  bool progress = true;               // shown only when stderr is a terminal
  bool view = false;                  // also write DIR/replay.html (tethersim view)
};

// Exit status: 0 done, 3 the simulation broke a limit (partial CSV kept as
// timeseries.partial.csv, summary says why), 1 I/O. Bad input throws
// InputError (exit 2) before anything is written.
int RunCommand(const RunOptions& opt);

}  // namespace tethersim
