// A parameter sweep: a base scenario and the --set overrides of each run,
// expanded from a sweep file (lists, ranges, products, zips, random samples).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace tethersim {

struct SweepRunSpec {
  int index;                                  // 0-based, in expansion order
  std::string id;                             // "run_0007"
  std::vector<std::string> values;            // one per SweepSpec::keys, as YAML text
};

// One entry of a sweep file's parameters: its rows of values, each one value
// per key of the entry (a {key, values} or {key, range} entry has one key;
// zip and random several; the keys are SweepSpec::keys, in order).
struct SweepBlock {
  std::vector<std::vector<std::string>> rows;   // each: one value per key of the entry, as YAML text
};

// A sweep, expanded lazily: run i's values are found from i (the Cartesian
// product of the entries, the last varying fastest), so that a shard of a
// million-run sweep holds only the entries, never the million runs.
struct SweepSpec {
  std::string name;
  std::string source;                         // the sweep file
  std::string scenario;                       // base scenario path ("" = embedded default), resolved
  std::vector<std::string> fixed;             // overrides applied to every run
  std::vector<std::string> fixed_origins;     // where each fixed override is written ("sweep.yaml:3:7")
  std::vector<std::string> keys;              // the varied key paths, in column order
  std::vector<std::string> key_origins;       // where each varied key is written
  std::vector<SweepBlock> blocks;             // the entries, in order
  std::size_t run_count = 0;                  // the product of the entries' row counts

  // Run i (0 <= i < run_count): its id and values.
  SweepRunSpec Run(std::size_t index) const;
  // The overrides of one run: fixed, then its key=value pairs.
  std::vector<std::string> Overrides(const SweepRunSpec& run) const;
  // Where each of Overrides(run) comes from, for errors.
  std::vector<std::string> OverrideOrigins() const;
};

// The most runs a sweep may expand to.
constexpr std::size_t kMaxSweepRuns = 1000000;

// A run's id: "run_" and its index, at least four digits ("run_0007").
std::string SweepRunId(std::size_t index);

// The runs of shard k of n (1 <= k <= n): the indices i with i % n == k - 1,
// so that shards agree on their runs without reading each other.
std::vector<std::size_t> ShardRuns(std::size_t run_count, int shard_k, int shard_n);

// Parses sweep text named `path` (the base scenario is resolved beside it)
// without reading any other file.
SweepSpec ParseSweepText(const std::string& text, const std::string& path);

// Called with each validated run's index and scenario (for estimates), one
// call at a time but not in index order.
struct Scenario;
using ValidatedRun = std::function<void(std::size_t index, const Scenario& scenario)>;

// Loads the base scenario, the base with the fixed overrides, and the
// scenario of every run in `runs` through the scenario loader, so that a
// sweep that starts has no run its input dooms. Throws the first
// InputError (the first run's of those that fail), naming the run. each (if
// set) sees every run's scenario. The runs are loaded by `threads` threads.
void ValidateSweep(const SweepSpec& spec, const std::vector<std::size_t>& runs, const ValidatedRun& each = {},
                   int threads = 1);

}  // namespace tethersim
