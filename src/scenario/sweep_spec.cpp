#include "tethersim/scenario/sweep_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>

#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "scenario/yaml_layers.h"
#include "tethersim/scenario/schema.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;

// A block of varied values: rows x keys.
struct Block {
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> rows;
};

class SweepParser {
 public:
  explicit SweepParser(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    Origin o{file_, 0, 0};
    if (n.IsDefined() && n.Mark().line >= 0) {
      o.line = n.Mark().line + 1;
      o.column = n.Mark().column + 1;
    }
    throw InputError(o, key, what);
  }

  void Keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) const {
    if (!map.IsMap()) Fail(map, where, "must be a map of keys");
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (!allowed.count(k)) Fail(it->first, where.empty() ? k : where + "." + k, "unknown key");
    }
  }

  static std::string Text(const YAML::Node& n) {
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter e;
    e.SetSeqFormat(YAML::Flow);
    e.SetMapFormat(YAML::Flow);
    e << n;
    return e.c_str();
  }

  double Number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsDefined() || !n.IsScalar()) Fail(n, key, "must be a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) Fail(n, key, "must be finite");
      return v;
    } catch (const YAML::Exception&) {
      Fail(n, key, "must be a number (got '" + n.Scalar() + "')");
    }
  }

  static std::string Fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
  }

  std::string Key(const YAML::Node& entry, const std::string& where) const {
    const YAML::Node k = entry["key"];
    if (!k.IsDefined() || !k.IsScalar() || k.Scalar().empty()) Fail(entry, where + ".key", "is required");
    return k.Scalar();
  }

  // One {key, values} or {key, range} entry.
  Block Simple(const YAML::Node& e, const std::string& where) const {
    Keys(e, {"key", "values", "range"}, where);
    Block b;
    b.keys.push_back(Key(e, where));
    const YAML::Node values = e["values"], range = e["range"];
    if (values.IsDefined() == range.IsDefined()) Fail(e, where, "needs exactly one of values or range");
    if (values.IsDefined()) {
      if (!values.IsSequence() || values.size() == 0) Fail(values, where + ".values", "must be a non-empty list");
      for (const YAML::Node& v : values) b.rows.push_back({Text(v)});
      return b;
    }
    Keys(range, {"start", "stop", "count", "scale"}, where + ".range");
    const double a = Number(range["start"], where + ".range.start");
    const double z = Number(range["stop"], where + ".range.stop");
    const double c = Number(range["count"], where + ".range.count");
    if (c < 1 || c != std::floor(c) || c > 100000) Fail(range["count"], where + ".range.count", "must be a whole number from 1 to 100000");
    const std::string scale = range["scale"].IsDefined() ? range["scale"].as<std::string>() : "linear";
    if (scale != "linear" && scale != "log") Fail(range["scale"], where + ".range.scale", "must be linear or log");
    if (scale == "log" && (a <= 0 || z <= 0)) Fail(range, where + ".range", "a log range needs start and stop > 0");
    const int n = static_cast<int>(c);
    for (int i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
      const double v = scale == "log" ? std::exp(std::log(a) + f * (std::log(z) - std::log(a))) : a + f * (z - a);
      b.rows.push_back({Fmt(v)});
    }
    return b;
  }

  Block Entry(const YAML::Node& e, const std::string& where) const {
    if (!e.IsMap()) Fail(e, where, "must be a map");
    if (e["zip"].IsDefined()) {
      Keys(e, {"zip"}, where);
      const YAML::Node z = e["zip"];
      if (!z.IsSequence() || z.size() == 0) Fail(z, where + ".zip", "must be a non-empty list of {key, values}");
      Block out;
      for (std::size_t i = 0; i < z.size(); ++i) {
        Block b = Simple(z[i], where + ".zip[" + std::to_string(i) + "]");
        if (i > 0 && b.rows.size() != out.rows.size())
          Fail(z[i], where + ".zip[" + std::to_string(i) + "]",
               "has " + std::to_string(b.rows.size()) + " values; zip needs " + std::to_string(out.rows.size()));
        if (i == 0) out.rows.resize(b.rows.size());
        out.keys.push_back(b.keys[0]);
        for (std::size_t r = 0; r < b.rows.size(); ++r) out.rows[r].push_back(b.rows[r][0]);
      }
      return out;
    }
    if (e["random"].IsDefined()) {
      Keys(e, {"random"}, where);
      const YAML::Node r = e["random"];
      Keys(r, {"count", "seed", "keys"}, where + ".random");
      const double c = Number(r["count"], where + ".random.count");
      if (c < 1 || c != std::floor(c) || c > 100000) Fail(r["count"], where + ".random.count", "must be a whole number from 1 to 100000");
      const double seed = r["seed"].IsDefined() ? Number(r["seed"], where + ".random.seed") : 0.0;
      const YAML::Node ks = r["keys"];
      if (!ks.IsSequence() || ks.size() == 0) Fail(ks, where + ".random.keys", "must be a non-empty list of {key, low, high, scale}");
      Block out;
      std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
      std::uniform_real_distribution<double> u(0.0, 1.0);
      struct Dist { double lo, hi; bool log; };
      std::vector<Dist> d;
      for (std::size_t i = 0; i < ks.size(); ++i) {
        const std::string w = where + ".random.keys[" + std::to_string(i) + "]";
        Keys(ks[i], {"key", "low", "high", "scale"}, w);
        out.keys.push_back(Key(ks[i], w));
        const double lo = Number(ks[i]["low"], w + ".low"), hi = Number(ks[i]["high"], w + ".high");
        if (!(hi > lo)) Fail(ks[i], w, "needs high > low");
        const std::string scale = ks[i]["scale"].IsDefined() ? ks[i]["scale"].as<std::string>() : "uniform";
        if (scale != "uniform" && scale != "log") Fail(ks[i]["scale"], w + ".scale", "must be uniform or log");
        if (scale == "log" && lo <= 0) Fail(ks[i], w, "log-uniform needs low > 0");
        d.push_back({lo, hi, scale == "log"});
      }
      for (int n = 0; n < static_cast<int>(c); ++n) {
        std::vector<std::string> row;
        for (const Dist& x : d) {
          const double f = u(rng);
          row.push_back(Fmt(x.log ? std::exp(std::log(x.lo) + f * (std::log(x.hi) - std::log(x.lo))) : x.lo + f * (x.hi - x.lo)));
        }
        out.rows.push_back(row);
      }
      return out;
    }
    return Simple(e, where);
  }

 private:
  std::string file_;
};

}  // namespace

std::vector<std::string> SweepSpec::Overrides(const SweepRunSpec& run) const {
  std::vector<std::string> o = fixed;
  for (std::size_t k = 0; k < keys.size(); ++k) o.push_back(keys[k] + "=" + run.values[k]);
  return o;
}

SweepSpec LoadSweep(const std::string& path) {
  const std::string text = ReadInputFile(path, "a sweep file");
  SweepParser p(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(Origin{path, e.mark.line + 1, e.mark.column + 1}, "", "invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(Origin{path, 0, 0}, "", "a sweep file must be a map of keys");
  p.Keys(root, {"name", "description", "scenario", "set", "parameters"}, "");
  SweepSpec s;
  s.source = path;
  s.name = root["name"].IsDefined() ? root["name"].as<std::string>() : fs::path(path).stem().string();
  if (root["scenario"].IsDefined()) {
    const std::string sc = root["scenario"].as<std::string>();
    s.scenario = fs::path(sc).is_absolute() ? sc : (fs::path(path).parent_path() / sc).lexically_normal().string();
  }
  if (root["set"].IsDefined()) {
    if (!root["set"].IsSequence()) p.Fail(root["set"], "set", "must be a list of key=value");
    for (const YAML::Node& v : root["set"]) s.fixed.push_back(v.as<std::string>());
  }
  const YAML::Node params = root["parameters"];
  if (!params.IsDefined() || !params.IsSequence() || params.size() == 0)
    p.Fail(params.IsDefined() ? params : root, "parameters", "must be a non-empty list");
  // The Cartesian product of the entries.
  std::vector<std::vector<std::string>> rows = {{}};
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Block b = p.Entry(params[i], "parameters[" + std::to_string(i) + "]");
    for (const std::string& k : b.keys) {
      if (std::find(s.keys.begin(), s.keys.end(), k) != s.keys.end())
        p.Fail(params[i], "parameters[" + std::to_string(i) + "]", "varies " + k + " twice");
      if (!IsKnownPath(PatternPath(SplitPath(k))))
        p.Fail(params[i], "parameters[" + std::to_string(i) + "]", "varies " + k + ", which is not a scenario key");
      s.keys.push_back(k);
    }
    std::vector<std::vector<std::string>> next;
    for (const auto& r : rows)
      for (const auto& add : b.rows) {
        auto row = r;
        row.insert(row.end(), add.begin(), add.end());
        next.push_back(row);
      }
    rows.swap(next);
    if (rows.size() > 1000000) p.Fail(params[i], "parameters", "expands to more than 1,000,000 runs");
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    char id[32];
    std::snprintf(id, sizeof id, "run_%04zu", i);
    s.runs.push_back({static_cast<int>(i), id, rows[i]});
  }
  return s;
}

}  // namespace tethersim
