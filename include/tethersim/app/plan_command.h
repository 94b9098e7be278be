// `tethersim plan-attachments`: proposes where the robots' tethers attach and
// where the robots start for a scenario's task (control/attachment_planner.h),
// prints the choice beside the evenly spaced one, and writes a scenario that
// runs it.
#pragma once

#include <string>
#include <vector>

namespace tethersim {

struct PlanOptions {
  std::string scenario_path;              // empty: the embedded default
  std::vector<std::string> overrides;     // --set key=value
  std::string out_path;                   // the scenario written
};

// Exit status: 0 a feasible set was found and written, 4 none was (nothing
// written), 2 bad input.
int PlanCommand(const PlanOptions& o);

}  // namespace tethersim
