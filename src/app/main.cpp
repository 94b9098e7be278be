// tethersim: tethered millirobot manipulation, simulated headless.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdio>
#include <exception>

#include "tethersim/app/analyze_command.h"
#include "tethersim/app/build_info.h"
#include "tethersim/app/plan_command.h"
#include "tethersim/app/run_command.h"
#include "tethersim/app/sweep_command.h"
#include "tethersim/app/view_command.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/schema.h"

namespace {

// Prints the one line of a failure: "tethersim: <what>".
int Fail(const std::string& what, int status) {
  std::fprintf(stderr, "tethersim: %s\n", tethersim::ShowValue(what, 800).c_str());
  return status;
}

// An option given as `--out ''`: an empty folder name is refused, not read as
// "the default".
void RejectEmpty(const CLI::Option* opt, const std::string& value) {
  if (opt->count() > 0 && value.empty())
    throw tethersim::InputError(tethersim::Origin{opt->get_name() + " ''", 0, 0}, "", "names no folder");
}

int Main(int argc, char** argv) {
  CLI::App app{"tethersim: small wheeled robots manipulating a block through tethers (Bullet, headless)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", tethersim::VersionLine(), "print tethersim's version, commit, Bullet's version and the compiler");
  spdlog::set_pattern("%v");

  tethersim::RunOptions run;
  bool quiet = false;
  auto* run_cmd = app.add_subcommand("run", "run a scenario headless; with no file, the embedded default");
  run_cmd->add_option("scenario", run.scenario_path, "scenario YAML file");
  // One value per --set, so that a scenario file after it stays the positional.
  run_cmd->add_option("--set", run.overrides, "override a key, e.g. --set block.mass_kg=0.2 (repeatable)")
      ->allow_extra_args(false);
  auto* run_out = run_cmd->add_option("--out", run.out_dir, "output folder (default: out/<scenario name>)");
  run_cmd->add_option("--as", run.scenario_as,
                      "read the scenario file as if it were this file: named so in messages, its relative paths "
                      "(block.mesh_file) resolved from this file's folder (a sweep's runs read its snapshot so)");
  run_cmd->add_flag("--quiet", quiet, "no progress and no closing line");
  run_cmd->add_flag("--view", run.view, "also write DIR/replay.html at the end (as `tethersim view DIR`)");

  tethersim::ViewOptions view;
  auto* view_cmd = app.add_subcommand("view", "write DIR/replay.html for a run folder, or DIR/index.html and replays for a sweep folder");
  view_cmd->add_option("dir", view.dir, "run or sweep folder")->required();
  view_cmd->add_option("--frame-rate", view.frame_rate_hz,
                       "frames per simulated second kept in the page, above 0 and at most 1000 (default 25)");
  view_cmd->add_option("--js-root", view.js_root, "where Debian's JavaScript packages are (default /usr/share/javascript)");

  auto* schema_cmd = app.add_subcommand("schema", "print every scenario key as a Markdown table");

  std::string analyze_path;
  std::vector<std::string> analyze_sets;
  auto* analyze_cmd = app.add_subcommand(
      "analyze", "which motions the tethers can produce from the scenario's start (exit 4 if its task cannot be done)");
  analyze_cmd->add_option("scenario", analyze_path, "scenario YAML file (default: the embedded default)");
  analyze_cmd->add_option("--set", analyze_sets, "override a key (repeatable)");

  tethersim::PlanOptions plan;
  auto* plan_cmd = app.add_subcommand(
      "plan-attachments",
      "propose tether attachment points and robot starts for the scenario's task, and write a scenario that runs it "
      "(exit 4 if no feasible set is found)");
  plan_cmd->add_option("scenario", plan.scenario_path, "scenario YAML file (default: the embedded default)");
  plan_cmd->add_option("--set", plan.overrides, "override a key, e.g. --set plan.robots=3 (repeatable)")
      ->allow_extra_args(false);
  auto* plan_out = plan_cmd->add_option("--out", plan.out_path, "the scenario file to write")->required();

  tethersim::SweepOptions sweep;
  std::string shard;
  auto* sweep_cmd = app.add_subcommand("sweep", "run every combination of a sweep file, in parallel, resumable");
  sweep_cmd->add_option("sweep", sweep.sweep_path, "sweep YAML file")->required();
  sweep_cmd->add_option("--jobs,-j", sweep.jobs, "runs at once, 1 to 4096 (default: all cores)")
      ->check(CLI::Range(0, 4096));
  auto* sweep_out = sweep_cmd->add_option("--out", sweep.out_dir, "sweep folder (default: out/sweeps/<name>)");
  sweep_cmd->add_option("--shard", shard, "K/N: run only the K-th of N disjoint slices");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  auto* merge_cmd = app.add_subcommand("sweep-merge", "merge shard folders of one sweep into one results.csv");
  merge_cmd->add_option("shards", merge_dirs, "shard sweep folders")->required();
  merge_cmd->add_option("--out", merge_out, "merged folder")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    return Fail(std::string(e.what()) + " (see --help)", 2);
  }
  if (*schema_cmd) {
    std::fputs(tethersim::SchemaMarkdown().c_str(), stdout);
    return 0;
  }
  if (*analyze_cmd) return tethersim::AnalyzeCommand(analyze_path, analyze_sets);
  if (*plan_cmd) {
    if (plan.out_path.empty())
      throw tethersim::InputError(tethersim::Origin{plan_out->get_name() + " ''", 0, 0}, "", "names no file");
    return tethersim::PlanCommand(plan);
  }
  if (*sweep_cmd) {
    RejectEmpty(sweep_out, sweep.out_dir);
    if (sweep_cmd->count("--shard") > 0) tethersim::ParseShard(shard, &sweep.shard_k, &sweep.shard_n);
    char self[4096];
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    sweep.self_exe = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string(argv[0]);
    return tethersim::SweepCommand(sweep);
  }
  if (*view_cmd) return tethersim::ViewCommand(view);
  if (*merge_cmd) return tethersim::SweepMergeCommand(merge_dirs, merge_out);
  RejectEmpty(run_out, run.out_dir);
  if (quiet) {
    run.progress = false;
    spdlog::set_level(spdlog::level::warn);
  }
  return tethersim::RunCommand(run);
}

}  // namespace

int main(int argc, char** argv) {
  // Bad input is exit 2; anything else that escapes is a one-line internal
  // error, exit 1 (outputs are committed only at the end, so none looks complete).
  try {
    return Main(argc, argv);
  } catch (const tethersim::InputError& e) {
    return Fail(e.what(), 2);
  } catch (const std::exception& e) {
    return Fail(std::string("internal error: ") + e.what(), 1);
  } catch (...) {
    return Fail("internal error: an unknown exception", 1);
  }
}
