// The scenario schema: every key a scenario may set, its type, unit, range and
// meaning, collected from the one declaration of the keys (VisitScenario in
// src/scenario/scenario_fields.cpp). The source of docs/scenario-schema.md
// (`tethersim schema`).
#pragma once

#include <string>
#include <vector>

namespace tethersim {

enum class ValueKind { kNumber, kInteger, kBool, kString, kChoice, kVec3, kWaypoints, kList };

struct KeyInfo {
  std::string path;         // "block.mass_kg"; list items as "robots[].x_m"
  ValueKind kind;
  std::string unit;         // "kg", "m", "" for none
  double min = -1e300;      // allowed range for numbers
  double max = 1e300;
  bool min_open = false;    // true: value must be > min, not >= min
  bool max_open = false;
  std::vector<std::string> choices;  // kChoice
  // Where the default comes from: "config:<path>" (a key of config/*.yaml),
  // "=<yaml>" (a literal), "required" or "" (no default; the key is optional).
  std::string fallback;
  std::string description;
  bool positive = false;    // kVec3: each component must be > 0
};

// "number", "integer", "bool", "string", "choice", "vec3", "waypoints", "list".
const char* ToString(ValueKind k);

const std::vector<KeyInfo>& Schema();
const KeyInfo* FindKey(const std::string& pattern_path);
// True if pattern_path names a key or a section that contains keys.
bool IsKnownPath(const std::string& pattern_path);
// The schema as a Markdown table with the defaults resolved from config/.
std::string SchemaMarkdown();

}  // namespace tethersim
