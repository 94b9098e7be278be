// libFuzzer target over every reader of user input: the scenario loader and
// the --set override parser, the sweep loader, sweep-merge's readers of a
// sweep folder's plan.json, summary.json and error.json, view's readers of a
// run folder's scene.json and tables and a sweep folder's results.csv, and
// the command line. The first line picks the reader: "#sweep", "#plan",
// "#summary", "#error", "#scene", "#series" (timeseries.csv, checked against
// the embedded default's scene), "#links" (tether_links.csv), "#results" or
// "#args" (one argument per line; parsed and checked, never run); anything
// else is scenario YAML, then optionally a NUL byte and newline-separated
// "key=value" overrides. Bad input must end in InputError
// and nothing else: any other exception, crash, hang or sanitizer report is
// a bug. A scenario that loads must load again from its resolved scenario
// (resolved_scenario.yaml) to the same resolved scenario.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "run_folder_input.h"
#include "tethersim/app/command_line.h"
#include "tethersim/app/scene_json.h"
#include "tethersim/app/sweep_folder.h"
#include "view_pages.h"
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

// The embedded default's scene.json, which the tables are checked against.
const tethersim::Json& DefaultScene() {
  static const tethersim::Json scene = tethersim::Json::parse(tethersim::SceneJson(tethersim::LoadScenario("")));
  return scene;
}

std::vector<std::string> Lines(const std::string& text, std::size_t max_lines) {
  std::vector<std::string> lines(1);
  for (char c : text) {
    if (c == '\n') {
      if (lines.size() == max_lines) break;
      lines.emplace_back();
    } else {
      lines.back() += c;
    }
  }
  return lines;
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
      if (s.scenario.empty() && s.run_count <= kMaxValidatedRuns) tethersim::ValidateSweep(s, tethersim::ShardRuns(s.run_count, 1, 1));
    } else if (Take(input, "#plan\n")) {
      tethersim::ParsePlan(input, "plan.json");
    } else if (Take(input, "#summary\n")) {
      tethersim::ParseRunResult(input, false, "summary.json");
    } else if (Take(input, "#error\n")) {
      tethersim::ParseRunResult(input, true, "error.json");
    } else if (Take(input, "#scene\n")) {
      const tethersim::Json scene = tethersim::ParseJson(input, "scene.json");
      tethersim::CheckSceneJson(tethersim::JsonIn(scene, "scene.json"));
      tethersim::ScriptSafe(scene.dump(-1, ' ', false, tethersim::Json::error_handler_t::replace));   // as the page embeds it
    } else if (Take(input, "#series\n")) {
      const tethersim::NumericTable t = tethersim::ParseNumericCsv(input, "timeseries.csv");
      tethersim::CheckTimeSeries(t, tethersim::JsonIn(DefaultScene(), "scene.json"), "timeseries.csv");
    } else if (Take(input, "#links\n")) {
      const tethersim::NumericTable t = tethersim::ParseNumericCsv(input, "tether_links.csv");
      tethersim::CheckLinkTable(t, t, tethersim::JsonIn(DefaultScene(), "scene.json"), "tether_links.csv");
    } else if (Take(input, "#results\n")) {
      const tethersim::SweepTable table = tethersim::ParseSweepTable(input, "results.csv");
      tethersim::SweepIndexPage(table, std::vector<std::string>(table.ids.size()));
    } else if (Take(input, "#args\n")) {
      std::vector<std::string> args = Lines(input, 16);
      args.insert(args.begin(), "tethersim");
      std::vector<const char*> argv;
      for (const std::string& a : args) argv.push_back(a.c_str());
      tethersim::ParseCommandLine(static_cast<int>(argv.size()), argv.data());
    } else {
      Scenario(input);
    }
  } catch (const tethersim::InputError&) {
  }
  return 0;
}
