// libFuzzer target over every reader of user input: the scenario loader and
// the --set override parser, the sweep loader, and sweep-merge's readers of
// a sweep folder's plan.json, summary.json and error.json. The first line
// picks the reader: "#sweep", "#plan", "#summary" or "#error" (the rest is
// that file); anything else is scenario YAML, then optionally a NUL byte and
// newline-separated "key=value" overrides. Bad input must end in InputError
// and nothing else: any other exception, crash, hang or sanitizer report is
// a bug. A scenario that loads must load again from its resolved scenario
// (resolved_scenario.yaml) to the same resolved scenario.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tethersim/app/sweep_folder.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/resolved_scenario.h"
#include "tethersim/scenario/scenario_loader.h"
#include "tethersim/scenario/sweep_spec.h"

namespace {

// A sweep small enough to validate in a fuzz iteration is validated; one
// that names a base scenario file is only parsed (the fuzzer reads no files).
constexpr std::size_t kMaxValidatedRuns = 4;

bool Take(std::string& input, const std::string& prefix) {
  if (input.rfind(prefix, 0) != 0) return false;
  input.erase(0, prefix.size());
  return true;
}

void Scenario(const std::string& input) {
  const auto nul = input.find('\0');
  const std::string yaml = input.substr(0, nul);
  std::vector<std::string> sets;
  if (nul != std::string::npos) {
    std::string rest = input.substr(nul + 1), line;
    for (char c : rest) {
      if (c == '\n') {
        sets.push_back(line);
        line.clear();
      } else {
        line += c;
      }
    }
    if (!line.empty()) sets.push_back(line);
    if (sets.size() > 8) sets.resize(8);
  }
  const tethersim::Scenario s = tethersim::LoadScenarioText(yaml, "fuzz.yaml", sets);
  const std::string resolved = tethersim::ResolvedScenarioYaml(s);
  std::string again;
  try {
    again = tethersim::ResolvedScenarioYaml(tethersim::LoadScenarioText(resolved, "fuzz.yaml", {}));
  } catch (const tethersim::InputError&) {
    __builtin_trap();   // the loader refused what the writer wrote
  }
  if (again != resolved) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string input(reinterpret_cast<const char*>(data), size);
  try {
    if (Take(input, "#sweep\n")) {
      const tethersim::SweepSpec s = tethersim::ParseSweepText(input, "fuzz_sweep.yaml");
      if (s.scenario.empty() && s.runs.size() <= kMaxValidatedRuns) tethersim::ValidateSweep(s);
    } else if (Take(input, "#plan\n")) {
      tethersim::ParsePlan(input, "plan.json");
    } else if (Take(input, "#summary\n")) {
      tethersim::ParseRunResult(input, false, "summary.json");
    } else if (Take(input, "#error\n")) {
      tethersim::ParseRunResult(input, true, "error.json");
    } else {
      Scenario(input);
    }
  } catch (const tethersim::InputError&) {
  }
  return 0;
}
