#include "tethersim/app/command_line.h"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <sstream>

#include "tethersim/app/analyze_command.h"
#include "tethersim/app/build_info.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/schema.h"

namespace tethersim {
namespace {

// An option given as `--out ''`: an empty name is refused, not read as "the
// default".
void RejectEmpty(const CLI::Option* opt, const std::string& value, const char* what) {
  if (opt->count() > 0 && value.empty()) throw InputError(Origin{opt->get_name() + " ''", 0, 0}, "", std::string("names no ") + what);
}

}  // namespace

CommandLine ParseCommandLine(int argc, const char* const* argv) {
  CommandLine cl;
  CLI::App app{"tethersim: small wheeled robots manipulating a block through tethers (Bullet, headless)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", VersionLine(), "print tethersim's version, commit, Bullet's version and the compiler");

  auto* run_cmd = app.add_subcommand("run", "run a scenario headless; with no file, the embedded default");
  auto* run_file = run_cmd->add_option("scenario", cl.run.scenario_path, "scenario YAML file");
  // One value per --set, so that a scenario file after it stays the positional.
  run_cmd->add_option("--set", cl.run.overrides, "override a key, e.g. --set block.mass_kg=0.2 (repeatable)")
      ->allow_extra_args(false);
  auto* run_out = run_cmd->add_option("--out", cl.run.out_dir, "output folder (default: out/<scenario name>)");
  run_cmd->add_option("--as", cl.run.scenario_as,
                      "read the scenario file as if it were this file: named so in messages, its relative paths "
                      "(block.mesh_file) resolved from this file's folder (a sweep's runs read its snapshot so)");
  run_cmd->add_flag("--quiet", cl.quiet, "no progress and no closing line");
  run_cmd->add_flag("--view", cl.run.view, "also write DIR/replay.html at the end (as `tethersim view DIR`)");

  auto* view_cmd = app.add_subcommand("view", "write DIR/replay.html for a run folder, or DIR/index.html and replays for a sweep folder");
  view_cmd->add_option("dir", cl.view.dir, "run or sweep folder")->required();
  view_cmd->add_option("--frame-rate", cl.view.frame_rate_hz,
                       "frames per simulated second kept in the page, above 0 and at most 1000 (default 25)");
  auto* js_root = view_cmd->add_option("--js-root", cl.view.js_root, "where Debian's JavaScript packages are (default /usr/share/javascript)");

  auto* schema_cmd = app.add_subcommand("schema", "print every scenario key as a Markdown table");

  auto* analyze_cmd = app.add_subcommand(
      "analyze", "which motions the tethers can produce from the scenario's start (exit 4 if its task cannot be done)");
  auto* analyze_file = analyze_cmd->add_option("scenario", cl.analyze_path, "scenario YAML file (default: the embedded default)");
  analyze_cmd->add_option("--set", cl.analyze_overrides, "override a key (repeatable)")->allow_extra_args(false);

  auto* plan_cmd = app.add_subcommand(
      "plan-attachments",
      "propose tether attachment points and robot starts for the scenario's task, and write a scenario that runs it "
      "(exit 4 if no feasible set is found)");
  auto* plan_file = plan_cmd->add_option("scenario", cl.plan.scenario_path, "scenario YAML file (default: the embedded default)");
  plan_cmd->add_option("--set", cl.plan.overrides, "override a key, e.g. --set plan.robots=3 (repeatable)")
      ->allow_extra_args(false);
  auto* plan_out = plan_cmd->add_option("--out", cl.plan.out_path, "the scenario file to write")->required();

  std::string shard;
  auto* sweep_cmd = app.add_subcommand("sweep", "run every combination of a sweep file, in parallel, resumable");
  sweep_cmd->add_option("sweep", cl.sweep.sweep_path, "sweep YAML file")->required();
  sweep_cmd->add_option("--jobs,-j", cl.sweep.jobs, "runs at once, 1 to 4096; 0 or none: all cores")
      ->check(CLI::Range(0, 4096));
  auto* sweep_out = sweep_cmd->add_option("--out", cl.sweep.out_dir, "sweep folder (default: out/sweeps/<name>)");
  sweep_cmd->add_option("--shard", shard, "K/N: run only the K-th of N disjoint slices");
  sweep_cmd->add_flag("--check", cl.sweep.check,
                      "validate every run, estimate the output and CPU time, print the Slurm and GNU parallel commands; run nothing");
  auto* shards_opt = sweep_cmd->add_option("--shards", cl.sweep.check_shards, "with --check: the shards to write the commands for")
      ->check(CLI::Range(1, 999999));
  sweep_cmd->add_flag("--ignore-disk-space", cl.sweep.ignore_disk_space,
                      "start (or pass --check) even when the estimated output exceeds the free space");

  auto* merge_cmd = app.add_subcommand("sweep-merge", "merge shard folders of one sweep into one results.csv");
  merge_cmd->add_option("shards", cl.merge_dirs, "shard sweep folders")->required();
  auto* merge_out = merge_cmd->add_option("--out", cl.merge_out, "merged folder")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    cl.answered = true;
    if (e.get_exit_code() == 0) {   // --help, --version
      std::ostringstream out, err;
      cl.exit_status = app.exit(e, out, err);
      cl.text = out.str() + err.str();
    } else {
      cl.exit_status = 2;
      cl.text = std::string(e.what()) + " (see --help)";
    }
    return cl;
  }
  if (*run_cmd) {
    cl.command = Subcommand::kRun;
    RejectEmpty(run_file, cl.run.scenario_path, "file");
    RejectEmpty(run_out, cl.run.out_dir, "folder");
    if (run_cmd->count("--as") > 0 && cl.run.scenario_as.empty()) throw InputError(Origin{"--as ''", 0, 0}, "", "names no file");
    if (cl.quiet) cl.run.progress = false;
  } else if (*view_cmd) {
    cl.command = Subcommand::kView;
    CheckFrameRate(cl.view.frame_rate_hz);
    RejectEmpty(js_root, cl.view.js_root, "folder");
  } else if (*schema_cmd) {
    cl.command = Subcommand::kSchema;
  } else if (*analyze_cmd) {
    cl.command = Subcommand::kAnalyze;
    RejectEmpty(analyze_file, cl.analyze_path, "file");
  } else if (*plan_cmd) {
    cl.command = Subcommand::kPlanAttachments;
    RejectEmpty(plan_file, cl.plan.scenario_path, "file");
    RejectEmpty(plan_out, cl.plan.out_path, "file");
  } else if (*sweep_cmd) {
    cl.command = Subcommand::kSweep;
    RejectEmpty(sweep_out, cl.sweep.out_dir, "folder");
    if (sweep_cmd->count("--shard") > 0) ParseShard(shard, &cl.sweep.shard_k, &cl.sweep.shard_n);
    if (cl.sweep.check && sweep_cmd->count("--shard") > 0)
      throw InputError(Origin{"--check", 0, 0}, "", "checks the whole sweep: it takes no --shard (use --shards N for the commands)");
    if (!cl.sweep.check && shards_opt->count() > 0)
      throw InputError(Origin{"--shards", 0, 0}, "", "only goes with --check");
  } else {
    cl.command = Subcommand::kSweepMerge;
    RejectEmpty(merge_out, cl.merge_out, "folder");
  }
  return cl;
}

int RunCommandLine(CommandLine cl, const std::string& self_exe) {
  switch (cl.command) {
    case Subcommand::kSchema:
      std::fputs(SchemaMarkdown().c_str(), stdout);
      return 0;
    case Subcommand::kAnalyze: return AnalyzeCommand(cl.analyze_path, cl.analyze_overrides);
    case Subcommand::kPlanAttachments: return PlanCommand(cl.plan);
    case Subcommand::kSweep:
      cl.sweep.self_exe = self_exe;
      return cl.sweep.check ? SweepCheckCommand(cl.sweep) : SweepCommand(cl.sweep);
    case Subcommand::kView: return ViewCommand(cl.view);
    case Subcommand::kSweepMerge: return SweepMergeCommand(cl.merge_dirs, cl.merge_out);
    case Subcommand::kRun:
      if (cl.quiet) spdlog::set_level(spdlog::level::warn);
      return RunCommand(cl.run);
  }
  return 1;
}

}  // namespace tethersim
