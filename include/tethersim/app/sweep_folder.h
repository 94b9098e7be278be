// Reading a sweep folder strictly: its plan.json and each run's summary.json
// or error.json. A damaged or foreign file is an InputError naming it.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tethersim/scenario/sweep_spec.h"

namespace tethersim {

// A sweep folder's plan.json: what the sweep is (its name, base scenario,
// fixed overrides, varied keys, run count) and the runs this folder holds
// (a shard's own, or all of a sweep run whole or merged), each with its id
// and values. Small for a shard: it never lists another shard's runs.
struct SweepPlan {
  struct Run {
    std::size_t index = 0;            // in the whole sweep
    std::string id;                   // "run_0007", a valid name
    std::vector<std::string> values;  // one per key
  };
  std::string name;
  std::string scenario;               // the base scenario file ("" = the embedded default)
  std::vector<std::string> fixed;     // the sweep's fixed overrides (its set)
  std::vector<std::string> keys;
  std::size_t run_count = 0;          // the whole sweep's
  int shard_k = 1, shard_n = 1;       // the folder holds the runs i with i % shard_n == shard_k - 1
  std::vector<Run> runs;
  std::string canonical;              // the JSON re-dumped compactly, for comparing plans
  std::string sweep_canonical;        // the same without the shard's k and runs: equal for every shard of a sweep
};

// plan.json for the given runs of spec, as shard k of n: written in pieces
// to out (a run a line, so that a merged plan of many runs is never whole in
// memory), or as one text.
void WritePlan(const SweepSpec& spec, int shard_k, int shard_n, const std::vector<std::size_t>& runs,
               const std::function<void(const std::string&)>& out);
std::string PlanText(const SweepSpec& spec, int shard_k, int shard_n, const std::vector<std::size_t>& runs);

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
