// The tethersim binary as a user runs it: exit statuses, what is (not)
// written, and byte-identical output for the same scenario.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "test_files.h"

namespace {

namespace fs = std::filesystem;
using tethersim::testing::Slurp;

struct Result {
  int status;
  std::string err;
};

Result Tethersim(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / ("tethersim_cli_err_" + std::to_string(::getpid()));
  const std::string cmd = std::string(TETHERSIM_BINARY) + " " + args + " >/dev/null 2>" + err.string();
  const int raw = std::system(cmd.c_str());
  std::string text = Slurp(err);
  fs::remove(err);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, text};
}

fs::path FreshDir(const std::string& name) { return tethersim::testing::FreshTempDir("cli", name); }

// A scene with every kind of tether end: a driving robot, a fixed point, a
// path, a force.
const char* const kEveryEndScene = R"(
name: every_end
duration_s: 1.0
control: {enabled: false}
robots:
  - {name: a, x_m: -0.75, heading_rad: 3.14159, drive: {mode: velocity, wheel_speed_rad_s: 1.5}}
tethers:
  - {name: t1, length_m: 0.7419, block_point_m: [-0.15, 0, 0.25], end: {type: robot, robot: a}}
  - {name: t2, length_m: 0.6, block_point_m: [0.15, 0, 0.25], end: {type: fixed, point_m: [0.6, 0, 0.4]}}
  - {name: t3, length_m: 0.6, block_point_m: [0.15, 0.1, 0.25], end: {type: path, path: [[0, 0.6, 0.1, 0.4], [1, 0.62, 0.1, 0.4]]}}
  - {name: t4, length_m: 0.6, block_point_m: [0.15, -0.1, 0.25], end: {type: force, force_N: [0.3, 0, 0.1], point_m: [0.6, -0.1, 0.4], ramp_s: 0.5}}
)";

TEST(Cli, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const fs::path bad = FreshDir("bad_yaml");
  fs::create_directories(bad);
  {
    std::ofstream(bad / "typo.yaml") << "block:\n  mass_kgg: 1\n";
  }
  const fs::path out = FreshDir("bad_out");
  const std::string src = std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/default.yaml";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(bad / "typo.yaml").string(), "typo.yaml:2:3: block.mass_kgg: unknown key"},
      {(bad / "missing.yaml").string(), "missing.yaml: cannot open"},
      {src + " --set block.mass_kg=-1", "block.mass_kg: must be > 0 (got -1)"},
      {src + " --set tether.links=0", "tether.links: must be >= 1 (got 0)"},
      {src + " --set solver.time_step_s=0", "solver.time_step_s: must be >= 1e-06"},
      {src + " --set tethers.0.end.robot=robot9", "no robot named 'robot9'"},
      {src + " --set block.mass_kg", "expected key.path=value"},
  };
  for (const auto& [args, expect] : cases) {
    const Result r = Tethersim("run " + args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(expect), std::string::npos) << args << " said: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << "output written for " << args;
  }
  EXPECT_EQ(Tethersim("run --no-such-flag").status, 2);
  fs::remove_all(bad);
}

TEST(Cli, SameScenarioGivesIdenticalBytes) {
  const fs::path a = FreshDir("det_a"), b = FreshDir("det_b");
  const std::string args = " --set duration_s=1.5 --set sensor.noise_std_N=0.01 --quiet --out ";
  ASSERT_EQ(Tethersim("run" + args + a.string()).status, 0);
  ASSERT_EQ(Tethersim("run" + args + b.string()).status, 0);
  const std::string ca = Slurp(a / "timeseries.csv");
  ASSERT_GT(ca.size(), 1000u);
  EXPECT_EQ(ca, Slurp(b / "timeseries.csv"));
  EXPECT_NE(ca.find("time_s,block_x_m"), std::string::npos);
  EXPECT_NE(Slurp(a / "summary.json").find("\"complete\": true"), std::string::npos);
  // A different seed changes the noisy sensor columns.
  const fs::path c = FreshDir("det_c");
  ASSERT_EQ(Tethersim("run" + args + c.string() + " --set seed=2").status, 0);
  EXPECT_NE(ca, Slurp(c / "timeseries.csv"));
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

// plan-attachments writes a scenario that loads and whose task is feasible,
// the same bytes twice; with no feasible set it exits 4 and writes nothing.
// A coarse grid keeps it short (docs/planning.md).
TEST(Cli, PlanAttachmentsWritesAFeasibleScenarioOrNothing) {
  const fs::path d = FreshDir("plan");
  fs::create_directories(d);
  const std::string scene = std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/plan/turn_two_velocity.yaml";
  const std::string coarse = " --set plan.surface_spacing_m=0.1 --set plan.azimuths=8 --set plan.robot_distance_steps=1";
  EXPECT_EQ(Tethersim("analyze " + scene).status, 4);   // the naive set cannot turn the block
  const fs::path a = d / "a.yaml", b = d / "b.yaml";
  ASSERT_EQ(Tethersim("plan-attachments " + scene + coarse + " --out " + a.string()).status, 0);
  ASSERT_EQ(Tethersim("plan-attachments " + scene + coarse + " --out " + b.string()).status, 0);
  const std::string text = Slurp(a);
  EXPECT_EQ(text, Slurp(b));
  EXPECT_EQ(text.rfind("# Planned by `tethersim plan-attachments`", 0), 0u) << text.substr(0, 200);
  EXPECT_NE(text.find("name: \"turn_two_velocity_planned\""), std::string::npos);
  EXPECT_EQ(Tethersim("analyze " + a.string()).status, 0);   // loads, and its task is feasible
  // Four robots' pull cannot turn a 5 kg block: nothing is written.
  const fs::path c = d / "c.yaml";
  EXPECT_EQ(Tethersim("plan-attachments " + scene + coarse + " --set block.mass_kg=5 --set plan.robots=4 --out " + c.string()).status, 4);
  EXPECT_FALSE(fs::exists(c));
  // No attachment high enough: nothing is written either.
  EXPECT_EQ(Tethersim("plan-attachments " + scene + coarse + " --set plan.min_height_m=10 --out " + c.string()).status, 4);
  EXPECT_FALSE(fs::exists(c));
  fs::remove_all(d);
}

// Each run folder holds resolved_scenario.yaml; running it repeats the run's
// timeseries.csv byte for byte: a scene with every kind of tether end (a
// driving robot, a fixed point, a path, a force), overrides and noise, and
// the paper's controlled scene with per-robot tracker overrides.
TEST(Cli, ResolvedScenarioRepeatsTheRunByteForByte) {
  const fs::path work = FreshDir("resolved");
  fs::create_directories(work);
  std::ofstream(work / "every_end.yaml") << kEveryEndScene;
  const std::vector<std::pair<std::string, std::string>> runs = {
      {(work / "every_end.yaml").string(), " --set sensor.noise_std_N=0.013 --set seed=7 --set block.mass_kg=0.1234567"},
      {std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/paper/rotate_translate_05_torque.yaml",
       " --set duration_s=1.2 --set control.tracker.kp_N_m_N=0.0061 --set robots.1.tracker.kd_N_m_s_N=0.00071"},
  };
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const fs::path a = work / ("a" + std::to_string(i)), b = work / ("b" + std::to_string(i)), c = work / ("c" + std::to_string(i));
    ASSERT_EQ(Tethersim("run " + runs[i].first + runs[i].second + " --quiet --out " + a.string()).status, 0);
    ASSERT_TRUE(fs::exists(a / "resolved_scenario.yaml"));
    ASSERT_EQ(Tethersim("run " + (a / "resolved_scenario.yaml").string() + " --quiet --out " + b.string()).status, 0);
    const std::string ta = Slurp(a / "timeseries.csv");
    ASSERT_GT(ta.size(), 1000u);
    EXPECT_EQ(ta, Slurp(b / "timeseries.csv")) << runs[i].first;
    // Its own resolved scenario differs only in the comment naming its source.
    const auto body = [](const std::string& t) { return t.substr(t.find("\nname:")); };
    EXPECT_EQ(body(Slurp(a / "resolved_scenario.yaml")), body(Slurp(b / "resolved_scenario.yaml")));
    // Without the overrides the run differs: the resolved file carried them.
    const std::string first_set = runs[i].second.substr(0, runs[i].second.find(" --set", 1));
    ASSERT_EQ(Tethersim("run " + runs[i].first + (i == 1 ? first_set : "") + " --quiet --out " + c.string()).status, 0);
    EXPECT_NE(ta, Slurp(c / "timeseries.csv")) << runs[i].first;
  }
  fs::remove_all(work);
}

// A run folder carries what it needs to re-run: its mesh is copied in and
// named relative to resolved_scenario.yaml, so the folder moved elsewhere
// (another machine) repeats the run byte for byte.
TEST(Cli, AMovedRunFolderRepeatsItsRun) {
  const fs::path work = FreshDir("moved");
  fs::create_directories(work);
  const fs::path first = work / "first", moved = work / "elsewhere" / "moved", again = work / "again";
  const std::string scenario = std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/shapes/l_turn_torque.yaml";
  ASSERT_EQ(Tethersim("run " + scenario + " --set duration_s=0.3 --quiet --out " + first.string()).status, 0);
  ASSERT_TRUE(fs::exists(first / "block_mesh.obj"));
  EXPECT_EQ(Slurp(first / "block_mesh.obj"), Slurp(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/meshes/l_block.obj"));
  const std::string resolved = Slurp(first / "resolved_scenario.yaml");
  EXPECT_NE(resolved.find("  mesh_file: \"block_mesh.obj\"\n"), std::string::npos) << resolved;
  // Only the comment at the top names where the run came from.
  EXPECT_EQ(resolved.substr(resolved.find("\nname:")).find(TETHERSIM_SOURCE_DIR), std::string::npos) << resolved;
  fs::create_directories(moved.parent_path());
  fs::rename(first, moved);
  ASSERT_EQ(Tethersim("run " + (moved / "resolved_scenario.yaml").string() + " --quiet --out " + again.string()).status, 0);
  const std::string a = Slurp(moved / "timeseries.csv");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, Slurp(again / "timeseries.csv"));
  fs::remove_all(work);
}

// `view` takes every kind of run folder tethersim writes: each shape, every
// end type, winches on the ground and on a robot, no control, a run that
// stopped early, links, a tether named as a robot, compressed tables (whole
// and partial), and a folder run into
// again without the links it had.
TEST(Cli, ViewReadsEveryKindOfRunFolderTethersimWrites) {
  const fs::path work = FreshDir("view_kinds");
  fs::create_directories(work);
  const std::string src = std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/";
  std::ofstream(work / "every_end.yaml") << kEveryEndScene;
  const std::string short_run = " --quiet --set duration_s=0.1";
  const std::vector<std::pair<std::string, int>> runs = {
      {"--set output.tether_links=true" + short_run, 0},
      {src + "shapes/cylinder_roll_velocity.yaml" + short_run, 0},
      {src + "shapes/l_turn_torque.yaml" + short_run + " --set output.tether_links=true", 0},
      {src + "winch/hoist.yaml" + short_run, 0},
      {src + "winch/robot_reel.yaml" + short_run + " --set output.tether_links=true", 0},
      {(work / "every_end.yaml").string() + short_run, 0},
      {src + "passive.yaml" + short_run, 0},
      {"--set tethers.0.name=robot1" + short_run, 0},
      {src + "statics/friction_onset.yaml --quiet --set tethers.0.end.force_N=[1e6,0,0] --set tethers.0.end.ramp_s=0", 3},
      {"--set output.tether_links=true --set output.compress=true" + short_run, 0},
      {src + "statics/friction_onset.yaml --quiet --set tethers.0.end.force_N=[1e6,0,0] --set tethers.0.end.ramp_s=0 "
             "--set output.compress=true", 3},
  };
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const fs::path dir = work / ("run" + std::to_string(i));
    const Result r = Tethersim("run " + runs[i].first + " --out " + dir.string());
    ASSERT_EQ(r.status, runs[i].second) << runs[i].first << ": " << r.err;
    const Result v = Tethersim("view " + dir.string());
    EXPECT_EQ(v.status, 0) << runs[i].first << ": " << v.err;
    EXPECT_TRUE(fs::exists(dir / "replay.html")) << runs[i].first;
  }
  // The first folder run into again without links: the old links go, and the
  // old page with them until `view` writes the new one.
  const fs::path first = work / "run0";
  ASSERT_TRUE(fs::exists(first / "tether_links.csv"));
  std::ofstream(first / ".timeseries.csv.tmp-1") << "a killed run's";   // pid 1 is never a run's
  std::ofstream(first / "block_mesh.stl") << "an earlier run's mesh";
  ASSERT_EQ(Tethersim("run --quiet --set duration_s=0.2 --out " + first.string()).status, 0);
  EXPECT_FALSE(fs::exists(first / "tether_links.csv"));
  EXPECT_FALSE(fs::exists(first / "replay.html"));
  EXPECT_FALSE(fs::exists(first / ".timeseries.csv.tmp-1"));
  EXPECT_FALSE(fs::exists(first / "block_mesh.stl"));
  const Result v = Tethersim("view " + first.string());
  EXPECT_EQ(v.status, 0) << v.err;
  fs::remove_all(work);
}

// The mesh file is read alone: a material library it names (here a FIFO,
// which would block an importer that opened it) is never opened, and the
// run's copy of the mesh is all its resolved scenario needs.
TEST(Cli, AMeshIsReadAloneNeverItsSideFiles) {
  const fs::path work = FreshDir("mesh_alone");
  fs::create_directories(work);
  std::ofstream(work / "l.obj") << "mtllib side.mtl\n"
                                << Slurp(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/meshes/l_block.obj");
  ASSERT_EQ(::mkfifo((work / "side.mtl").c_str(), 0644), 0);
  std::string scene = Slurp(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/shapes/l_turn_torque.yaml");
  const std::string from = "mesh_file: ../meshes/l_block.obj";
  ASSERT_NE(scene.find(from), std::string::npos);
  scene.replace(scene.find(from), from.size(), "mesh_file: l.obj");
  std::ofstream(work / "l.yaml") << scene;
  const Result r = Tethersim("run " + (work / "l.yaml").string() + " --quiet --set duration_s=0.05 --out " + (work / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Slurp(work / "out" / "block_mesh.obj"), Slurp(work / "l.obj"));
  fs::remove_all(work);
}

TEST(Cli, AStoppedRunsResolvedScenarioStopsTheSameWay) {
  const fs::path a = FreshDir("resolved_fault_a"), b = FreshDir("resolved_fault_b");
  const std::string scenario = std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/statics/friction_onset.yaml";
  const Result r = Tethersim("run " + scenario + " --set tethers.0.end.force_N=[1e6,0,0] --set tethers.0.end.ramp_s=0 --out " +
                             a.string());
  ASSERT_EQ(r.status, 3);
  const Result again = Tethersim("run " + (a / "resolved_scenario.yaml").string() + " --out " + b.string());
  EXPECT_EQ(again.status, 3);
  EXPECT_EQ(Slurp(a / "timeseries.partial.csv"), Slurp(b / "timeseries.partial.csv"));
  for (const auto& d : {a, b}) fs::remove_all(d);
}

TEST(Cli, VersionAndTheSummaryNameWhatBuiltThem) {
  const fs::path out = FreshDir("version");
  fs::create_directories(out);
  const std::string line_file = (out / "version.txt").string();
  ASSERT_EQ(std::system((std::string(TETHERSIM_BINARY) + " --version >" + line_file).c_str()), 0);
  const std::string line = Slurp(line_file);
  EXPECT_EQ(line.rfind("tethersim ", 0), 0u) << line;
  EXPECT_NE(line.find("Bullet 3."), std::string::npos) << line;
  ASSERT_EQ(Tethersim("run --set duration_s=0.05 --quiet --out " + (out / "run").string()).status, 0);
  const nlohmann::json b = nlohmann::json::parse(Slurp(out / "run" / "summary.json")).at("build");
  // The summary says the same as --version.
  EXPECT_NE(line.find("tethersim " + b.at("tethersim").get<std::string>() + " "), std::string::npos) << line;
  EXPECT_NE(line.find("Bullet " + b.at("bullet").get<std::string>() + " " + b.at("bullet_precision").get<std::string>()),
            std::string::npos) << line;
  EXPECT_NE(line.find(b.at("compiler").get<std::string>()), std::string::npos) << line;
  EXPECT_NE(line.find("GLPK " + b.at("glpk").get<std::string>() + ", CLP " + b.at("clp").get<std::string>()),
            std::string::npos) << line;
  EXPECT_EQ(b.at("glpk").get<std::string>().find_first_not_of("0123456789."), std::string::npos);
  EXPECT_EQ(b.at("clp").get<std::string>().find_first_not_of("0123456789."), std::string::npos);
  const std::string commit = b.at("commit").get<std::string>();
  if (!commit.empty()) {   // built from a git checkout: the 40-hex commit, "+" if the tree had changes
    EXPECT_GE(commit.size(), 40u) << commit;
    EXPECT_EQ(commit.find_first_not_of("0123456789abcdef+"), std::string::npos) << commit;
    EXPECT_NE(line.find(commit), std::string::npos) << line;
  }
  fs::remove_all(out);
}

TEST(Cli, BlowUpStopsWithStatusThreeAndKeepsAPartialCsv) {
  const fs::path out = FreshDir("blowup");
  // An absurd pull on a tether's free end: the chain is torn past the stretch limit.
  const std::string scenario = std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/statics/friction_onset.yaml";
  const Result r = Tethersim("run " + scenario + " --set tethers.0.end.force_N=[1e6,0,0] --set tethers.0.end.ramp_s=0 --out " +
                             out.string());
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("simulation stopped at t = "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(fs::exists(out / "timeseries.partial.csv"));
  const std::string summary = Slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"complete\": false"), std::string::npos);
  EXPECT_NE(summary.find("\"failure\""), std::string::npos);
  fs::remove_all(out);
}

TEST(Cli, EachKindOfBlowUpIsCaught) {
  const std::string src = std::string(TETHERSIM_SOURCE_DIR) + "/";
  const std::vector<std::pair<std::string, std::string>> cases = {
      // A huge time step.
      {"run " + src + "scenarios/passive.yaml --set solver.time_step_s=0.1 --set output.rate_hz=10 --set control.rate_hz=10 "
       "--set robots.0.drive.wheel_speed_rad_s=8",
       "tether1 stretch"},
      // An absurd gain, with the robot's limits lifted so that it can act on
      // it (and the stretch check off, so that the speed check is the one hit).
      {"run " + src + "scenarios/paper/rotate_velocity.yaml --set robots.0.tracker.step_gain_m_N=1000 "
       "--set robot.max_wheel_speed_rad_s=5000 --set robot.max_wheel_accel_rad_s2=1e6 "
       "--set robot.max_wheel_torque_N_m=100 --set duration_s=5 --set limits.max_stretch=100",
       "speed_m_s"},
      // An impossible geometry: the far end dragged 18 m away in 0.2 s.
      {"run " + src + "scenarios/statics/hanging.yaml --set tethers.0.end.type=path "
       "--set tethers.0.end.path=[[0,0,0,1.5],[0.2,0,0,20]]",
       "line stretch"},
  };
  for (const auto& [args, expect] : cases) {
    const fs::path out = FreshDir("blowup_kind");
    const Result r = Tethersim(args + " --out " + out.string());
    EXPECT_EQ(r.status, 3) << args << ": " << r.err;
    EXPECT_NE(r.err.find(expect), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("simulation stopped at t = "), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(out / "timeseries.partial.csv"));
    EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
    fs::remove_all(out);
  }
}

}  // namespace

namespace {

TEST(Cli, StopAfterSettledEndsTheRunOnceHeld) {
  // The -0.5 rad rotation settles in about 4 s; held 1 s (longer than the
  // settle hold of 0.5 s set here), the run ends there
  // instead of at duration_s.
  const fs::path out = FreshDir("settled");
  const std::string scenario = std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/paper/rotate_velocity.yaml";
  ASSERT_EQ(Tethersim("run " + scenario + " --quiet --set duration_s=30 --set control.stop_after_settled_s=1 --set control.settle_hold_s=0.5 --out " +
                      out.string()).status,
            0);
  const nlohmann::json s = nlohmann::json::parse(Slurp(out / "summary.json"));
  ASSERT_TRUE(s["control"]["converged"].get<bool>());
  const double settle = s["control"]["settle_time_s"].get<double>();
  EXPECT_GT(settle, 1.0);
  EXPECT_NEAR(s["simulated_s"].get<double>(), settle + 1.0, 0.011);   // the next control step at 100 Hz
  // The last row is the state the summary reports.
  const std::string csv = Slurp(out / "timeseries.csv");
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_NEAR(std::stod(last), s["simulated_s"].get<double>(), 1e-9);
  fs::remove_all(out);
}

}  // namespace
