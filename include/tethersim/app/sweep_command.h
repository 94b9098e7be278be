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
  bool check = false;      // sweep --check: validate every run, estimate, print the cluster commands; run nothing
  int check_shards = 0;    // the shards --check writes its commands for (0: about 100 runs each, at most 1000)
  bool ignore_disk_space = false;   // run (or pass --check) even when the estimate exceeds the free space
};

// The runs at once (and validation threads): --jobs, or every core.
int SweepJobs(const SweepOptions& opt);

// "K/N" for --shard, strictly (digits, one slash, nothing else, 1 <= K <= N);
// throws InputError otherwise.
void ParseShard(const std::string& text, int* k, int* n);

// Exit status: 0 all runs done (failed runs are rows with their error),
// 130 interrupted. Bad input (the sweep file, the base scenario, any run's
// overrides, the options, a damaged sweep folder) throws InputError before
// anything is written.
int SweepCommand(const SweepOptions& opt);

// sweep --check: parses the sweep file and validates every run's scenario
// (what a shard leaves to this, checking only its own runs), then prints the
// run count, the output and CPU time estimated (the CPU from two short runs
// of run 0), the free space, and the Slurm and GNU parallel command lines
// for opt.check_shards shards. Exit 0, or 2 (InputError) for bad input or
// an estimate the free space cannot hold (unless opt.ignore_disk_space).
int SweepCheckCommand(const SweepOptions& opt);

// Merges the run folders of shard sweeps (the same sweep file) into
// out_dir/results.csv, identical to a single-machine sweep's. A damaged or
// foreign folder throws InputError before anything is written.
int SweepMergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

}  // namespace tethersim
