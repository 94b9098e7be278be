#include "tethersim/app/run_command.h"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>

#include "tethersim/app/run_folder.h"
#include "tethersim/app/simulation.h"
#include "tethersim/app/view_command.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {

int RunCommand(const RunOptions& opt) {
  const Scenario s = LoadScenario(opt.scenario_path, opt.overrides);
  const TaskFeasibility feasibility = CheckTask(s);
  const std::string dir = opt.out_dir.empty() ? (std::filesystem::path("out") / s.name).string() : opt.out_dir;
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
