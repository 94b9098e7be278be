#include "tethersim/app/analyze_command.h"

#include <cmath>
#include <cstdio>

#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/scenario_loader.h"

namespace tethersim {

std::string FeasibilityTable(const TaskFeasibility& f) {
  std::string out = "| motion | needed | feasible | largest beyond breakaway | what binds |\n|---|---|---|---|---|\n";
  for (const MotionMargin& m : f.motions) {
    char margin[64];
    if (std::isinf(m.margin)) {
      std::snprintf(margin, sizeof margin, "%s", m.margin > 0 ? "unbounded" : "none");
    } else {
      std::snprintf(margin, sizeof margin, "%+.3f %s", m.margin, m.unit.c_str());
    }
    out += "| " + m.motion + " | " + (m.needed ? "yes" : "") + " | " + (m.feasible ? "yes" : "no") + " | " + margin +
           " | " + m.limit + " |\n";
  }
  return out;
}

int AnalyzeCommand(const std::string& scenario_path, const std::vector<std::string>& overrides) {
  Scenario s;
  try {
    s = LoadScenario(scenario_path, overrides);
  } catch (const InputError& e) {
    std::fprintf(stderr, "tethersim: %s\n", e.what());
    return 2;
  }
  const TaskFeasibility f = AnalyzeTask(s);
  std::printf("%s: from its start, within the tension bounds (min %.3g N; each robot's pull up to %.3g x its traction)\n\n",
              s.name.c_str(), s.control.min_tension_N, s.control.traction_use);
  std::fputs(FeasibilityTable(f).c_str(), stdout);
  std::printf("\n%s\n", f.feasible ? "the task is feasible from the start" : ("the task is infeasible: " + f.reason).c_str());
  return f.feasible ? 0 : 4;
}

}  // namespace tethersim
