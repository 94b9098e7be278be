#include "tethersim/app/sweep_command.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tethersim/app/atomic_file.h"
#include "tethersim/app/output_estimate.h"
#include "tethersim/app/sweep_folder.h"
#include "tethersim/app/output_path.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/input_file.h"
#include "tethersim/scenario/scenario.h"
#include "tethersim/scenario/sweep_spec.h"
#include "disk_space.h"
#include "sweep_run.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

volatile std::sig_atomic_t g_interrupted = 0;
void OnSignal(int) { g_interrupted = 1; }

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' || c == '\r' ? ' ' : c;
  }
  return q + "\"";
}

// results.csv: a header and one row per run of `indices` (in order), each
// from run_dir(i), streamed through a temporary file: a damaged result stops
// it with nothing written, and memory does not grow with the run count.
void WriteResults(const SweepSpec& spec, const std::vector<std::size_t>& indices,
                  const std::function<fs::path(std::size_t)>& run_dir, AtomicFile& file) {
  std::string text = "run_id";
  for (const auto& k : spec.keys) text.append(",").append(CsvField(k));
  for (const std::string& c : ResultColumns()) text.append(",").append(c);
  text += "\n";
  for (const std::size_t i : indices) {
    const SweepRunSpec run = spec.Run(i);
    text += run.id;
    for (const auto& v : run.values) text.append(",").append(CsvField(v));
    for (const std::string& f : ReadRunResult(run_dir(i))) text.append(",").append(CsvField(f));
    text += "\n";
    if (text.size() > (1u << 20)) {
      file.Write(text);
      text.clear();
    }
  }
  file.Write(text);
}

void WriteResults(const SweepSpec& spec, const std::vector<std::size_t>& indices,
                  const std::function<fs::path(std::size_t)>& run_dir, const fs::path& out) {
  AtomicFile file((out / "results.csv").string());
  WriteResults(spec, indices, run_dir, file);
  file.Commit();
}

std::string FirstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}


}  // namespace

int SweepJobs(const SweepOptions& opt) {
  return opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void ParseShard(const std::string& text, int* k, int* n) {
  const Origin where{"--shard " + text, 0, 0};
  const auto slash = text.find('/');
  auto whole = [&](const std::string& s) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(where, "", "expected K/N with 1 <= K <= N <= 999999, e.g. 2/4");
    return std::stoi(s);
  };
  if (slash == std::string::npos) whole("");
  *k = whole(text.substr(0, slash));
  *n = whole(text.substr(slash + 1));
  if (*n < 1 || *k < 1 || *k > *n) throw InputError(where, "", "K must be between 1 and N");
}

int SweepCommand(const SweepOptions& opt) {
  if (opt.shard_n < 1 || opt.shard_k < 1 || opt.shard_k > opt.shard_n)
    throw InputError(Origin{"--shard " + std::to_string(opt.shard_k) + "/" + std::to_string(opt.shard_n), 0, 0}, "",
                     "K must be between 1 and N");
  // The output folder is checked before the runs are validated (which takes
  // about 0.9 ms a run). A shard expands, validates and records only its own
  // runs: its start does not grow with the sweep.
  const std::string sweep_text = ReadInputFile(opt.sweep_path, "a sweep file");
  const SweepSpec spec = ParseSweepText(sweep_text, opt.sweep_path);
  const fs::path dir = opt.out_dir.empty() ? fs::path("out") / "sweeps" / spec.name : fs::path(opt.out_dir);
  const Origin out_origin{"--out " + dir.string(), 0, 0};
  CheckOutputFolder(dir.string(), out_origin.source);
  const std::vector<std::size_t> mine = ShardRuns(spec.run_count, opt.shard_k, opt.shard_n);
  const std::string plan_text = PlanText(spec, opt.shard_k, opt.shard_n, mine);
  const SweepPlan plan = ParsePlan(plan_text, "the sweep's plan");
  std::error_code ec;
  const bool resuming = fs::exists(dir / "plan.json", ec);
  if (resuming) {
    if (ReadPlan(dir / "plan.json").canonical != plan.canonical)
      throw InputError(out_origin, "", "holds another sweep or shard (its plan.json differs); choose another folder");
  } else if (fs::exists(dir, ec) && (!fs::is_directory(dir, ec) || !fs::is_empty(dir, ec))) {
    throw InputError(out_origin, "", "exists and is not an empty folder or a sweep folder; choose another folder");
  }
  auto run_dir = [&](std::size_t i) { return dir / "runs" / SweepRunId(i); };
  std::vector<std::size_t> todo;
  for (const std::size_t i : mine) {
    if (resuming) {
      // A run folder of a resumed sweep may be a link, or not a folder at all.
      InsideFolder(dir, run_dir(i));
      if (fs::exists(run_dir(i), ec) && !fs::is_directory(run_dir(i), ec))
        throw InputError(Origin{run_dir(i).string(), 0, 0}, "", "is not a folder (a run folder of the sweep)");
    }
    if (!RunDone(run_dir(i))) {
      todo.push_back(i);
    } else {
      ReadRunResult(run_dir(i));  // a damaged result stops the sweep now, not after the runs
    }
  }
  // The runs to do, validated, and what they will write: refused with the
  // numbers, before anything is written, if the file system cannot hold it.
  double estimate = 0.0;
  const int jobs = SweepJobs(opt);
  ValidateSweep(spec, todo, [&](std::size_t, const Scenario& s) { estimate += EstimateRunOutput(s).total_bytes(); }, jobs);
  if (!opt.ignore_disk_space)
    RefuseWithoutRoom(out_origin.source, "the " + std::to_string(todo.size()) + " runs'", estimate, dir);
  // plan.json first, so that a sweep killed at any point after it is
  // resumed; then the snapshots (again, if a kill came between): every run
  // reads the base scenario from the sweep folder, so that its command.txt
  // re-runs exactly what it ran, and sweep.yaml lets sweep-merge find the
  // values of runs in shards it is not given.
  fs::create_directories(dir, ec);
  if (ec) throw InputError(out_origin, "", "cannot create the folder: " + ec.message());
  if (!resuming) WriteFileAtomic((dir / "plan.json").string(), plan_text);
  if (!spec.scenario.empty() && !fs::exists(dir / "base_scenario.yaml", ec))
    WriteFileAtomic((dir / "base_scenario.yaml").string(), ReadInputFile(spec.scenario, "a scenario file"));
  if (!fs::exists(dir / "sweep.yaml", ec)) WriteFileAtomic((dir / "sweep.yaml").string(), sweep_text);
  fs::create_directories(dir / "runs", ec);
  if (ec) throw InputError(out_origin, "", "cannot create the folder: " + ec.message());
  const std::string base = spec.scenario.empty() ? "" : fs::absolute(dir / "base_scenario.yaml").string();
  // The runs read the snapshot as the file the user wrote: its relative paths
  // and the runs' messages are the user's file's.
  const std::string user_base = spec.scenario.empty() ? "" : fs::absolute(spec.scenario).lexically_normal().string();
  const bool tty = opt.progress && ::isatty(STDERR_FILENO);
  if (todo.empty()) {
    std::fprintf(stderr, "%s: all %zu runs are done already; nothing to do\n", spec.name.c_str(), mine.size());
    WriteResults(spec, mine, run_dir, dir);
    return 0;
  }
  if (mine.size() != todo.size())
    std::fprintf(stderr, "%s: resuming: %zu of %zu runs done, %zu to do\n", spec.name.c_str(), mine.size() - todo.size(),
                 mine.size(), todo.size());

  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);

  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0, failed = 0, stopped = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto show = [&]() {
    if (!tty) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = done ? el / static_cast<double>(done) * static_cast<double>(todo.size() - done) : 0.0;
    const int bar = static_cast<int>(30.0 * static_cast<double>(done) / static_cast<double>(todo.size()));
    std::fprintf(stderr, "\r%s [%-30s] %zu/%zu done, %zu failed, ETA %s ", spec.name.c_str(),
                 std::string(static_cast<std::size_t>(bar), '#').c_str(), done, todo.size(), failed,
                 done ? ShowSeconds(eta).c_str() : "?");
  };
  show();
  while ((next < todo.size() || !running.empty()) && !g_interrupted) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t i = todo[next++];
      const SweepRunSpec r = spec.Run(i);
      const fs::path rd = run_dir(i);
      fs::create_directories(rd, ec);
      if (ec) throw std::runtime_error("cannot create " + rd.string() + ": " + ec.message());
      const std::vector<std::string> args = SweepRunArguments(spec, r, base, user_base, rd);
      std::string cmd = opt.self_exe;
      for (const std::string& a : args) cmd.append(" ").append(ShellQuoted(a));
      WriteFileAtomic((rd / "command.txt").string(), cmd + "\n");
      const pid_t pid = SpawnRun(opt.self_exe, args, rd / "stderr.txt");
      if (pid < 0) {
        std::fprintf(stderr, "tethersim: cannot start a run: %s\n", std::strerror(errno));
        return 1;
      }
      running[pid] = i;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    const fs::path rd = run_dir(i);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    // A run stopped from outside (Slurm's SIGTERM to the whole job at
    // preemption, Ctrl-C to the process group, a kill) before the sweep saw
    // the signal itself: no error row; it stays to do, for a resumed sweep.
    const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    if (sig == SIGTERM || sig == SIGINT || sig == SIGHUP || sig == SIGKILL) {
      ++done;
      ++stopped;
      if (!tty && !g_interrupted)
        std::fprintf(stderr, "%s %s stopped by signal %d: it runs again when the sweep is resumed (%zu/%zu)\n",
                     spec.name.c_str(), SweepRunId(i).c_str(), sig, done, todo.size());
      continue;
    }
    if (code != 0 && code != 3) {
      // Rejected input or a crash: the row carries the reason.
      std::string why = code == 2 ? FirstLine(rd / "stderr.txt")
                                  : (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                                         : "exit status " + std::to_string(code) + ": " + FirstLine(rd / "stderr.txt"));
      if (g_interrupted) continue;
      WriteFileAtomic((rd / "error.json").string(), Json({{"error", why}, {"exit_status", code}}).dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
    }
    ++done;
    if (code != 0) ++failed;
    if (tty) {
      show();
    } else {
      const std::string row = code == 0 ? "done" : (code == 3 ? "failed (simulation stopped)" : "error");
      std::fprintf(stderr, "%s %s %s (%zu/%zu)\n", spec.name.c_str(), SweepRunId(i).c_str(),
                   row.c_str(), done, todo.size());
    }
  }
  if (g_interrupted) {
    for (const auto& [pid, i] : running) ::kill(pid, SIGTERM);
    for (const auto& [pid, i] : running) ::waitpid(pid, nullptr, 0);
    std::fprintf(stderr, "\n%s: interrupted; run the same command again to finish the remaining runs\n", spec.name.c_str());
    return 130;
  }
  if (tty) std::fprintf(stderr, "\n");
  WriteResults(spec, mine, run_dir, dir);
  if (stopped > 0)
    std::fprintf(stderr, "%s: %zu runs were stopped by a signal: their rows say missing; run the same command again to run them\n",
                 spec.name.c_str(), stopped);
  struct rusage self {};
  ::getrusage(RUSAGE_SELF, &self);
  std::fprintf(stderr, "%s: %zu runs, %zu failed -> %s (sweep process peak memory %.1f MiB)\n", spec.name.c_str(), done,
               failed, (dir / "results.csv").string().c_str(), static_cast<double>(self.ru_maxrss) / 1024.0);
  return 0;
}

int SweepMergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw InputError(Origin{"sweep-merge", 0, 0}, "", "needs at least one shard folder");
  if (out_dir.empty()) throw InputError(Origin{"--out ''", 0, 0}, "", "names no folder");
  CheckOutputFolder(out_dir, "--out " + out_dir);
  for (const std::string& d : shard_dirs) {
    std::error_code ec;
    if (fs::exists(out_dir, ec) && fs::equivalent(out_dir, d, ec))
      throw InputError(Origin{"--out " + out_dir, 0, 0}, "", "is one of the shard folders; merge into another folder");
  }
  // The shards' plans, one at a time (each lists only its own runs): the same
  // sweep, each shard once. The runs' values come from the first shard's
  // snapshot of the sweep file, and every shard's listed runs must be them.
  SweepPlan sweep;   // the first shard's, without its runs
  SweepSpec spec;
  std::string sweep_text;
  std::map<int, std::string> by_shard;
  for (const std::string& d : shard_dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw InputError(Origin{d, 0, 0}, "", "is not a folder (a shard sweep folder expected)");
    const fs::path p = fs::path(d) / "plan.json", y = fs::path(d) / "sweep.yaml";
    if (!fs::exists(p, ec)) throw InputError(Origin{d, 0, 0}, "", "is not a sweep folder (no plan.json)");
    SweepPlan pj = ReadPlan(p);
    if (by_shard.empty()) {
      if (!fs::exists(y, ec)) throw InputError(Origin{d, 0, 0}, "", "is not a sweep folder (no sweep.yaml)");
      sweep_text = ReadInputFile(y.string(), "a sweep file");
      spec = ParseSweepText(sweep_text, y.string());
      if (spec.keys != pj.keys || spec.run_count != pj.run_count)
        throw InputError(Origin{y.string(), 0, 0}, "", "does not expand to the keys and runs of " + p.string());
      spec.name = pj.name;
      spec.scenario = pj.scenario;
      sweep = pj;
      sweep.runs.clear();
    } else if (pj.shard_n != sweep.shard_n) {
      throw InputError(Origin{d, 0, 0}, "", "is a shard of " + std::to_string(pj.shard_n) + ", " + ShowValue(shard_dirs.front()) +
                                                " of " + std::to_string(sweep.shard_n) + ": merge the shards of one sharding");
    } else if (pj.sweep_canonical != sweep.sweep_canonical) {
      throw InputError(Origin{d, 0, 0}, "", "a different sweep from " + ShowValue(shard_dirs.front()) +
                                                " (plan.json differs)");
    }
    if (!by_shard.emplace(pj.shard_k, d).second)
      throw InputError(Origin{d, 0, 0}, "", "holds shard " + std::to_string(pj.shard_k) + "/" + std::to_string(pj.shard_n) +
                                                ", as " + ShowValue(by_shard[pj.shard_k]) + " does");
    for (std::size_t j = 0; j < pj.runs.size(); ++j)
      if (pj.runs[j].values != spec.Run(pj.runs[j].index).values)
        throw InputError(Origin{p.string(), 0, 0}, "runs[" + std::to_string(j) + "].values",
                         "are not " + pj.runs[j].id + "'s values in the sweep file");
  }
  const Origin out_origin{"--out " + out_dir, 0, 0};
  std::error_code ec;
  if (fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec))
    throw InputError(out_origin, "", "exists and is not a folder");
  // A folder made here is removed again if the merge fails: a failed merge
  // leaves nothing behind.
  const bool made = !fs::exists(out_dir, ec);
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(out_origin, "", "cannot create the folder: " + ec.message());
  const std::vector<std::size_t> all = ShardRuns(spec.run_count, 1, 1);
  std::size_t missing = 0;
  auto run_dir = [&](std::size_t i) {
    const auto it = by_shard.find(static_cast<int>(i % static_cast<std::size_t>(sweep.shard_n)) + 1);
    const fs::path d = it == by_shard.end() ? fs::path() : fs::path(it->second) / "runs" / SweepRunId(i);
    if (d.empty() || !RunDone(d)) ++missing;
    return d.empty() ? fs::path(out_dir) / "runs" / SweepRunId(i) : d;   // no folder: the row says missing
  };
  try {
    AtomicFile results((fs::path(out_dir) / "results.csv").string());
    WriteResults(spec, all, run_dir, results);
    AtomicFile plan((fs::path(out_dir) / "plan.json").string());
    WritePlan(spec, 1, 1, all, [&](const std::string& piece) { plan.Write(piece); });
    // The sweep file's snapshot too: the merged folder is a sweep folder of
    // every run, which sweep-merge and view read as they read a shard.
    AtomicFile snapshot((fs::path(out_dir) / "sweep.yaml").string());
    snapshot.Write(sweep_text);
    CommitTogether({{&results, results.final_path()}, {&plan, plan.final_path()}, {&snapshot, snapshot.final_path()}});
  } catch (...) {
    if (made) fs::remove(out_dir, ec);   // only if empty
    throw;
  }
  if (missing > 0)
    std::fprintf(stderr, "tethersim: sweep-merge: %zu of %zu runs are in none of the shard folders: their rows say missing\n",
                 missing, all.size());
  std::fprintf(stderr, "merged %zu shard folders, %zu runs -> %s\n", shard_dirs.size(), all.size(),
               (fs::path(out_dir) / "results.csv").string().c_str());
  return 0;
}

}  // namespace tethersim
