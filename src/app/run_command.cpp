#include "tethersim/app/run_command.h"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>

#include "tethersim/app/output_path.h"
#include "tethersim/app/run_folder.h"
#include "tethersim/app/simulation.h"
#include "tethersim/app/view_command.h"
#include "tethersim/control/attachment_planner.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {

int RunCommand(const RunOptions& opt) {
  if (!opt.scenario_as.empty() && opt.scenario_path.empty())
    throw InputError(Origin{"--as " + opt.scenario_as, 0, 0}, "", "needs a scenario file to read");
  Scenario s = opt.scenario_as.empty() ? LoadScenario(opt.scenario_path, opt.overrides)
                                       : LoadScenarioNamed(opt.scenario_path, opt.scenario_as, opt.overrides);
  const std::string dir = opt.out_dir.empty() ? (std::filesystem::path("out") / s.name).string() : opt.out_dir;
  CheckOutputFolder(dir, "--out " + dir);
  if (opt.view && !s.output.timeseries)
    throw InputError(Origin{"--view", 0, 0}, "", "output.timeseries is false: the run keeps no time series to replay");
  if (opt.view) CheckCanView(ViewOptions{}.js_root, dir);
  if (s.plan.before_run) {
    // Plan first (as plan-attachments), then run the plan under the task's name.
    const PlanReport r = PlanAttachments(s);
    if (!r.found || !r.best.score.feasible() || !r.best.feasibility.feasible) {
      const std::string why = !r.found ? "no admissible set of attachments and robot places"
                              : r.best.feasibility.feasible
                                  ? "the best set's weakest needed motion " + r.best.score.weakest + " has no margin"
                                  : r.best.feasibility.reason;
      std::fprintf(stderr, "tethersim: %s: plan.before_run: no feasible set found: %s; nothing written\n",
                   s.name.c_str(), ShowValue(why, 600).c_str());
      return 4;
    }
    const std::string name = s.name;
    s = r.best.scenario;
    s.name = name;
    s.plan.before_run = false;
  }
  const TaskFeasibility feasibility = CheckTask(s);
  PrepareRunFolder(dir);
  try {
    Simulation sim(s);
    RunFolderOptions folder;
    folder.dir = dir;
    folder.overrides = opt.overrides;
    folder.progress = opt.progress;
    const RunResult r = RunToFolder(sim, feasibility, folder);
    if (r.fault) {
      std::fprintf(stderr, "tethersim: %s: %s\n", s.name.c_str(), r.fault->ToString().c_str());
      return 3;
    }
    spdlog::info("{}: {} steps, {:.2f} s simulated in {:.2f} s ({:.1f}x real time) -> {}", s.name, r.steps, r.sim_s,
                 r.wall_s, r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0, dir);
    return opt.view ? ViewCommand({dir}) : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tethersim: %s\n", ShowValue(e.what(), 800).c_str());
    return 1;
  }
}

}  // namespace tethersim
