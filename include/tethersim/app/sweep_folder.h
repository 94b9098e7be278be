// Reading a sweep folder strictly: its plan.json and each run's summary.json
// or error.json. A damaged or foreign file is an InputError naming it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tethersim {

// A sweep's plan.json: the run ids and the varied values of each run.
struct SweepPlan {
  struct Run {
    std::string id;                   // "run_0007", a valid name
    std::vector<std::string> values;  // one per key
  };
  std::string name;
  std::string scenario;               // the base scenario file ("" = the embedded default)
  std::vector<std::string> fixed;     // the sweep's fixed overrides (its set)
  std::vector<std::string> keys;
  std::vector<Run> runs;
  std::string canonical;              // the JSON re-dumped compactly, for comparing plans
};

// A run id as sweeps name their runs: "run_" and 1 to 7 digits.
bool IsRunId(const std::string& id);

// The plan in text (plan.json's content; `file` names it in errors).
SweepPlan ParsePlan(const std::string& text, const std::string& file);
SweepPlan ReadPlan(const std::filesystem::path& file);

// The metric columns of results.csv, after the run id and the varied values.
const std::vector<std::string>& ResultColumns();

// One results.csv row (ResultColumns) from a run's summary.json text (or,
// with is_error, its error.json text); `file` names it in errors.
std::vector<std::string> ParseRunResult(const std::string& text, bool is_error, const std::string& file);

// The row of a run folder: from its summary.json, else its error.json, else
// status "missing".
std::vector<std::string> ReadRunResult(const std::filesystem::path& run_dir);

// True if the run folder holds a result (summary.json or error.json).
bool RunDone(const std::filesystem::path& run_dir);

}  // namespace tethersim
