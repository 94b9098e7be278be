// Turns a scenario file, the defaults in config/ and --set overrides into a
// validated Scenario. Every problem is an InputError naming file, line, key.
#pragma once

#include <string>
#include <vector>

#include "tethersim/scenario/scenario.h"

namespace tethersim {

// Loads the scenario at path (empty: the embedded default scenario) and applies
// the overrides, each "key.path=value", in order. origins[i], if given and not
// empty, names override i in errors (a sweep file's "sweep.yaml:4:9"); else
// it reads "--set key.path=value".
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {},
                      const std::vector<std::string>& origins = {});

// LoadScenario with the text read from `path` but the scenario known as the
// file `named`: in messages, as its source, for its name when it sets none,
// and for its relative paths (block.mesh_file). A sweep's runs read the sweep
// folder's snapshot of the base scenario so, as the file the user wrote.
Scenario LoadScenarioNamed(const std::string& path, const std::string& named,
                           const std::vector<std::string>& overrides = {});

// The same from YAML text, named `source` in errors (for tests and tools).
Scenario LoadScenarioText(const std::string& text, const std::string& source,
                          const std::vector<std::string>& overrides = {},
                          const std::vector<std::string>& origins = {});

}  // namespace tethersim
