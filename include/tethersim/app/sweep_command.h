// `tethersim sweep`: every run of a sweep file as its own `tethersim run`
// process, in parallel, resumable, shardable; and `sweep-merge`.
#pragma once

#include <string>
#include <vector>

namespace tethersim {

struct SweepOptions {
  std::string sweep_path;
  std::string out_dir;     // empty: out/sweeps/<sweep name>
  int jobs = 0;            // 0: all cores
  int shard_k = 1;         // run the K-th of N disjoint slices (1-based)
  int shard_n = 1;
  bool progress = true;    // a bar on a terminal, else a line per run
  std::string self_exe;    // the tethersim binary that runs each run
};

// Exit status: 0 all runs done (failed runs are rows with their error),
// 2 bad sweep file or options (nothing written), 130 interrupted.
int SweepCommand(const SweepOptions& opt);

// Merges the run folders of shard sweeps (the same sweep file) into
// out_dir/results.csv, identical to a single-machine sweep's.
int SweepMergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

}  // namespace tethersim
