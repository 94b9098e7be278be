// A parameter sweep: a base scenario and the --set overrides of each run,
// expanded from a sweep file (lists, ranges, products, zips, random samples).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tethersim {

struct SweepRunSpec {
  int index;                                  // 0-based, in expansion order
  std::string id;                             // "run_0007"
  std::vector<std::string> values;            // one per SweepSpec::keys, as YAML text
};

struct SweepSpec {
  std::string name;
  std::string source;                         // the sweep file
  std::string scenario;                       // base scenario path ("" = embedded default), resolved
  std::vector<std::string> fixed;             // overrides applied to every run
  std::vector<std::string> fixed_origins;     // where each fixed override is written ("sweep.yaml:3:7")
  std::vector<std::string> keys;              // the varied key paths, in column order
  std::vector<std::string> key_origins;       // where each varied key is written
  std::vector<SweepRunSpec> runs;

  // The overrides of one run: fixed, then its key=value pairs.
  std::vector<std::string> Overrides(const SweepRunSpec& run) const;
  // Where each of Overrides(run) comes from, for errors.
  std::vector<std::string> OverrideOrigins() const;
};

// The most runs a sweep may expand to.
constexpr std::size_t kMaxSweepRuns = 1000000;

// Parses and expands a sweep file, then validates it (ValidateSweep); every
// problem is an InputError naming the file, line and key.
SweepSpec LoadSweep(const std::string& path);

// Parses and expands sweep text named `path` (the base scenario is resolved
// beside it) without reading any other file.
SweepSpec ParseSweepText(const std::string& text, const std::string& path);

// Loads the base scenario, the base with the fixed overrides, and every run's
// scenario through the scenario loader, so that a sweep that starts has no
// run its input dooms. Throws the first InputError, naming the run.
void ValidateSweep(const SweepSpec& spec);

}  // namespace tethersim
