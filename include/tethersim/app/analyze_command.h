// `tethersim analyze`: which motions the scenario's tethers can produce from
// its start (control/task_feasibility.h), printed as a table, and as JSON for
// summary.json.
#pragma once

#include <string>
#include <vector>

#include "tethersim/control/task_feasibility.h"

namespace tethersim {

// Exit status: 0 the task is feasible, 4 it is not, 2 bad input.
int AnalyzeCommand(const std::string& scenario_path, const std::vector<std::string>& overrides);

// The report as Markdown table rows, one per motion.
std::string FeasibilityTable(const TaskFeasibility& f);

}  // namespace tethersim
