// tethersim: tethered millirobot manipulation, simulated headless.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdio>

#include "tethersim/app/analyze_command.h"
#include "tethersim/app/run_command.h"
#include "tethersim/app/sweep_command.h"
#include "tethersim/app/view_command.h"
#include "tethersim/scenario/schema.h"

int main(int argc, char** argv) {
  CLI::App app{"tethersim: small wheeled robots manipulating a block through tethers (Bullet, headless)"};
  app.require_subcommand(1);
  spdlog::set_pattern("%v");

  tethersim::RunOptions run;
  bool quiet = false;
  auto* run_cmd = app.add_subcommand("run", "run a scenario headless; with no file, the embedded default");
  run_cmd->add_option("scenario", run.scenario_path, "scenario YAML file");
  run_cmd->add_option("--set", run.overrides, "override a key, e.g. --set block.mass_kg=0.2 (repeatable)");
  run_cmd->add_option("--out", run.out_dir, "output folder (default: out/<scenario name>)");
  run_cmd->add_flag("--quiet", quiet, "no progress and no closing line");
  run_cmd->add_flag("--view", run.view, "also write DIR/replay.html at the end (as `tethersim view DIR`)");

  tethersim::ViewOptions view;
  auto* view_cmd = app.add_subcommand("view", "write DIR/replay.html for a run folder, or DIR/index.html and replays for a sweep folder");
  view_cmd->add_option("dir", view.dir, "run or sweep folder")->required();
  view_cmd->add_option("--frame-rate", view.frame_rate_hz, "frames per simulated second kept in the page (default 25)")
      ->check(CLI::PositiveNumber);
  view_cmd->add_option("--js-root", view.js_root, "where Debian's JavaScript packages are (default /usr/share/javascript)");

  auto* schema_cmd = app.add_subcommand("schema", "print every scenario key as a Markdown table");

  std::string analyze_path;
  std::vector<std::string> analyze_sets;
  auto* analyze_cmd = app.add_subcommand(
      "analyze", "which motions the tethers can produce from the scenario's start (exit 4 if its task cannot be done)");
  analyze_cmd->add_option("scenario", analyze_path, "scenario YAML file (default: the embedded default)");
  analyze_cmd->add_option("--set", analyze_sets, "override a key (repeatable)");

  tethersim::SweepOptions sweep;
  std::string shard;
  auto* sweep_cmd = app.add_subcommand("sweep", "run every combination of a sweep file, in parallel, resumable");
  sweep_cmd->add_option("sweep", sweep.sweep_path, "sweep YAML file")->required();
  sweep_cmd->add_option("--jobs,-j", sweep.jobs, "runs at once (default: all cores)")->check(CLI::NonNegativeNumber);
  sweep_cmd->add_option("--out", sweep.out_dir, "sweep folder (default: out/sweeps/<name>)");
  sweep_cmd->add_option("--shard", shard, "K/N: run only the K-th of N disjoint slices");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  auto* merge_cmd = app.add_subcommand("sweep-merge", "merge shard folders of one sweep into one results.csv");
  merge_cmd->add_option("shards", merge_dirs, "shard sweep folders")->required();
  merge_cmd->add_option("--out", merge_out, "merged folder")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (*schema_cmd) {
    std::fputs(tethersim::SchemaMarkdown().c_str(), stdout);
    return 0;
  }
  if (*analyze_cmd) return tethersim::AnalyzeCommand(analyze_path, analyze_sets);
  if (*sweep_cmd) {
    if (!shard.empty()) {
      if (std::sscanf(shard.c_str(), "%d/%d", &sweep.shard_k, &sweep.shard_n) != 2) {
        std::fprintf(stderr, "tethersim: --shard %s: expected K/N, e.g. 2/4\n", shard.c_str());
        return 2;
      }
    }
    char self[4096];
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    sweep.self_exe = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string(argv[0]);
    return tethersim::SweepCommand(sweep);
  }
  if (*view_cmd) return tethersim::ViewCommand(view);
  if (*merge_cmd) return tethersim::SweepMergeCommand(merge_dirs, merge_out);
  if (quiet) {
    run.progress = false;
    spdlog::set_level(spdlog::level::warn);
  }
  return tethersim::RunCommand(run);
}
