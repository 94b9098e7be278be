// `tethersim sweep` and `sweep-merge` as a user runs them: kill and resume,
// shards and merge, failed runs as rows, folders never silently reused.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "test_files.h"

namespace {

namespace fs = std::filesystem;

using tethersim::testing::Slurp;
fs::path Temp(const std::string& name) { return tethersim::testing::FreshTempDir("sweep", name); }

// results.csv without the wall-clock columns, which differ from run to run.
std::string Deterministic(const fs::path& csv) {
  std::stringstream in(Slurp(csv)), out;
  std::string line;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cell;
    std::stringstream ls(line);
    while (std::getline(ls, cell, ',')) f.push_back(cell);
    if (keep.empty())
      for (const auto& c : f) keep.push_back(c != "wall_s" && c != "real_time_factor");
    for (std::size_t i = 0; i < f.size(); ++i)
      if (i < keep.size() && keep[i]) out << f[i] << ",";
    out << "\n";
  }
  return out.str();
}

pid_t Start(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(TETHERSIM_BINARY));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::freopen("/dev/null", "w", stderr);
    ::execv(TETHERSIM_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int Tethersim(const std::vector<std::string>& args) { return Wait(Start(args)); }

// Waits (bounded) until the file exists.
bool AppearsWithin(const fs::path& p, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (fs::exists(p)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

fs::path WriteSweep(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  const fs::path p = dir / "sweep.yaml";
  std::ofstream(p) << text;
  return p;
}

const char* kSweep = R"(
name: test_sweep
set: ["duration_s=0.4"]
parameters:
  - key: block.mass_kg
    values: [0.1, 0.15, 0.2]
  - key: tether.links
    range: {start: 6, stop: 12, count: 3}
)";

TEST(Sweep, KilledSweepResumesToTheSameResults) {
  const fs::path work = Temp("kill");
  const fs::path spec = WriteSweep(work, kSweep);
  const fs::path ref = work / "reference", out = work / "killed";
  ASSERT_EQ(Tethersim({"sweep", spec.string(), "--jobs", "2", "--out", ref.string()}), 0);
  for (int sig : {SIGKILL, SIGINT}) {
    fs::remove_all(out);
    const pid_t pid = Start({"sweep", spec.string(), "--jobs", "1", "--out", out.string()});
    ASSERT_TRUE(AppearsWithin(out / "runs" / "run_0001" / "summary.json", 120)) << "no run finished";
    ::kill(pid, sig);
    const int code = Wait(pid);
    EXPECT_EQ(code, sig == SIGKILL ? 128 + SIGKILL : 130);
    EXPECT_FALSE(fs::exists(out / "results.csv")) << "an interrupted sweep wrote results.csv";
    int done = 0;
    for (const auto& e : fs::directory_iterator(out / "runs")) done += fs::exists(e.path() / "summary.json");
    EXPECT_LT(done, 9) << "the sweep finished before it was killed";
    ASSERT_EQ(Tethersim({"sweep", spec.string(), "--jobs", "2", "--out", out.string()}), 0);
    EXPECT_EQ(Deterministic(out / "results.csv"), Deterministic(ref / "results.csv"));
  }
  // A finished sweep run again does nothing.
  const auto before = fs::last_write_time(out / "runs" / "run_0000" / "summary.json");
  EXPECT_EQ(Tethersim({"sweep", spec.string(), "--out", out.string()}), 0);
  EXPECT_EQ(fs::last_write_time(out / "runs" / "run_0000" / "summary.json"), before);
  fs::remove_all(work);
}

// A sweep's run folder holds its resolved scenario (next to command.txt),
// with the run's values, and running it gives the run's timeseries.csv byte
// for byte.
TEST(Sweep, EachRunFolderRepeatsItsRun) {
  const fs::path work = Temp("resolved");
  const fs::path spec = WriteSweep(work, kSweep);
  ASSERT_EQ(Tethersim({"sweep", spec.string(), "--out", (work / "sweep").string()}), 0);
  const fs::path run = work / "sweep" / "runs" / "run_0005";
  ASSERT_TRUE(fs::exists(run / "command.txt"));
  ASSERT_TRUE(fs::exists(run / "resolved_scenario.yaml"));
  const std::string resolved = Slurp(run / "resolved_scenario.yaml");
  // Run 5: block mass 0.15 kg, 12 links.
  EXPECT_NE(resolved.find("\nblock:\n  shape: box\n  size_m: [0.3, 0.3, 0.5]  # m\n  mass_kg: 0.15  # kg\n"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("\ntether:\n  construction: multibody\n  links: 12\n"), std::string::npos) << resolved;
  ASSERT_EQ(Tethersim({"run", (run / "resolved_scenario.yaml").string(), "--quiet", "--out", (work / "again").string()}), 0);
  EXPECT_EQ(Slurp(run / "timeseries.csv"), Slurp(work / "again" / "timeseries.csv"));
  fs::remove_all(work);
}

// A sweep's base scenario names its mesh relative to itself; the runs read
// the sweep folder's snapshot as the user's file, so the mesh is found and a
// run's error names the file the user wrote, not the snapshot.
TEST(Sweep, RelativePathsResolveAgainstTheUsersFile) {
  const fs::path work = Temp("relative");
  fs::create_directories(work / "scenes" / "meshes");
  fs::copy_file(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/meshes/l_block.obj", work / "scenes" / "meshes" / "l.obj");
  std::string base = Slurp(std::string(TETHERSIM_SOURCE_DIR) + "/scenarios/shapes/l_turn_torque.yaml");
  const std::string from = "mesh_file: ../meshes/l_block.obj", to = "mesh_file: meshes/l.obj";
  ASSERT_NE(base.find(from), std::string::npos);
  base.replace(base.find(from), from.size(), to);
  std::ofstream(work / "scenes" / "l.yaml") << base;
  const fs::path spec = WriteSweep(work / "sweeps", R"(
name: relative
scenario: ../scenes/l.yaml
set: ["duration_s=0.05"]
parameters:
  - key: block.mass_kg
    values: [0.5, 0.6]
)");
  const fs::path out = work / "o'ut";   // a quote in the path: command.txt still re-runs
  ASSERT_EQ(Tethersim({"sweep", spec.string(), "--out", out.string(), "--jobs", "2"}), 0);
  const std::string results = Slurp(out / "results.csv");
  EXPECT_NE(results.find("\nrun_0000,0.5,ok,"), std::string::npos) << results;
  EXPECT_NE(results.find("\nrun_0001,0.6,ok,"), std::string::npos) << results;
  const std::string command = Slurp(out / "runs" / "run_0000" / "command.txt");
  EXPECT_NE(command.find("'--as' '" + fs::absolute(work / "scenes" / "l.yaml").lexically_normal().string() + "'"), std::string::npos)
      << command;
  const std::string series = Slurp(out / "runs" / "run_0000" / "timeseries.csv");
  ASSERT_EQ(std::system(("sh \"" + (out / "runs" / "run_0000" / "command.txt").string() + "\" 2>/dev/null").c_str()), 0);
  EXPECT_EQ(Slurp(out / "runs" / "run_0000" / "timeseries.csv"), series);
  const std::string summary = Slurp(out / "runs" / "run_0000" / "summary.json");
  EXPECT_NE(summary.find("\"source\": \"" + fs::absolute(work / "scenes" / "l.yaml").lexically_normal().string() + "\""),
            std::string::npos) << summary.substr(0, 300);
  // A mesh named in the sweep file is relative to the sweep file too; the
  // row shows the value as written.
  const fs::path spec2 = WriteSweep(work / "other", R"(
name: relative_values
scenario: ../scenes/l.yaml
set: ["duration_s=0.05"]
parameters:
  - key: block.mesh_file
    values: [../scenes/meshes/l.obj]
)");
  ASSERT_EQ(Tethersim({"sweep", spec2.string(), "--out", (work / "out2").string()}), 0);
  const std::string results2 = Slurp(work / "out2" / "results.csv");
  EXPECT_NE(results2.find("\nrun_0000,../scenes/meshes/l.obj,ok,"), std::string::npos) << results2;
  // A run that refuses its scenario (here the snapshot damaged before a
  // resume) is an error row naming the user's file, not the snapshot.
  fs::remove(out / "runs" / "run_0001" / "summary.json");
  std::ofstream(out / "base_scenario.yaml", std::ios::app) << "bogus_key: 1\n";
  ASSERT_EQ(Tethersim({"sweep", spec.string(), "--out", out.string()}), 0);
  const std::string rows = Slurp(out / "results.csv");
  const std::string user_file = fs::absolute(work / "scenes" / "l.yaml").lexically_normal().string();
  EXPECT_NE(rows.find("\nrun_0001,0.6,error,tethersim: " + user_file + ":"), std::string::npos) << rows;
  EXPECT_NE(rows.find(": bogus_key: unknown key"), std::string::npos) << rows;
  EXPECT_EQ(rows.find("base_scenario.yaml"), std::string::npos) << rows;
  fs::remove_all(work);
}

TEST(Sweep, ShardsMergeToTheSingleMachineResults) {
  const fs::path work = Temp("shard");
  const fs::path spec = WriteSweep(work, kSweep);
  ASSERT_EQ(Tethersim({"sweep", spec.string(), "--out", (work / "all").string()}), 0);
  for (const char* k : {"1/3", "2/3", "3/3"})
    ASSERT_EQ(Tethersim({"sweep", spec.string(), "--shard", k, "--out", (work / (std::string("s") + k[0])).string()}), 0);
  ASSERT_EQ(Tethersim({"sweep-merge", (work / "s1").string(), (work / "s2").string(), (work / "s3").string(), "--out",
                 (work / "merged").string()}),
            0);
  EXPECT_EQ(Deterministic(work / "merged" / "results.csv"), Deterministic(work / "all" / "results.csv"));
  // The merged folder (results.csv, no runs/) is viewed as an index.
  ASSERT_EQ(Tethersim({"view", (work / "merged").string()}), 0);
  EXPECT_TRUE(fs::exists(work / "merged" / "index.html"));
  // Shard 1/3 alone holds runs 0, 3, 6.
  const std::string s1 = Slurp(work / "s1" / "results.csv");
  EXPECT_NE(s1.find("run_0003"), std::string::npos);
  EXPECT_EQ(s1.find("run_0001"), std::string::npos);
  fs::remove_all(work);
}

TEST(Sweep, FailedRunsAreRowsAndFoldersAreNotReused) {
  const fs::path work = Temp("fail");
  const char* runs = R"(
name: failing
set: ["control.enabled=false", "duration_s=0.3", "output.rate_hz=5", "robots.0.drive.wheel_speed_rad_s=8"]
parameters:
  - key: block.mass_kg
    values: [0.1, MASS]
  - key: solver.time_step_s
    values: [0.001, 0.1]
)";
  auto with_mass = [&](const std::string& mass) {
    std::string text = runs;
    text.replace(text.find("MASS"), 4, mass);
    return text;
  };
  const fs::path spec = WriteSweep(work, with_mass("0.12"));
  ASSERT_EQ(Tethersim({"sweep", spec.string(), "--out", (work / "out").string()}), 0);
  const std::string csv = Slurp(work / "out" / "results.csv");
  EXPECT_NE(csv.find("run_0000,0.1,0.001,ok"), std::string::npos) << csv;
  EXPECT_NE(csv.find("run_0001,0.1,0.1,failed,simulation stopped"), std::string::npos) << csv;
  EXPECT_NE(csv.find("run_0002,0.12,0.001,ok"), std::string::npos) << csv;
  // A run whose input the scenario loader rejects stops the whole sweep
  // before it starts: only failures while simulating are rows.
  const fs::path rejected = WriteSweep(work / "rejected", with_mass("-1"));
  EXPECT_EQ(Tethersim({"sweep", rejected.string(), "--out", (work / "rejected_out").string()}), 2);
  EXPECT_FALSE(fs::exists(work / "rejected_out"));
  // Another sweep into the same folder is refused.
  const fs::path other = WriteSweep(work / "other", kSweep);
  EXPECT_EQ(Tethersim({"sweep", other.string(), "--out", (work / "out").string()}), 2);
  // A bad sweep file is refused before anything is written.
  const fs::path bad = WriteSweep(work / "bad", "parameters:\n  - {key: block.mass_kgg, values: [1]}\n");
  EXPECT_EQ(Tethersim({"sweep", bad.string(), "--out", (work / "bad_out").string()}), 2);
  EXPECT_FALSE(fs::exists(work / "bad_out"));
  fs::remove_all(work);
}

TEST(Sweep, LongValuesReachTheRunsWhole) {
  const fs::path work = Temp("long");
  const std::string size = "[0.300000000000000000001, 0.300000000000000000001, 0.500000000000000000001]";
  const fs::path spec = WriteSweep(work, "name: long\nset: [\"duration_s=0.01\"]\nparameters:\n  - key: block.size_m\n    values: [" +
                                             size + "]\n");
  ASSERT_EQ(Tethersim({"sweep", spec.string(), "--out", (work / "out").string()}), 0);
  EXPECT_NE(Slurp(work / "out" / "runs" / "run_0000" / "command.txt").find("block.size_m=" + size), std::string::npos);
  fs::remove_all(work);
}

// The command's stdout and exit status (stderr dropped).
std::string Stdout(const std::vector<std::string>& args, int* status) {
  std::string cmd = TETHERSIM_BINARY;
  for (const std::string& a : args) {
    cmd += " '";
    for (char c : a) cmd += c == '\'' ? std::string("'\\''") : std::string(1, c);
    cmd += "'";
  }
  FILE* p = ::popen((cmd + " 2>/dev/null").c_str(), "r");
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int st = ::pclose(p);
  *status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

const char* kNineRuns = R"(
name: nine
set: ["duration_s=0.02"]
parameters:
  - key: block.mass_kg
    values: [0.1, MASS, 0.2]
  - key: block.ground_mu
    values: [0.3, 0.5, 0.7]
)";

std::string NineRuns(const std::string& mass) {
  std::string text = kNineRuns;
  return text.replace(text.find("MASS"), 4, mass);
}

// A shard expands, validates and records only its own runs: a run its input
// dooms stops the shards that hold it and `sweep --check`, not the others.
TEST(Sweep, AShardValidatesAndRecordsOnlyItsOwnRuns) {
  const fs::path work = Temp("own_runs");
  const fs::path spec = WriteSweep(work, NineRuns("-1"));   // runs 3, 4, 5 have a negative mass
  // Shard 1/3 holds runs 0, 3, 6: run 3 is refused before anything is written.
  EXPECT_EQ(Tethersim({"sweep", spec.string(), "--shard", "1/3", "--out", (work / "s1").string()}), 2);
  EXPECT_FALSE(fs::exists(work / "s1"));
  // Shard 1/9 holds run 0 only, which is fine.
  ASSERT_EQ(Tethersim({"sweep", spec.string(), "--shard", "1/9", "--out", (work / "s19").string()}), 0);
  const std::string plan = Slurp(work / "s19" / "plan.json");
  EXPECT_NE(plan.find("\"run_count\":9"), std::string::npos) << plan;
  EXPECT_NE(plan.find("\"shard\":{\"k\":1,\"n\":9}"), std::string::npos) << plan;
  EXPECT_NE(plan.find("run_0000"), std::string::npos);
  EXPECT_EQ(plan.find("run_0001"), std::string::npos) << "a shard's plan lists another shard's run";
  int status = 0;
  const std::string check = Stdout({"sweep", spec.string(), "--check", "--out", (work / "checked").string()}, &status);
  EXPECT_EQ(status, 2);
  EXPECT_FALSE(fs::exists(work / "checked"));
  // The error names the first doomed run, whatever order the threads took.
  const fs::path err = work / "check_err.txt";
  EXPECT_EQ(WEXITSTATUS(std::system((std::string(TETHERSIM_BINARY) + " sweep '" + spec.string() + "' --check --jobs 2 --out '" +
                                     (work / "checked").string() + "' 2>'" + err.string() + "' >/dev/null").c_str())),
            2);
  EXPECT_NE(Slurp(err).find("(in run_0003: "), std::string::npos) << Slurp(err);
  fs::remove_all(work);
}

// `sweep --check` of a valid sweep: the count, the estimates, and the cluster
// command lines for the shards asked for; running those shards and the merge
// gives the single-machine sweep's results.
TEST(Sweep, CheckPrintsTheCountTheEstimatesAndTheCommands) {
  const fs::path work = Temp("check");
  const fs::path spec = WriteSweep(work, NineRuns("0.15"));
  int status = 0;
  const std::string out = Stdout({"sweep", spec.string(), "--check", "--shards", "4", "--out", (work / "out").string()}, &status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_FALSE(fs::exists(work / "out")) << "--check wrote the sweep folder";
  EXPECT_NE(out.find(": 9 runs of 2 varied keys; every run's scenario is valid"), std::string::npos) << out;
  EXPECT_NE(out.find("output (estimated): "), std::string::npos) << out;
  EXPECT_NE(out.find("CPU time (estimated): "), std::string::npos) << out;
  EXPECT_NE(out.find("as 4 shards of up to 3 runs"), std::string::npos) << out;
  EXPECT_NE(out.find("sbatch --array=1-4%100 "), std::string::npos) << out;
  EXPECT_NE(out.find("--shard {}/4 --jobs 1 --out "), std::string::npos) << out;
  EXPECT_NE(out.find(" sweep-merge "), std::string::npos) << out;
  // --shards goes with --check only, --check takes no --shard.
  EXPECT_EQ(Tethersim({"sweep", spec.string(), "--shards", "4", "--out", (work / "x").string()}), 2);
  EXPECT_EQ(Tethersim({"sweep", spec.string(), "--check", "--shard", "1/2"}), 2);
  fs::remove_all(work);
}

// An estimate the free space cannot hold is refused before anything is
// written, with --check too; --ignore-disk-space lets --check pass.
TEST(Sweep, OutputTheDiskCannotHoldIsRefused) {
  const fs::path work = Temp("disk");
  // 100 runs of 10^6 s at 1 kHz: about 4 x 10^14 bytes, far beyond any disk here.
  const fs::path spec = WriteSweep(work, "name: huge\nset: [\"duration_s=1000000\", \"output.rate_hz=1000\"]\n"
                                         "parameters:\n  - key: block.mass_kg\n    range: {start: 0.1, stop: 0.2, count: 100}\n");
  const fs::path err = work / "err.txt";
  const std::string cmd = std::string(TETHERSIM_BINARY) + " sweep '" + spec.string() + "' --out '" + (work / "out").string() + "'";
  EXPECT_EQ(WEXITSTATUS(std::system((cmd + " 2>'" + err.string() + "'").c_str())), 2);
  EXPECT_NE(Slurp(err).find("estimated output, "), std::string::npos) << Slurp(err);
  EXPECT_NE(Slurp(err).find(" free there"), std::string::npos) << Slurp(err);
  EXPECT_FALSE(fs::exists(work / "out"));
  EXPECT_EQ(WEXITSTATUS(std::system((cmd + " --check >/dev/null 2>&1").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((cmd + " --check --ignore-disk-space >/dev/null 2>&1").c_str())), 0);
  EXPECT_FALSE(fs::exists(work / "out"));
  fs::remove_all(work);
}

// sweep-merge takes every shard once, of one sweep, with the sweep file's
// values; runs of shards it is not given are rows that say missing.
TEST(Sweep, MergeTakesEachShardOnceWithTheSweepsValues) {
  const fs::path work = Temp("merge_shards");
  const fs::path spec = WriteSweep(work, NineRuns("0.15"));
  for (const char* k : {"1/3", "2/3"})
    ASSERT_EQ(Tethersim({"sweep", spec.string(), "--shard", k, "--out", (work / (std::string("s") + k[0])).string()}), 0);
  ASSERT_EQ(Tethersim({"sweep-merge", (work / "s1").string(), (work / "s2").string(), "--out", (work / "m").string()}), 0);
  const std::string csv = Slurp(work / "m" / "results.csv");
  EXPECT_NE(csv.find("run_0002,0.1,0.7,missing"), std::string::npos) << csv;
  EXPECT_NE(csv.find("run_0008,0.2,0.7,missing"), std::string::npos) << csv;
  EXPECT_NE(csv.find("run_0004,0.15,0.5,ok"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10);
  // The same shard twice.
  fs::copy(work / "s1", work / "s1_copy", fs::copy_options::recursive);
  EXPECT_EQ(Tethersim({"sweep-merge", (work / "s1").string(), (work / "s1_copy").string(), "--out", (work / "m2").string()}), 2);
  EXPECT_FALSE(fs::exists(work / "m2"));
  // A shard whose listed values are not the sweep file's.
  std::string plan = Slurp(work / "s2" / "plan.json");
  plan.replace(plan.find("\"0.5\""), 5, "\"0.6\"");
  std::ofstream(work / "s2" / "plan.json") << plan;
  EXPECT_EQ(Tethersim({"sweep-merge", (work / "s1").string(), (work / "s2").string(), "--out", (work / "m3").string()}), 2);
  EXPECT_FALSE(fs::exists(work / "m3"));
  fs::remove_all(work);
}

}  // namespace
