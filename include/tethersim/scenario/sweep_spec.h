// A parameter sweep: a base scenario and the --set overrides of each run,
// expanded from a sweep file (lists, ranges, products, zips, random samples).
#pragma once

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
  std::vector<std::string> keys;              // the varied key paths, in column order
  std::vector<SweepRunSpec> runs;

  // The overrides of one run: fixed, then its key=value pairs.
  std::vector<std::string> Overrides(const SweepRunSpec& run) const;
};

// Parses and expands a sweep file; every problem is an InputError naming the
// file, line and key. A value a run's scenario rejects is that run's error,
// found when it runs, not the sweep's.
SweepSpec LoadSweep(const std::string& path);

}  // namespace tethersim
