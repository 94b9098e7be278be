#include "tethersim/app/sweep_folder.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "tethersim/scenario/name_rule.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// The one JSON reader: a parse error is an InputError at its line and column.
Json ParseJson(const std::string& text, const std::string& file) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    const std::size_t at = std::min(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const std::size_t nl = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    const int col = 1 + static_cast<int>(at - (nl == std::string::npos ? 0 : nl + 1));
    std::string why = e.what();
    const auto colon = why.find(": ", why.find("parse error"));
    if (colon != std::string::npos && why.find("parse error") != std::string::npos) why = why.substr(colon + 2);
    throw InputError(Origin{file, line, col}, "", "invalid JSON: " + why);
  } catch (const Json::exception& e) {  // e.g. a number too large for a double
    throw InputError(Origin{file, 0, 0}, "", std::string("invalid JSON: ") + e.what());
  }
}

[[noreturn]] void NotA(const std::string& file, const std::string& what, const std::string& why) {
  throw InputError(Origin{file, 0, 0}, "", "is not " + what + ": " + why);
}

std::string Num(const Json& v, const std::string& file) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return v.is_number_unsigned() ? std::to_string(v.get<unsigned long long>())
                                                            : std::to_string(v.get<long long>());
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v.get<double>());
    return buf;
  }
  NotA(file, "a run summary", std::string("a metric is a ") + v.type_name() + ", not a number, true, false or null");
}

}  // namespace

SweepPlan ParsePlan(const std::string& text, const std::string& file) {
  const Json j = ParseJson(text, file);
  SweepPlan p;
  try {
    p.name = j.at("name").get<std::string>();
    j.at("scenario").get<std::string>();
    j.at("set").get<std::vector<std::string>>();
    p.keys = j.at("keys").get<std::vector<std::string>>();
    if (!j.at("runs").is_array()) NotA(file, "a sweep plan", "runs must be a list");
    std::set<std::string> ids;
    for (const Json& r : j.at("runs")) {
      SweepPlan::Run run{r.at("id").get<std::string>(), r.at("values").get<std::vector<std::string>>()};
      if (run.id.rfind("run_", 0) != 0 || !NameProblem(run.id).empty())
        NotA(file, "a sweep plan", "run id '" + ShowValue(run.id, 60) + "' is not run_<number>");
      if (!ids.insert(run.id).second) NotA(file, "a sweep plan", "run id " + run.id + " appears twice");
      if (run.values.size() != p.keys.size())
        NotA(file, "a sweep plan", run.id + " has " + std::to_string(run.values.size()) + " values for " +
                                       std::to_string(p.keys.size()) + " keys");
      p.runs.push_back(std::move(run));
    }
  } catch (const Json::exception& e) {
    NotA(file, "a sweep plan", e.what());
  }
  if (const std::string why = NameProblem(p.name); !why.empty()) NotA(file, "a sweep plan", "name " + why);
  p.canonical = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  return p;
}

SweepPlan ReadPlan(const fs::path& file) {
  return ParsePlan(ReadInputFile(file.string(), "a sweep plan"), file.string());
}

const std::vector<std::string>& ResultColumns() {
  static const std::vector<std::string> columns = {
      "status", "error", "converged", "settle_time_s", "final_angle_error_rad", "final_x_error_m",
      "angle_overshoot_rad", "x_overshoot_m", "tension_rms_error_N", "max_tension_N", "max_stretch",
      "infeasible_steps", "simulated_s", "wall_s", "real_time_factor"};
  return columns;
}

std::vector<std::string> ParseRunResult(const std::string& text, bool is_error, const std::string& file) {
  const Json s = ParseJson(text, file);
  std::map<std::string, std::string> m;
  try {
    if (is_error) {
      m["status"] = "error";
      m["error"] = s.at("error").get<std::string>();
    } else {
      const bool complete = s.at("complete").get<bool>();
      m["status"] = complete ? "ok" : "failed";
      if (!complete) m["error"] = s.at("failure").at("message").get<std::string>();
      if (s.contains("control")) {
        const Json& c = s.at("control");
        for (const char* k : {"converged", "settle_time_s", "final_angle_error_rad", "final_x_error_m",
                              "angle_overshoot_rad", "x_overshoot_m", "infeasible_steps"})
          m[k] = Num(c.at(k), file);
      }
      double rms = 0, mx = 0, st = 0;
      const Json& tethers = s.at("tethers");
      if (!tethers.is_array()) NotA(file, "a run summary", "tethers must be a list");
      for (const Json& t : tethers) {
        if (t.contains("tracking_rms_error_N") && t.at("tracking_rms_error_N").is_number())
          rms = std::max(rms, t.at("tracking_rms_error_N").get<double>());
        if (t.at("max_tension_N").is_number()) mx = std::max(mx, t.at("max_tension_N").get<double>());
        if (t.at("max_stretch").is_number()) st = std::max(st, t.at("max_stretch").get<double>());
      }
      if (s.contains("control")) m["tension_rms_error_N"] = Num(rms, file);
      m["max_tension_N"] = Num(mx, file);
      m["max_stretch"] = Num(st, file);
      for (const char* k : {"simulated_s", "wall_s", "real_time_factor"}) m[k] = Num(s.at(k), file);
    }
  } catch (const Json::exception& e) {
    NotA(file, is_error ? "a run error record" : "a run summary", e.what());
  }
  std::vector<std::string> row;
  for (const std::string& c : ResultColumns()) row.push_back(m.count(c) ? m[c] : "");
  return row;
}

bool RunDone(const fs::path& dir) { return fs::exists(dir / "summary.json") || fs::exists(dir / "error.json"); }

std::vector<std::string> ReadRunResult(const fs::path& dir) {
  for (const bool is_error : {false, true}) {
    const fs::path f = dir / (is_error ? "error.json" : "summary.json");
    if (fs::exists(f)) return ParseRunResult(ReadInputFile(f.string(), "a JSON file"), is_error, f.string());
  }
  std::vector<std::string> row(ResultColumns().size());
  row[0] = "missing";
  return row;
}

}  // namespace tethersim
