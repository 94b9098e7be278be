// Layered YAML look-ups for the scenario loader: the scenario file (with the
// command line's --set overrides applied) over the defaults in config/.
// Internal to the scenario library; no YAML leaves it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/key_path.h"
#include "tethersim/scenario/schema.h"

namespace tethersim {

using KeyPath = std::vector<std::string>;

std::string DisplayPath(const KeyPath& path);  // robots[0].x_m
std::string PatternPath(const KeyPath& path);  // robots[].x_m
KeyPath SplitPath(const std::string& dotted);  // "robots.0.x_m" or "robots[0].x_m"

// The value of a key of config/*.yaml as YAML text, for the schema table.
std::string ConfigDefaultText(const std::string& dotted);

// Parses text as one YAML document (UTF-8, quoted strings closed); `what`
// names the thing for the second-document message ("a scenario").
YAML::Node LoadOneDocument(const std::string& text, const std::string& source, const char* what);

// Throws InputError for a quoted scalar of text whose closing quote is
// missing (yaml-cpp ends it at the end of the text).
void CheckQuotesClosed(const YAML::Node& root, const std::string& text, const std::string& source);

struct Located {
  YAML::Node node;     // undefined if the key is absent everywhere
  Origin origin;
};

class ScenarioSource {
 public:
  // Parses text as YAML; `file` names it in every error.
  ScenarioSource(const std::string& text, const std::string& file);

  // Applies one "key.path=value" override; the value is parsed as YAML.
  // `from` names it in errors (default: "--set key.path=value").
  void ApplySet(const std::string& assignment, const std::string& from = "");

  // Throws InputError for a key the schema does not know, a duplicate key, or
  // a section that is not a map.
  void CheckKeys() const;

  // The node for path: from the scenario if it sets it, else the key's
  // fallback (config/ or a literal). Throws if the key is required and absent.
  Located Get(const KeyPath& path) const;

  // The scenario's own node at path (undefined if absent) and its origin.
  Located Own(const KeyPath& path) const;

  // True if an override set the key at path or a section above it.
  bool Overridden(const KeyPath& path) const;

  const std::string& file() const { return file_; }

 private:
  void CheckNode(const YAML::Node& node, const KeyPath& path) const;
  Origin OriginOf(const YAML::Node& node, const KeyPath& path) const;

  std::string file_;
  YAML::Node root_;
  std::map<std::string, std::string> set_origin_;  // display path -> "--set k=v"
};

}  // namespace tethersim
