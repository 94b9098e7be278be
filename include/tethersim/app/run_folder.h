// A run's folder: timeseries.csv (timeseries.partial.csv after a fault; none
// with output.timeseries false), tether_links.csv (with output.tether_links),
// each .csv.gz instead with output.compress, scene.json,
// resolved_scenario.yaml and summary.json (whose "files" names them all),
// written atomically and together. The one writer behind `tethersim run` and
// the Python module's Simulation.run.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "tethersim/app/simulation.h"
#include "tethersim/control/task_feasibility.h"
#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct RunFolderOptions {
  std::string dir;                      // made by PrepareRunFolder
  std::vector<std::string> overrides;   // recorded in summary.json
  bool progress = false;                // a bar on stderr, when it is a terminal
  long end_step = -1;                   // run to this step (-1: the end of duration_s)
  Simulation::ControlHook after_control;  // an outside controller (Simulation::Step)
  // What else drove the run (the Python module: "a Python controller",
  // "commands from Python", "steps before run()"), asked once it has ended;
  // none or "" for the CLI. Recorded in summary.json and
  // resolved_scenario.yaml's header.
  std::function<std::string()> driven_from_outside;
};

// What summary.json records of the task (control/task_feasibility.h); throws
// InputError when control.refuse_infeasible and the task is infeasible.
TaskFeasibility CheckTask(const Scenario& s);

// Creates the folder; an InputError if it cannot.
void PrepareRunFolder(const std::string& dir);

// Runs sim from its current step to the end and writes the folder. A broken
// limit is result.fault (the rows so far in timeseries.partial.csv, the
// summary "complete": false); a failed write throws std::runtime_error and
// leaves nothing that looks complete. result.wall_s is the run's wall time.
RunResult RunToFolder(Simulation& sim, const TaskFeasibility& feasibility, const RunFolderOptions& opt);

}  // namespace tethersim
