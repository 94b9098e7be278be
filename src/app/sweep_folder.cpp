#include "tethersim/app/sweep_folder.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "tethersim/scenario/name_rule.h"
#include "json_input.h"
#include "run_folder_input.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// A metric of the summary as a results.csv cell: a number, true or false,
// or "" for null (a value that was not finite, or a settle time never reached).
std::string Cell(const JsonIn& v) {
  if (v.IsNull()) return "";
  if (v.json().is_boolean()) return v.Bool() ? "true" : "false";
  if (v.json().is_number_integer())
    return v.json().is_number_unsigned() ? std::to_string(v.json().get<unsigned long long>())
                                         : std::to_string(v.json().get<long long>());
  if (!v.json().is_number()) v.Fail(std::string("must be a number, true, false or null (got a ") + v.json().type_name() + ")");
  return Num(v.Number());
}

std::vector<std::string> Strings(const JsonIn& list) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < list.Size(); ++i) out.push_back(list.At(i).String());
  return out;
}

}  // namespace

bool IsRunId(const std::string& id) {
  if (id.size() < 5 || id.size() > 11 || id.rfind("run_", 0) != 0) return false;
  return id.find_first_not_of("0123456789", 4) == std::string::npos;
}

void WritePlan(const SweepSpec& spec, int shard_k, int shard_n, const std::vector<std::size_t>& runs,
               const std::function<void(const std::string&)>& out) {
  const Json head = {{"name", spec.name}, {"scenario", spec.scenario}, {"set", spec.fixed}, {"keys", spec.keys},
                     {"run_count", spec.run_count}, {"shard", {{"k", shard_k}, {"n", shard_n}}}};
  std::string text = head.dump(-1, ' ', false, Json::error_handler_t::replace);
  text.pop_back();   // the closing brace: the runs follow
  text += ",\n\"runs\": [";
  for (std::size_t j = 0; j < runs.size(); ++j) {
    const SweepRunSpec r = spec.Run(runs[j]);
    text += j ? ",\n  " : "\n  ";
    text += Json({{"id", r.id}, {"values", r.values}}).dump(-1, ' ', false, Json::error_handler_t::replace);
    if (text.size() > (1u << 20)) {
      out(text);
      text.clear();
    }
  }
  text += "\n]}\n";
  out(text);
}

std::string PlanText(const SweepSpec& spec, int shard_k, int shard_n, const std::vector<std::size_t>& runs) {
  std::string text;
  WritePlan(spec, shard_k, shard_n, runs, [&](const std::string& piece) { text += piece; });
  return text;
}

SweepPlan ParsePlan(const std::string& text, const std::string& file) {
  const Json j = ParseJson(text, file);
  const JsonIn in(j, file);
  SweepPlan p;
  p.name = in.At("name").String();
  if (const std::string why = NameProblem(p.name); !why.empty()) in.At("name").Fail(why);
  p.scenario = in.At("scenario").String();
  p.fixed = Strings(in.At("set"));
  p.keys = Strings(in.At("keys"));
  if (!in.Has("run_count"))
    in.Fail("written by a tethersim before 0.1.0 (no run_count): run the sweep again into a new folder");
  p.run_count = static_cast<std::size_t>(in.At("run_count").Integer(0, static_cast<long long>(kMaxSweepRuns)));
  const JsonIn shard = in.At("shard");
  shard.RequireObject();
  p.shard_n = static_cast<int>(shard.At("n").Integer(1, 999999));
  p.shard_k = static_cast<int>(shard.At("k").Integer(1, p.shard_n));
  const JsonIn runs = in.At("runs");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < runs.Size(); ++i) {
    const JsonIn r = runs.At(i);
    SweepPlan::Run run{0, r.At("id").String(), Strings(r.At("values"))};
    if (!IsRunId(run.id))
      r.At("id").Fail("'" + ShowValue(run.id, 60) + "' is not run_<number>");
    run.index = std::stoul(run.id.substr(4));
    if (run.index >= p.run_count)
      r.At("id").Fail(run.id + " is beyond the sweep's " + std::to_string(p.run_count) + " runs");
    if (run.id != SweepRunId(run.index)) r.At("id").Fail("'" + run.id + "' is not written as the sweep writes it (" + SweepRunId(run.index) + ")");
    if (static_cast<int>(run.index % static_cast<std::size_t>(p.shard_n)) != p.shard_k - 1)
      r.At("id").Fail(run.id + " is not a run of shard " + std::to_string(p.shard_k) + "/" + std::to_string(p.shard_n));
    if (!ids.insert(run.id).second) r.At("id").Fail(run.id + " appears twice");
    if (run.values.size() != p.keys.size())
      r.At("values").Fail("has " + std::to_string(run.values.size()) + " values for " + std::to_string(p.keys.size()) +
                          " keys");
    p.runs.push_back(std::move(run));
  }
  p.canonical = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  Json sweep = j;
  sweep.erase("runs");
  sweep["shard"].erase("k");
  p.sweep_canonical = sweep.dump(-1, ' ', false, Json::error_handler_t::replace);
  return p;
}

SweepPlan ReadPlan(const fs::path& file) {
  // A whole sweep's plan lists every run: about 60 bytes a run, 60 MB at
  // the most runs a sweep may have; the tables' limit holds it.
  return ParsePlan(ReadInputFile(file.string(), "a sweep plan", kMaxTableBytes), file.string());
}

const std::vector<std::string>& ResultColumns() {
  static const std::vector<std::string> columns = {
      "status", "error", "converged", "settle_time_s", "final_angle_error_rad", "final_x_error_m",
      "angle_overshoot_rad", "x_overshoot_m", "tension_rms_error_N", "max_tension_N", "max_stretch",
      "infeasible_steps", "simulated_s", "wall_s", "real_time_factor"};
  return columns;
}

std::vector<std::string> ParseRunResult(const std::string& text, bool is_error, const std::string& file) {
  const Json j = ParseJson(text, file);
  const JsonIn s(j, file);
  std::map<std::string, std::string> m;
  if (is_error) {
    m["status"] = "error";
    m["error"] = s.At("error").String();
  } else {
    CheckRunSummary(s);
    const bool complete = s.At("complete").Bool();
    m["status"] = complete ? "ok" : "failed";
    if (!complete) m["error"] = s.At("failure").At("message").String();
    const bool control = s.Has("control") && !s.At("control").IsNull();
    if (control) {
      for (const char* k : {"converged", "settle_time_s", "final_angle_error_rad", "final_x_error_m",
                            "angle_overshoot_rad", "x_overshoot_m", "infeasible_steps"})
        m[k] = Cell(s.At("control").At(k));
    }
    double rms = 0, mx = 0, st = 0, v = 0;
    const JsonIn tethers = s.At("tethers");
    for (std::size_t i = 0; i < tethers.Size(); ++i) {
      const JsonIn t = tethers.At(i);
      if (t.Has("tracking_rms_error_N") && t.At("tracking_rms_error_N").NumberOrNull(&v)) rms = std::max(rms, v);
      if (t.At("max_tension_N").NumberOrNull(&v)) mx = std::max(mx, v);
      if (t.At("max_stretch").NumberOrNull(&v)) st = std::max(st, v);
    }
    if (control) m["tension_rms_error_N"] = Num(rms);
    m["max_tension_N"] = Num(mx);
    m["max_stretch"] = Num(st);
    for (const char* k : {"simulated_s", "wall_s", "real_time_factor"}) m[k] = Cell(s.At(k));
  }
  std::vector<std::string> row;
  for (const std::string& c : ResultColumns()) row.push_back(m.count(c) ? m[c] : "");
  return row;
}

bool RunDone(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "summary.json", ec) || fs::exists(dir / "error.json", ec);
}

std::vector<std::string> ReadRunResult(const fs::path& dir) {
  for (const bool is_error : {false, true}) {
    const fs::path f = dir / (is_error ? "error.json" : "summary.json");
    std::error_code ec;
    if (fs::exists(f, ec)) return ParseRunResult(ReadInputFile(f.string(), "a JSON file"), is_error, f.string());
  }
  std::vector<std::string> row(ResultColumns().size());
  row[0] = "missing";
  return row;
}

}  // namespace tethersim
