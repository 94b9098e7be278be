// tethersim: tethered millirobot manipulation, simulated headless.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "tethersim/app/run_command.h"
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

  auto* schema_cmd = app.add_subcommand("schema", "print every scenario key as a Markdown table");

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
  if (quiet) {
    run.progress = false;
    spdlog::set_level(spdlog::level::warn);
  }
  return tethersim::RunCommand(run);
}
