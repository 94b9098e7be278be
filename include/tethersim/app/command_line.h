// The command line of `tethersim`: its subcommands and their options, parsed
// and checked before any work (every number finite and in its range, empty
// output names refused), then dispatched to the commands.
#pragma once

#include <string>
#include <vector>

#include "tethersim/app/plan_command.h"
#include "tethersim/app/run_command.h"
#include "tethersim/app/sweep_command.h"
#include "tethersim/app/view_command.h"

namespace tethersim {

enum class Subcommand { kRun, kView, kSchema, kAnalyze, kPlanAttachments, kSweep, kSweepMerge };

struct CommandLine {
  // Set when the command line is answered without running anything: --help
  // and --version (exit 0, the text for stdout), or a usage error (exit 2,
  // the one line for stderr, without "tethersim: ").
  bool answered = false;
  int exit_status = 0;
  std::string text;

  Subcommand command = Subcommand::kRun;
  bool quiet = false;
  RunOptions run;
  ViewOptions view;
  std::string analyze_path;
  std::vector<std::string> analyze_overrides;
  PlanOptions plan;
  SweepOptions sweep;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
};

// Parses argv (argv[0] the program). Throws InputError for an option's value
// that is out of its range; a malformed command line (an unknown option, a
// missing value) comes back answered with exit status 2.
CommandLine ParseCommandLine(int argc, const char* const* argv);

// Runs the parsed command; returns its exit status. self_exe is this binary
// (what a sweep starts for each run).
int RunCommandLine(CommandLine cl, const std::string& self_exe);

}  // namespace tethersim
