#include "tethersim/app/sweep_command.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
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
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tethersim/app/atomic_file.h"
#include "tethersim/scenario/input_error.h"
#include "tethersim/scenario/sweep_spec.h"

namespace tethersim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

volatile std::sig_atomic_t g_interrupted = 0;
void OnSignal(int) { g_interrupted = 1; }

Json PlanJson(const SweepSpec& s) {
  Json runs = Json::array();
  for (const SweepRunSpec& r : s.runs) runs.push_back({{"id", r.id}, {"values", r.values}});
  return {{"name", s.name}, {"scenario", s.scenario}, {"set", s.fixed}, {"keys", s.keys}, {"runs", runs}};
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

std::string Num(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v.get<double>());
    return buf;
  }
  return v.is_string() ? v.get<std::string>() : v.dump();
}

const std::vector<std::string> kMetricColumns = {
    "status", "error", "converged", "settle_time_s", "final_angle_error_rad", "final_x_error_m",
    "angle_overshoot_rad", "x_overshoot_m", "tension_rms_error_N", "max_tension_N", "max_stretch", "infeasible_steps",
    "simulated_s", "wall_s", "real_time_factor"};

bool RunDone(const fs::path& dir) { return fs::exists(dir / "summary.json") || fs::exists(dir / "error.json"); }

// One results.csv row from a run folder.
std::vector<std::string> ResultRow(const fs::path& dir) {
  std::map<std::string, std::string> m;
  if (fs::exists(dir / "summary.json")) {
    const Json s = Json::parse(Slurp(dir / "summary.json"));
    const bool complete = s.value("complete", false);
    m["status"] = complete ? "ok" : "failed";
    if (!complete) m["error"] = s["failure"].value("message", "");
    if (s.contains("control")) {
      const Json& c = s["control"];
      for (const char* k : {"converged", "settle_time_s", "final_angle_error_rad", "final_x_error_m",
                            "angle_overshoot_rad", "x_overshoot_m", "infeasible_steps"})
        m[k] = Num(c[k]);
    }
    double rms = 0, mx = 0, st = 0;
    for (const Json& t : s["tethers"]) {
      if (t.contains("tracking_rms_error_N") && t["tracking_rms_error_N"].is_number())
        rms = std::max(rms, t["tracking_rms_error_N"].get<double>());
      if (t["max_tension_N"].is_number()) mx = std::max(mx, t["max_tension_N"].get<double>());
      if (t["max_stretch"].is_number()) st = std::max(st, t["max_stretch"].get<double>());
    }
    if (s.contains("control")) m["tension_rms_error_N"] = Num(rms);
    m["max_tension_N"] = Num(mx);
    m["max_stretch"] = Num(st);
    for (const char* k : {"simulated_s", "wall_s", "real_time_factor"}) m[k] = Num(s[k]);
  } else if (fs::exists(dir / "error.json")) {
    const Json e = Json::parse(Slurp(dir / "error.json"));
    m["status"] = "error";
    m["error"] = e.value("error", "");
  } else {
    m["status"] = "missing";
  }
  std::vector<std::string> row;
  for (const std::string& c : kMetricColumns) row.push_back(m.count(c) ? m[c] : "");
  return row;
}

void WriteResults(const Json& plan, const std::vector<fs::path>& run_dirs_by_index, const std::vector<int>& indices,
                  const fs::path& out) {
  std::string text = "run_id";
  for (const auto& k : plan["keys"]) text += "," + CsvField(k.get<std::string>());
  for (const std::string& c : kMetricColumns) text += "," + c;
  text += "\n";
  for (int i : indices) {
    const Json& run = plan["runs"][static_cast<std::size_t>(i)];
    text += run["id"].get<std::string>();
    for (const auto& v : run["values"]) text += "," + CsvField(v.get<std::string>());
    for (const std::string& f : ResultRow(run_dirs_by_index[static_cast<std::size_t>(i)])) text += "," + CsvField(f);
    text += "\n";
  }
  WriteFileAtomic((out / "results.csv").string(), text);
}

// Starts `tethersim run` for one run; the child dies with the sweep.
pid_t Spawn(const std::string& exe, const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const std::string err = (dir / "stderr.txt").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() == 1) ::_exit(127);
    const int devnull = ::open("/dev/null", O_WRONLY);
    const int efd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (devnull >= 0) ::dup2(devnull, STDOUT_FILENO);
    if (efd >= 0) ::dup2(efd, STDERR_FILENO);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

std::string FirstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string Duration(double s) {
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
  } else {
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  }
  return buf;
}

}  // namespace

int SweepCommand(const SweepOptions& opt) {
  SweepSpec spec;
  try {
    spec = LoadSweep(opt.sweep_path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "tethersim: %s\n", e.what());
    return 2;
  }
  if (opt.shard_n < 1 || opt.shard_k < 1 || opt.shard_k > opt.shard_n) {
    std::fprintf(stderr, "tethersim: --shard %d/%d: K must be between 1 and N\n", opt.shard_k, opt.shard_n);
    return 2;
  }
  const fs::path dir = opt.out_dir.empty() ? fs::path("out") / "sweeps" / spec.name : fs::path(opt.out_dir);
  const Json plan = PlanJson(spec);
  std::error_code ec;
  if (fs::exists(dir / "plan.json")) {
    if (Json::parse(Slurp(dir / "plan.json")) != plan) {
      std::fprintf(stderr, "tethersim: --out %s holds another sweep (its plan.json differs); choose another folder\n",
                   dir.string().c_str());
      return 2;
    }
  } else if (fs::exists(dir) && !fs::is_empty(dir, ec)) {
    std::fprintf(stderr, "tethersim: --out %s exists and is not a sweep folder; choose another folder\n",
                 dir.string().c_str());
    return 2;
  }
  fs::create_directories(dir / "runs", ec);
  if (ec) {
    std::fprintf(stderr, "tethersim: --out %s: %s\n", dir.string().c_str(), ec.message().c_str());
    return 2;
  }
  if (!fs::exists(dir / "plan.json")) {
    // Snapshots: every run reads the base scenario from the sweep folder, so
    // that its command.txt re-runs exactly what it ran.
    if (!spec.scenario.empty()) fs::copy_file(spec.scenario, dir / "base_scenario.yaml", fs::copy_options::overwrite_existing, ec);
    fs::copy_file(opt.sweep_path, dir / "sweep.yaml", fs::copy_options::overwrite_existing, ec);
    WriteFileAtomic((dir / "plan.json").string(), plan.dump(2) + "\n");
  }
  const std::string base = spec.scenario.empty() ? "" : fs::absolute(dir / "base_scenario.yaml").string();

  std::vector<fs::path> run_dirs;
  std::vector<int> mine, todo;
  for (const SweepRunSpec& r : spec.runs) {
    run_dirs.push_back(dir / "runs" / r.id);
    if (r.index % opt.shard_n != opt.shard_k - 1) continue;
    mine.push_back(r.index);
    if (!RunDone(run_dirs.back())) todo.push_back(r.index);
  }
  const bool tty = opt.progress && ::isatty(STDERR_FILENO);
  if (todo.empty()) {
    std::fprintf(stderr, "%s: all %zu runs are done already; nothing to do\n", spec.name.c_str(), mine.size());
    WriteResults(plan, run_dirs, mine, dir);
    return 0;
  }
  if (mine.size() != todo.size())
    std::fprintf(stderr, "%s: resuming: %zu of %zu runs done, %zu to do\n", spec.name.c_str(), mine.size() - todo.size(),
                 mine.size(), todo.size());

  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);

  const int jobs = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::map<pid_t, int> running;
  std::size_t next = 0, done = 0, failed = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto show = [&]() {
    if (!tty) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = done ? el / static_cast<double>(done) * static_cast<double>(todo.size() - done) : 0.0;
    const int bar = static_cast<int>(30.0 * static_cast<double>(done) / static_cast<double>(todo.size()));
    std::fprintf(stderr, "\r%s [%-30s] %zu/%zu done, %zu failed, ETA %s ", spec.name.c_str(),
                 std::string(static_cast<std::size_t>(bar), '#').c_str(), done, todo.size(), failed,
                 done ? Duration(eta).c_str() : "?");
  };
  show();
  while ((next < todo.size() || !running.empty()) && !g_interrupted) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const int i = todo[next++];
      const SweepRunSpec& r = spec.runs[static_cast<std::size_t>(i)];
      const fs::path rd = run_dirs[static_cast<std::size_t>(i)];
      fs::create_directories(rd, ec);
      std::vector<std::string> args = {"run"};
      if (!base.empty()) args.push_back(base);
      args.insert(args.end(), {"--quiet", "--out", fs::absolute(rd).string()});
      std::string cmd = opt.self_exe;
      for (const std::string& o : spec.Overrides(r)) args.insert(args.end(), {"--set", o});
      for (const std::string& a : args) cmd += " '" + a + "'";
      WriteFileAtomic((rd / "command.txt").string(), cmd + "\n");
      const pid_t pid = Spawn(opt.self_exe, args, rd);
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
    const int i = it->second;
    running.erase(it);
    const fs::path rd = run_dirs[static_cast<std::size_t>(i)];
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 0 && code != 3) {
      // Rejected input or a crash: the row carries the reason.
      std::string why = code == 2 ? FirstLine(rd / "stderr.txt")
                                  : (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                                         : "exit status " + std::to_string(code) + ": " + FirstLine(rd / "stderr.txt"));
      if (g_interrupted) continue;
      WriteFileAtomic((rd / "error.json").string(), Json({{"error", why}, {"exit_status", code}}).dump(2) + "\n");
    }
    ++done;
    if (code != 0) ++failed;
    if (tty) {
      show();
    } else {
      const std::string row = code == 0 ? "done" : (code == 3 ? "failed (simulation stopped)" : "error");
      std::fprintf(stderr, "%s %s %s (%zu/%zu)\n", spec.name.c_str(), spec.runs[static_cast<std::size_t>(i)].id.c_str(),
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
  WriteResults(plan, run_dirs, mine, dir);
  struct rusage self {};
  ::getrusage(RUSAGE_SELF, &self);
  std::fprintf(stderr, "%s: %zu runs, %zu failed -> %s (sweep process peak memory %.1f MiB)\n", spec.name.c_str(), done,
               failed, (dir / "results.csv").string().c_str(), static_cast<double>(self.ru_maxrss) / 1024.0);
  return 0;
}

int SweepMergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) {
    std::fprintf(stderr, "tethersim: sweep-merge needs at least one shard folder\n");
    return 2;
  }
  Json plan;
  for (const std::string& d : shard_dirs) {
    const fs::path p = fs::path(d) / "plan.json";
    if (!fs::exists(p)) {
      std::fprintf(stderr, "tethersim: %s: not a sweep folder (no plan.json)\n", d.c_str());
      return 2;
    }
    const Json pj = Json::parse(Slurp(p));
    if (plan.is_null()) {
      plan = pj;
    } else if (pj != plan) {
      std::fprintf(stderr, "tethersim: %s: a different sweep from %s (plan.json differs)\n", d.c_str(),
                   shard_dirs.front().c_str());
      return 2;
    }
  }
  std::vector<fs::path> run_dirs;
  std::vector<int> all;
  for (std::size_t i = 0; i < plan["runs"].size(); ++i) {
    const std::string id = plan["runs"][i]["id"].get<std::string>();
    fs::path found = fs::path(shard_dirs.front()) / "runs" / id;
    for (const std::string& d : shard_dirs)
      if (RunDone(fs::path(d) / "runs" / id)) found = fs::path(d) / "runs" / id;
    run_dirs.push_back(found);
    all.push_back(static_cast<int>(i));
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  WriteFileAtomic((fs::path(out_dir) / "plan.json").string(), plan.dump(2) + "\n");
  WriteResults(plan, run_dirs, all, out_dir);
  std::fprintf(stderr, "merged %zu shard folders, %zu runs -> %s\n", shard_dirs.size(), all.size(),
               (fs::path(out_dir) / "results.csv").string().c_str());
  return 0;
}

}  // namespace tethersim
