#include "tethersim/scenario/sweep_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>

#include "scenario/yaml_layers.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "tethersim/scenario/name_rule.h"
#include "tethersim/scenario/scenario_loader.h"
#include "tethersim/scenario/schema.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;

// A block of varied values: rows x keys.
struct Block {
  std::vector<std::string> keys;
  std::vector<std::string> origins;  // per key
  std::vector<std::vector<std::string>> rows;
};

// Every read of the sweep file's YAML goes through these accessors, so that a
// value of the wrong shape is an InputError at its line and column, never a
// yaml-cpp conversion error.
class SweepParser {
 public:
  explicit SweepParser(std::string file) : file_(std::move(file)) {}

  Origin At(const YAML::Node& n) const {
    Origin o{file_, 0, 0};
    if (n.IsDefined() && n.Mark().line >= 0) {
      o.line = n.Mark().line + 1;
      o.column = n.Mark().column + 1;
    }
    return o;
  }

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    throw InputError(At(n), key, what);
  }

  // A map whose keys are plain names from `allowed`, each once.
  void Keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& where) const {
    if (!map.IsMap()) Fail(map, where, "must be a map of keys");
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!it->first.IsScalar()) Fail(it->first, where, "keys must be plain names");
      const std::string k = it->first.Scalar();
      const std::string shown = where.empty() ? k : where + "." + k;
      if (!allowed.count(k)) Fail(it->first, shown, "unknown key");
      if (!seen.insert(k).second) Fail(it->first, shown, "duplicate key");
    }
  }

  // The text of a scalar; anything else (a list, a map, nothing) is an error.
  std::string Str(const YAML::Node& n, const std::string& key) const {
    if (!n.IsDefined() || !n.IsScalar()) Fail(n, key, "must be a string (got " + Text(n) + ")");
    return n.Scalar();
  }

  // A value as YAML text, whole (a run's override) ...
  static std::string Emit(const YAML::Node& n) {
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter e;
    e.SetSeqFormat(YAML::Flow);
    e.SetMapFormat(YAML::Flow);
    e << n;
    return e.c_str();
  }

  // ... and shortened, for a message.
  static std::string Text(const YAML::Node& n) {
    if (!n.IsDefined()) return "nothing";
    return ShowValue(Emit(n), 60);
  }

  double Number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsDefined() || !n.IsScalar()) Fail(n, key, "must be a number (got " + Text(n) + ")");
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(n, key, "must be a number (got '" + ShowValue(n.Scalar(), 60) + "')");
    }
    if (!std::isfinite(v)) Fail(n, key, "must be finite (got '" + ShowValue(n.Scalar(), 60) + "')");
    return v;
  }

  double Whole(const YAML::Node& n, const std::string& key, double lo, double hi) const {
    const double v = Number(n, key);
    if (v < lo || v > hi || v != std::floor(v))
      Fail(n, key, "must be a whole number from " + Fmt(lo) + " to " + Fmt(hi) + " (got " + Fmt(v) + ")");
    return v;
  }

  static std::string Fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
  }

  // A varied key: a scenario key path.
  std::string Key(const YAML::Node& entry, const std::string& where) const {
    const YAML::Node k = entry["key"];
    if (!k.IsDefined()) Fail(entry, where + ".key", "is required");
    const std::string key = Str(k, where + ".key");
    if (const std::string why = KeyPathProblem(key); !why.empty()) Fail(k, where + ".key", why + " (got '" + ShowValue(key, 60) + "')");
    if (key.empty() || !IsKnownPath(PatternPath(SplitPath(key))))
      Fail(k, where + ".key", "'" + ShowValue(key, 60) + "' is not a scenario key");
    return key;
  }

  // One {key, values} or {key, range} entry.
  Block Simple(const YAML::Node& e, const std::string& where) const {
    Keys(e, {"key", "values", "range"}, where);
    Block b;
    b.keys.push_back(Key(e, where));
    b.origins.push_back(At(e["key"]).ToString());
    const YAML::Node values = e["values"], range = e["range"];
    if (values.IsDefined() == range.IsDefined()) Fail(e, where, "needs exactly one of values or range");
    if (values.IsDefined()) {
      if (!values.IsSequence() || values.size() == 0) Fail(values, where + ".values", "must be a non-empty list");
      for (const YAML::Node& v : values) b.rows.push_back({Emit(v)});
      return b;
    }
    Keys(range, {"start", "stop", "count", "scale"}, where + ".range");
    const double a = Number(range["start"], where + ".range.start");
    const double z = Number(range["stop"], where + ".range.stop");
    const int n = static_cast<int>(Whole(range["count"], where + ".range.count", 1, 100000));
    const std::string scale = range["scale"].IsDefined() ? Str(range["scale"], where + ".range.scale") : "linear";
    if (scale != "linear" && scale != "log")
      Fail(range["scale"], where + ".range.scale", "must be linear or log (got '" + ShowValue(scale, 60) + "')");
    if (scale == "log" && (a <= 0 || z <= 0)) Fail(range, where + ".range", "a log range needs start and stop > 0");
    for (int i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
      const double v = scale == "log" ? std::exp(std::log(a) + f * (std::log(z) - std::log(a))) : a + f * (z - a);
      if (!std::isfinite(v)) Fail(range, where + ".range", "gives a value that is not finite");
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
        out.origins.push_back(b.origins[0]);
        for (std::size_t r = 0; r < b.rows.size(); ++r) out.rows[r].push_back(b.rows[r][0]);
      }
      return out;
    }
    if (e["random"].IsDefined()) {
      Keys(e, {"random"}, where);
      const YAML::Node r = e["random"];
      Keys(r, {"count", "seed", "keys"}, where + ".random");
      const int count = static_cast<int>(Whole(r["count"], where + ".random.count", 1, 100000));
      const double seed = r["seed"].IsDefined() ? Whole(r["seed"], where + ".random.seed", 0, 9007199254740992.0) : 0;
      const YAML::Node ks = r["keys"];
      if (!ks.IsSequence() || ks.size() == 0)
        Fail(ks.IsDefined() ? ks : r, where + ".random.keys", "must be a non-empty list of {key, low, high, scale}");
      Block out;
      std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
      std::uniform_real_distribution<double> u(0.0, 1.0);
      struct Dist { double lo, hi; bool log; };
      std::vector<Dist> d;
      for (std::size_t i = 0; i < ks.size(); ++i) {
        const std::string w = where + ".random.keys[" + std::to_string(i) + "]";
        Keys(ks[i], {"key", "low", "high", "scale"}, w);
        out.keys.push_back(Key(ks[i], w));
        out.origins.push_back(At(ks[i]["key"]).ToString());
        const double lo = Number(ks[i]["low"], w + ".low"), hi = Number(ks[i]["high"], w + ".high");
        if (!(hi > lo) || !std::isfinite(hi - lo)) Fail(ks[i], w, "needs high > low, a finite span apart");
        const std::string scale = ks[i]["scale"].IsDefined() ? Str(ks[i]["scale"], w + ".scale") : "uniform";
        if (scale != "uniform" && scale != "log")
          Fail(ks[i]["scale"], w + ".scale", "must be uniform or log (got '" + ShowValue(scale, 60) + "')");
        if (scale == "log" && lo <= 0) Fail(ks[i], w, "log-uniform needs low > 0");
        d.push_back({lo, hi, scale == "log"});
      }
      for (int n = 0; n < count; ++n) {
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

// The keys whose value is a file path (relative: to the file that names it).
bool IsFileKey(const std::string& key) { return PatternPath(SplitPath(key)) == "block.mesh_file"; }

// key=value with a relative file path in value made absolute against the
// sweep file's folder, so that a run (its own process, its command.txt run
// from anywhere) finds the file the sweep file names.
std::string Override(const std::string& key, const std::string& value, const std::string& sweep_file) {
  if (!IsFileKey(key)) return key + "=" + value;
  std::string path;
  try {
    const YAML::Node n = YAML::Load(value);
    if (!n.IsScalar()) return key + "=" + value;
    path = n.Scalar();
  } catch (const YAML::Exception&) {
    return key + "=" + value;   // the loader names what is wrong with it
  }
  if (path.empty() || fs::path(path).is_absolute()) return key + "=" + value;
  const std::string abs = fs::absolute(fs::path(sweep_file).parent_path() / path).lexically_normal().string();
  std::string quoted = "\"";
  for (char c : abs) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return key + "=" + quoted + "\"";
}

}  // namespace

std::vector<std::string> SweepSpec::Overrides(const SweepRunSpec& run) const {
  std::vector<std::string> o;
  for (const std::string& f : fixed) {
    const std::size_t eq = f.find('=');
    o.push_back(eq == std::string::npos ? f : Override(f.substr(0, eq), f.substr(eq + 1), source));
  }
  for (std::size_t k = 0; k < keys.size(); ++k) o.push_back(Override(keys[k], run.values[k], source));
  return o;
}

std::vector<std::string> SweepSpec::OverrideOrigins() const {
  std::vector<std::string> o = fixed_origins;
  o.insert(o.end(), key_origins.begin(), key_origins.end());
  return o;
}

SweepSpec ParseSweepText(const std::string& text, const std::string& path) {
  SweepParser p(path);
  YAML::Node root = LoadOneDocument(text, path, "a sweep file");
  if (!root.IsMap()) throw InputError(p.At(root), "", "a sweep file must be a map of keys");
  p.Keys(root, {"name", "description", "scenario", "set", "parameters"}, "");
  SweepSpec s;
  s.source = path;
  if (root["name"].IsDefined()) {
    s.name = p.Str(root["name"], "name");
    if (const std::string why = NameProblem(s.name); !why.empty()) p.Fail(root["name"], "name", why);
  } else {
    s.name = NameFrom(fs::path(path).stem().string());
  }
  if (root["description"].IsDefined() && !root["description"].IsNull()) p.Str(root["description"], "description");
  if (root["scenario"].IsDefined()) {
    const std::string sc = p.Str(root["scenario"], "scenario");
    if (sc.empty()) p.Fail(root["scenario"], "scenario", "must name a scenario file");
    s.scenario = fs::path(sc).is_absolute() ? sc : (fs::path(path).parent_path() / sc).lexically_normal().string();
  }
  if (root["set"].IsDefined()) {
    const YAML::Node set = root["set"];
    if (!set.IsSequence()) p.Fail(set, "set", "must be a list of key=value");
    for (std::size_t i = 0; i < set.size(); ++i) {
      s.fixed.push_back(p.Str(set[i], "set[" + std::to_string(i) + "]"));
      s.fixed_origins.push_back(p.At(set[i]).ToString());
    }
  }
  const YAML::Node params = root["parameters"];
  if (!params.IsDefined() || !params.IsSequence() || params.size() == 0)
    p.Fail(params.IsDefined() ? params : root, "parameters", "must be a non-empty list");
  std::size_t runs = 1;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string where = "parameters[" + std::to_string(i) + "]";
    Block b = p.Entry(params[i], where);
    for (std::size_t k = 0; k < b.keys.size(); ++k) {
      if (std::find(s.keys.begin(), s.keys.end(), b.keys[k]) != s.keys.end())
        p.Fail(params[i], where, "varies " + b.keys[k] + " twice");
      s.keys.push_back(b.keys[k]);
      s.key_origins.push_back(b.origins[k]);
    }
    if (b.rows.size() > kMaxSweepRuns / runs)
      p.Fail(params[i], "parameters", "expands to more than " + std::to_string(kMaxSweepRuns) + " runs");
    runs *= b.rows.size();
    s.blocks.push_back({std::move(b.rows)});
  }
  s.run_count = runs;
  return s;
}

std::string SweepRunId(std::size_t index) {
  char id[32];
  std::snprintf(id, sizeof id, "run_%04zu", index);
  return id;
}

SweepRunSpec SweepSpec::Run(std::size_t index) const {
  SweepRunSpec r{static_cast<int>(index), SweepRunId(index), {}};
  r.values.reserve(keys.size());
  // Mixed radix, the last entry fastest: the digit of entry b is the index
  // divided by the product of the later entries' sizes, modulo its own.
  std::vector<std::size_t> digit(blocks.size());
  std::size_t rest = index;
  for (std::size_t b = blocks.size(); b-- > 0;) {
    digit[b] = rest % blocks[b].rows.size();
    rest /= blocks[b].rows.size();
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::vector<std::string>& add = blocks[b].rows[digit[b]];
    r.values.insert(r.values.end(), add.begin(), add.end());
  }
  return r;
}

std::vector<std::size_t> ShardRuns(std::size_t run_count, int shard_k, int shard_n) {
  std::vector<std::size_t> out;
  const auto n = static_cast<std::size_t>(shard_n);
  for (std::size_t i = static_cast<std::size_t>(shard_k - 1); i < run_count; i += n) out.push_back(i);
  return out;
}

void ValidateSweep(const SweepSpec& spec, const std::vector<std::size_t>& runs, const ValidatedRun& each, int threads) {
  const std::string text =
      spec.scenario.empty() ? std::string() : ReadInputFile(spec.scenario, "a scenario file");
  auto load = [&](const std::vector<std::string>& overrides, const std::vector<std::string>& origins) {
    return spec.scenario.empty() ? LoadScenario("", overrides, origins)
                                 : LoadScenarioText(text, spec.scenario, overrides, origins);
  };
  load({}, {});
  load(spec.fixed, spec.fixed_origins);
  const std::vector<std::string> origins = spec.OverrideOrigins();
  // The workers take the runs in order; one that fails keeps the others to
  // the runs before it, so that the error is always the first run's.
  std::atomic<std::size_t> next{0};
  std::size_t first_bad = runs.size();
  std::optional<InputError> error;
  std::exception_ptr other;   // anything but an InputError, rethrown after the join
  std::mutex m;
  auto work = [&]() {
    for (std::size_t j; (j = next.fetch_add(1)) < runs.size();) {
      {
        const std::lock_guard<std::mutex> lock(m);
        if (j > first_bad) return;
      }
      const SweepRunSpec r = spec.Run(runs[j]);
      try {
        const Scenario s = load(spec.Overrides(r), origins);
        if (each) {
          const std::lock_guard<std::mutex> lock(m);
          each(runs[j], s);
        }
      } catch (const InputError& e) {
        std::string values;
        for (std::size_t k = 0; k < spec.keys.size(); ++k)
          values += (k ? ", " : "") + spec.keys[k] + "=" + r.values[k];
        const std::lock_guard<std::mutex> lock(m);
        if (j < first_bad) {
          first_bad = j;
          error.emplace(Origin{}, "", ShowValue(e.what(), 480) + " (in " + r.id + ": " + ShowValue(values, 120) + ")");
        }
        return;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(m);
        if (!other) other = std::current_exception();
        first_bad = 0;   // the others stop too
        return;
      }
    }
  };
  const int n = std::clamp(threads, 1, 64);
  std::vector<std::thread> pool;
  for (int t = 1; t < n && static_cast<std::size_t>(t) < runs.size(); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (other) std::rethrow_exception(other);
  if (error) throw *error;
}


}  // namespace tethersim
