// One declaration per key: the schema, the loader, the resolved-scenario
// writer and config/ (the one source of defaults) agree key by key.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/resolved_scenario.h"
#include "tethersim/scenario/scenario_loader.h"
#include "tethersim/scenario/schema.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;

// One tether of every end type, a robot and a waypoint, so that every key of
// the schema is in use.
const std::string kEveryKind = R"(
name: every_kind
description: "all the end types"
robots:
  - {name: a, x_m: -0.75, heading_rad: 3.14159}
tethers:
  - {name: t1, length_m: 0.7419, block_point_m: [-0.15, 0, 0.25], end: {type: robot, robot: a}}
  - {name: t2, length_m: 0.6, block_point_m: [0.15, 0, 0.25], end: {type: fixed, point_m: [0.6, 0, 0.4]}}
  - {name: t3, length_m: 0.6, block_point_m: [0.15, 0.1, 0.25], end: {type: path, path: [[0, 0.6, 0.1, 0.4], [1, 0.62, 0.1, 0.4]]}}
  - {name: t4, length_m: 0.6, block_point_m: [0.15, -0.1, 0.25], end: {type: force, force_N: [0.1, 0, 0], point_m: [0.6, -0.1, 0.4], ramp_s: 0.5}}
  - {name: t5, length_m: 0.6, block_point_m: [-0.15, -0.1, 0.25], end: {type: winch, point_m: [-0.6, -0.1, 0.4], winch: {reel_in_max_m: 0.2}}}
control:
  path:
    - {dx_m: 0.1, hold_s: 1}
    - {yaw_rad: 0.2}
)";

// Every leaf of a YAML tree as a schema pattern path ("robots[].x_m") with its
// node; list items of maps become "[]".
void Leaves(const YAML::Node& n, const std::string& at, std::multimap<std::string, YAML::Node>* out) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it)
      Leaves(it->second, at.empty() ? it->first.as<std::string>() : at + "." + it->first.as<std::string>(), out);
  } else if (n.IsSequence() && n.size() > 0 && n[0].IsMap()) {
    out->emplace(at, n);
    for (std::size_t i = 0; i < n.size(); ++i) Leaves(n[i], at + "[]", out);
  } else {
    out->emplace(at, n);
  }
}

std::string Text(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

TEST(ResolvedScenario, WritesEverySchemaKeyAndNothingElse) {
  const std::string yaml = ResolvedScenarioYaml(LoadScenarioText(kEveryKind, "every.yaml"));
  std::multimap<std::string, YAML::Node> leaves;
  Leaves(YAML::Load(yaml), "", &leaves);
  std::set<std::string> written;
  for (const auto& [path, node] : leaves) written.insert(path);
  std::set<std::string> declared;
  for (const KeyInfo& k : Schema()) declared.insert(k.path);
  std::set<std::string> missing, extra;
  for (const std::string& p : declared)
    if (!written.count(p)) missing.insert(p);
  for (const std::string& p : written)
    if (!declared.count(p)) extra.insert(p);
  std::string m, x;
  for (const auto& p : missing) m += p + " ";
  for (const auto& p : extra) x += p + " ";
  EXPECT_TRUE(missing.empty()) << "schema keys the resolved scenario lacks: " << m;
  EXPECT_TRUE(extra.empty()) << "resolved keys the schema lacks: " << x;
}

TEST(ResolvedScenario, ReloadsToTheSameScenario) {
  const Scenario s = LoadScenarioText(kEveryKind, "every.yaml");
  const std::string once = ResolvedScenarioYaml(s);
  Scenario again = LoadScenarioText(once, "resolved.yaml");
  again.source = s.source;
  EXPECT_EQ(ResolvedScenarioYaml(again), once);
}

TEST(ResolvedScenario, NumbersReadBackExactly) {
  const Scenario s = LoadScenarioText(kEveryKind, "every.yaml",
                                      {"block.mass_kg=0.1000000000000000055511151231257827", "tether.mass_kg=0.1e-1",
                                       "control.accel_time_s=0.30000000000000004", "seed=9007199254740991"});
  const Scenario back = LoadScenarioText(ResolvedScenarioYaml(s), "resolved.yaml");
  EXPECT_EQ(back.block.mass_kg, s.block.mass_kg);
  EXPECT_EQ(back.tether.mass_kg, s.tether.mass_kg);
  EXPECT_EQ(back.control.accel_time_s, 0.30000000000000004);
  EXPECT_EQ(back.seed, 9007199254740991u);
}

// Every leaf of a YAML tree by its concrete path ("robots.0.x_m").
void Concrete(const YAML::Node& n, const std::string& at, std::map<std::string, std::string>* out) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it)
      Concrete(it->second, at.empty() ? it->first.as<std::string>() : at + "." + it->first.as<std::string>(), out);
  } else if (n.IsSequence() && n.size() > 0 && n[0].IsMap()) {
    for (std::size_t i = 0; i < n.size(); ++i) Concrete(n[i], at + "." + std::to_string(i), out);
  } else {
    (*out)[at] = Text(n);
  }
}

std::map<std::string, std::string> ResolvedLeaves(const Scenario& s) {
  std::map<std::string, std::string> out;
  Concrete(YAML::Load(ResolvedScenarioYaml(s)), "", &out);
  return out;
}

// The concrete path of a schema key in kEveryKind: list items at their first
// item, a tether end's keys at the tether whose end type uses them.
std::string ConcretePath(const std::string& pattern) {
  std::string p = pattern;
  const auto put = [&](const std::string& from, const std::string& to) {
    if (p.rfind(from, 0) == 0) p = to + p.substr(from.size());
  };
  put("tethers[].end.point_m", "tethers.1.end.point_m");
  put("tethers[].end.force_N", "tethers.3.end.force_N");
  put("tethers[].end.winch.", "tethers.4.end.winch.");
  put("robots[].", "robots.0.");
  put("tethers[].", "tethers.0.");
  put("control.path[].", "control.path.0.");
  return p;
}

// Each number, integer and bool key, list items included, set through the
// loader to a value other than its own, is written under its own key and
// moves no other key: the loader and the writer bind every key to a field of
// its own (a key bound to another key's field moves that key too).
TEST(ResolvedScenario, EachKeyIsBoundToItsOwnField) {
  const std::map<std::string, std::string> before = ResolvedLeaves(LoadScenarioText(kEveryKind, "every.yaml"));
  int checked = 0, eligible = 0;
  std::string unset;
  for (const KeyInfo& k : Schema()) {
    if (k.kind != ValueKind::kNumber && k.kind != ValueKind::kInteger && k.kind != ValueKind::kBool) continue;
    ++eligible;
    const std::string path = ConcretePath(k.path);
    ASSERT_TRUE(before.count(path)) << path;
    std::vector<std::string> values;
    if (k.kind == ValueKind::kBool) {
      values = {before.at(path) == "true" ? "false" : "true"};
    } else {
      const double d = YAML::Load(before.at(path)).as<double>();
      for (double v : {d * 1.25 + (k.kind == ValueKind::kInteger ? 1.0 : 0.003), d * 0.8, d + 1.0, d - 1.0,
                       0.5 * (k.min + k.max)}) {
        if (k.kind == ValueKind::kInteger) v = std::round(v);
        if (v == d || !(v > k.min || (!k.min_open && v == k.min)) || v > k.max) continue;
        std::ostringstream os;
        os.precision(17);
        os << v;
        values.push_back(os.str());
      }
    }
    bool done = false;
    for (const std::string& v : values) {
      Scenario s;
      try {
        s = LoadScenarioText(kEveryKind, "every.yaml", {path + "=" + v});
      } catch (const InputError&) {
        continue;  // a cross-check refuses this value; try another
      }
      const std::map<std::string, std::string> after = ResolvedLeaves(s);
      // A robot's tracker keys follow control.tracker.* (the robot sets none),
      // a winch end's tether.winch.* (t5 sets reel_in_max_m only).
      std::string follower;
      if (k.path.rfind("control.tracker.", 0) == 0) follower = "robots.0.tracker." + k.path.substr(16);
      if (k.path.rfind("tether.winch.", 0) == 0 && k.path != "tether.winch.reel_in_max_m")
        follower = "tethers.4.end.winch." + k.path.substr(13);
      for (const auto& [p, text] : after) {
        if (p == path || p == follower) {
          if (k.kind == ValueKind::kBool) {
            EXPECT_EQ(text, v) << p;
          } else {
            EXPECT_EQ(YAML::Load(text).as<double>(), std::stod(v)) << p;
          }
        } else {
          EXPECT_EQ(text, before.count(p) ? before.at(p) : "(absent)") << "setting " << path << " moved " << p;
        }
      }
      EXPECT_EQ(after.size(), before.size()) << path;
      done = true;
      ++checked;
      break;
    }
    if (!done) unset += path + " ";
  }
  EXPECT_TRUE(unset.empty()) << "no other value loads for: " << unset;
  EXPECT_EQ(checked, eligible);
  EXPECT_GT(eligible, 120);
}

// config/*.yaml holds the default of every key that is not in a list item,
// and nothing else: one source of defaults, the declaration holds none.
TEST(ResolvedScenario, ConfigIsTheOneSourceOfDefaults) {
  std::set<std::string> in_config;
  for (const auto& f : fs::directory_iterator(fs::path(TETHERSIM_SOURCE_DIR) / "config")) {
    std::multimap<std::string, YAML::Node> leaves;
    Leaves(YAML::LoadFile(f.path().string()), "", &leaves);
    for (const auto& [p, n] : leaves) {
      EXPECT_TRUE(in_config.insert(p).second) << p << " is in config/ twice";
      const KeyInfo* k = FindKey(p);
      ASSERT_NE(k, nullptr) << f.path() << ": " << p << " is not a scenario key";
      EXPECT_EQ(k->fallback, "config:" + p) << p;
    }
  }
  for (const KeyInfo& k : Schema()) {
    const bool in_item = k.path.find("[]") != std::string::npos;
    if (k.kind == ValueKind::kList) {
      EXPECT_EQ(k.fallback, "=[]") << k.path;
    } else if (in_item) {
      EXPECT_EQ(k.fallback.rfind("config:" + k.path, 0), std::string::npos) << k.path << ": config/ has no list items";
    } else if (k.path == "name" || k.path == "description") {
      EXPECT_EQ(k.fallback.rfind("=", 0), 0u) << k.path;
    } else {
      EXPECT_EQ(k.fallback, "config:" + k.path) << k.path << " must take its default from config/";
      EXPECT_TRUE(in_config.count(k.path)) << k.path << " has no default in config/";
    }
  }
}

// block.body: auto is multibody unless the tethers are rigid chains.
TEST(ResolvedScenario, AutoBlockBodyFollowsTheConstruction) {
  EXPECT_EQ(LoadScenarioText(kEveryKind, "every.yaml", {}).block.body, BlockBody::kMultibody);
  EXPECT_EQ(LoadScenarioText(kEveryKind, "every.yaml", {"tether.construction=tree"}).block.body, BlockBody::kMultibody);
  // rigid_chain has no winch ends: t5's made fixed.
  const std::vector<std::string> rigid = {"tether.construction=rigid_chain", "solver.type=nncg", "tethers[4].end.type=fixed"};
  EXPECT_EQ(LoadScenarioText(kEveryKind, "every.yaml", rigid).block.body, BlockBody::kRigid);
  EXPECT_EQ(ResolvedLeaves(LoadScenarioText(kEveryKind, "every.yaml", rigid)).at("block.body"), "rigid");
}

// Every choice is rejected when unknown and read into the value it names
// (auto into the choice it resolves to).
TEST(ResolvedScenario, EveryChoiceRoundTrips) {
  for (const KeyInfo& k : Schema()) {
    if (k.kind != ValueKind::kChoice) continue;
    const std::string path = ConcretePath(k.path);
    int loaded = 0;
    for (const std::string& c : k.choices) {
      Scenario s;
      try {
        s = LoadScenarioText(kEveryKind, "every.yaml", {path + "=" + c});
      } catch (const InputError&) {
        continue;  // a cross-check refuses this choice here (nncg with multibody; a robot end without its robot)
      }
      ++loaded;
      const std::string resolved = ResolvedLeaves(s).at(path);
      if (c == "auto") {
        // The loader resolves auto to the choice it stands for here.
        EXPECT_NE(resolved, "auto") << path;
        EXPECT_NE(std::find(k.choices.begin(), k.choices.end(), resolved), k.choices.end()) << path << ": " << resolved;
      } else {
        EXPECT_EQ(resolved, c) << path;
      }
    }
    EXPECT_GE(loaded, 1) << path;
    EXPECT_THROW(LoadScenarioText(kEveryKind, "every.yaml", {path + "=not_a_choice"}), InputError) << path;
  }
}

}  // namespace
}  // namespace tethersim
