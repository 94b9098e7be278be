// libFuzzer target over the scenario loader and the --set override parser.
// Input: scenario YAML, then optionally a NUL byte and newline-separated
// "key=value" overrides. Bad input must end in InputError and nothing else:
// any other exception, crash, hang or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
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
  try {
    tethersim::LoadScenarioText(yaml, "fuzz.yaml", sets);
  } catch (const tethersim::InputError&) {
  }
  return 0;
}
