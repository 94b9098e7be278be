// The resolved scenario: every key of the schema with the value a run used
// (config/ defaults, the scenario file and the overrides applied), in the
// schema's order, units in comments. Loading it gives the same Scenario, so
// `tethersim run RUN_DIR/resolved_scenario.yaml` repeats the run.
#pragma once

#include <string>

#include "tethersim/scenario/scenario.h"

namespace tethersim {

// outside: what else drove the run (a Python controller, commands); not
// empty, the header says the file repeats the scenario, not that run.
std::string ResolvedScenarioYaml(const Scenario& s, const std::string& outside = "");

}  // namespace tethersim
