// One run of a sweep as its own `tethersim run` process: its command line
// and its start (the child dies with the sweep; its stderr goes to a file).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tethersim/scenario/sweep_spec.h"

namespace tethersim {

// The arguments after the binary: run [base --as user_base] --quiet --out
// out_dir, then --set for each of the run's overrides and of extra (last,
// so they win).
std::vector<std::string> SweepRunArguments(const SweepSpec& spec, const SweepRunSpec& run, const std::string& base,
                                           const std::string& user_base, const std::filesystem::path& out_dir,
                                           const std::vector<std::string>& extra = {});

// Starts exe with args, stdout to /dev/null and stderr into a new file
// stderr_file; the child is killed when this process dies. Returns its pid,
// or -1 if it cannot be started.
pid_t SpawnRun(const std::string& exe, const std::vector<std::string>& args, const std::filesystem::path& stderr_file);

// a as one shell word: in single quotes, each ' written as '\''.
std::string ShellQuoted(const std::string& a);

}  // namespace tethersim
