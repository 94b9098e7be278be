#include "tethersim/app/sweep_command.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "tethersim/app/output_estimate.h"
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

// The probes' simulated times: a run this short costs its start and its
// files; the longer one adds the simulation's cost per simulated second.
constexpr double kShortProbeS = 0.01;
constexpr double kLongProbeS = 1.0;

// The shards --check writes its commands for by default: about this many
// runs each, at most kMaxArrayTasks (Slurm's default MaxArraySize is 1001),
// with at most kThrottle array tasks at once (sbatch --array=1-N%kThrottle).
constexpr std::size_t kRunsPerShard = 100;
constexpr std::size_t kMaxArrayTasks = 1000;
constexpr int kThrottle = 100;

struct Probe {
  bool ok = false;
  double cpu_s = 0.0;
  std::string why;   // when not ok
};

// Runs run 0 as the sweep would, cut to duration_s (and not stopped early),
// in a temporary folder; returns the CPU time the process took.
Probe ProbeRun(const SweepOptions& opt, const SweepSpec& spec, double duration_s) {
  std::error_code ec;
  std::string tmpl = (fs::temp_directory_path(ec) / "tethersim_sweep_check.XXXXXX").string();   // $TMPDIR or /tmp
  const char* made = ::mkdtemp(tmpl.data());
  Probe p;
  if (made == nullptr) {
    p.why = "cannot make a temporary folder";
    return p;
  }
  const fs::path tmp(made);
  const std::string base = spec.scenario.empty() ? "" : fs::absolute(spec.scenario).lexically_normal().string();
  char d[64];
  std::snprintf(d, sizeof d, "duration_s=%.9g", duration_s);
  const std::vector<std::string> args =
      SweepRunArguments(spec, spec.Run(0), base, base, tmp / "run", {d, "control.stop_after_settled_s=0"});
  const pid_t pid = SpawnRun(opt.self_exe, args, tmp / "stderr.txt");
  int status = 0;
  struct rusage use {};
  if (pid < 0 || ::wait4(pid, &status, 0, &use) != pid) {
    p.why = "cannot start it";
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    p.why = WIFEXITED(status) ? "it stopped with exit status " + std::to_string(WEXITSTATUS(status)) : "it was killed";
  } else {
    p.ok = true;
    p.cpu_s = static_cast<double>(use.ru_utime.tv_sec + use.ru_stime.tv_sec) +
              1e-6 * static_cast<double>(use.ru_utime.tv_usec + use.ru_stime.tv_usec);
  }
  fs::remove_all(tmp, ec);
  return p;
}

// The Slurm script: installed beside the binary's share/, or in the source
// tree the build folder is in.
std::string SlurmScript(const std::string& exe) {
  const fs::path bin = fs::absolute(exe).parent_path();
  for (const fs::path& p : {bin / ".." / "share" / "tethersim" / "scripts" / "slurm_sweep.sh",
                            bin / ".." / "scripts" / "slurm_sweep.sh"}) {
    std::error_code ec;
    if (fs::exists(p, ec)) return p.lexically_normal().string();
  }
  return "slurm_sweep.sh";
}

}  // namespace

int SweepCheckCommand(const SweepOptions& opt) {
  const SweepSpec spec = ParseSweepText(ReadInputFile(opt.sweep_path, "a sweep file"), opt.sweep_path);
  const fs::path dir = opt.out_dir.empty() ? fs::path("out") / "sweeps" / spec.name : fs::path(opt.out_dir);
  const Origin out_origin{"--out " + dir.string(), 0, 0};
  CheckOutputFolder(dir.string(), out_origin.source);
  if (static_cast<std::size_t>(opt.check_shards) > spec.run_count)
    throw InputError(Origin{"--shards " + std::to_string(opt.check_shards), 0, 0}, "",
                     "is more than the sweep's " + std::to_string(spec.run_count) + " runs");

  // Every run validated, and what each writes and simulates summed.
  OutputEstimate out;
  double simulated_s = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  const bool tty = ::isatty(STDERR_FILENO);
  std::size_t checked = 0;
  ValidateSweep(spec, ShardRuns(spec.run_count, 1, 1), [&](std::size_t, const Scenario& s) {
    const OutputEstimate e = EstimateRunOutput(s);
    out.timeseries_bytes += e.timeseries_bytes;
    out.links_bytes += e.links_bytes;
    out.other_bytes += e.other_bytes;
    simulated_s += s.duration_s;
    ++checked;
    const auto now = std::chrono::steady_clock::now();
    if (now - last > std::chrono::seconds(tty ? 1 : 30)) {
      last = now;
      std::fprintf(stderr, tty ? "\rchecked %zu of %zu runs " : "checked %zu of %zu runs\n", checked, spec.run_count);
    }
  }, SweepJobs(opt));
  const double check_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (tty && check_s > 1) std::fprintf(stderr, "\r%*s\r", 40, "");
  const double n = static_cast<double>(spec.run_count);
  std::printf("sweep %s (%s): %zu runs of %zu varied keys; every run's scenario is valid (checked in %.2f s)\n",
              spec.name.c_str(), opt.sweep_path.c_str(), spec.run_count, spec.keys.size(), check_s);

  const double free_bytes = static_cast<double>(FreeBytesAt(dir));
  std::printf("output (estimated): %s, %s a run (time series %s, tether links %s, summaries and scenes %s); %s free at %s\n",
              ShowBytes(out.total_bytes()).c_str(), ShowBytes(out.total_bytes() / n).c_str(),
              ShowBytes(out.timeseries_bytes).c_str(), ShowBytes(out.links_bytes).c_str(),
              ShowBytes(out.other_bytes).c_str(), ShowBytes(free_bytes).c_str(), dir.string().c_str());

  // CPU: a run costs its start and files plus a rate per simulated second,
  // both measured on run 0 (two probes of different lengths).
  // The longer probe is as long as a run on average, within kLongProbeS.
  const double long_s = std::clamp(simulated_s / n, 2 * kShortProbeS, kLongProbeS);
  const Probe a = ProbeRun(opt, spec, kShortProbeS), b = ProbeRun(opt, spec, long_s);
  double total_cpu_s = -1.0;
  if (a.ok && b.ok) {
    const double rate = std::max(0.0, (b.cpu_s - a.cpu_s) / (long_s - kShortProbeS));
    const double start = std::max(0.0, a.cpu_s - rate * kShortProbeS);
    total_cpu_s = n * start + rate * simulated_s;
    std::printf("CPU time (estimated): %s, %s a run on average (measured on %s: %.3f s to start and write a run, %.3g s "
                "of CPU per simulated second; %s simulated in all); runs that settle and stop early take less\n",
                ShowSeconds(total_cpu_s).c_str(), ShowSeconds(total_cpu_s / n).c_str(), SweepRunId(0).c_str(), start, rate,
                ShowSeconds(simulated_s).c_str());
  } else {
    std::printf("CPU time: not estimated (%s could not be run as a probe: %s)\n", SweepRunId(0).c_str(),
                (a.ok ? b.why : a.why).c_str());
  }

  const std::size_t shards =
      opt.check_shards > 0 ? static_cast<std::size_t>(opt.check_shards)
                           : std::clamp<std::size_t>((spec.run_count + kRunsPerShard - 1) / kRunsPerShard, 1, kMaxArrayTasks);
  const std::size_t per = (spec.run_count + shards - 1) / shards;
  const std::string exe = fs::absolute(opt.self_exe).lexically_normal().string();
  const std::string sweep = ShellQuoted(opt.sweep_path), folder = ShellQuoted(dir.string());
  std::printf("as %zu shards of up to %zu runs", shards, per);
  if (total_cpu_s >= 0) std::printf(" (about %s of CPU each)", ShowSeconds(total_cpu_s / static_cast<double>(shards)).c_str());
  std::printf(":\n");
  std::printf("  Slurm:        sbatch --array=1-%zu%%%d --export=ALL,TETHERSIM=%s %s %s %s %zu\n", shards, kThrottle,
              ShellQuoted(exe).c_str(), ShellQuoted(SlurmScript(opt.self_exe)).c_str(), sweep.c_str(), folder.c_str(), shards);
  if (shards > kMaxArrayTasks) std::printf("                (more than %zu tasks: Slurm's default MaxArraySize is 1001)\n", kMaxArrayTasks);
  std::printf("  GNU parallel: parallel -j %u %s sweep %s --shard {}/%zu --jobs 1 --out %s/shard_{} ::: $(seq 1 %zu)\n",
              static_cast<unsigned>(SweepJobs(SweepOptions{})), ShellQuoted(exe).c_str(), sweep.c_str(),
              shards, folder.c_str(), shards);
  std::printf("  then:         %s sweep-merge %s/shard_* --out %s/merged\n", ShellQuoted(exe).c_str(), folder.c_str(),
              folder.c_str());
  if (!opt.ignore_disk_space) RefuseWithoutRoom(out_origin.source, "the sweep's", out.total_bytes(), dir);
  return 0;
}

}  // namespace tethersim
