#!/usr/bin/env python3
"""A sweep at cluster scale on this machine: N runs of a tiny scenario through
S shards, run J shards at a time the way GNU parallel or a Slurm array would
(each shard its own `tethersim sweep --shard K/S --jobs 1`), one shard killed
with SIGKILL part way and started again, then `sweep-merge` of all shard
folders. Checks what must hold and prints what it measured:

- `sweep --check`: its time and its estimates of output and CPU;
- each shard: the time from its start to its first run's start, its peak
  memory, and the size of its plan.json (it lists only its own runs);
- the killed shard, resumed: no run lost, none finished before the kill run
  again (its summary.json the same file);
- every shard's peak memory under 50 MiB (the one bound asserted; times are
  measured and printed, not asserted);
- the merge: wall time and peak memory; results.csv holds every run, in order,
  each with status ok, its values those of the sweep file;
- per-run overhead (CPU seconds per run) and disk use;
- with --remerge M: the finished runs laid out again as M shard folders
  (hard links to the run folders' files, the sweep file's snapshot and a
  plan.json for shard K of M as the sweep writes it), and the merge of those
  M folders measured the same way and checked to give the same bytes.

    scripts/sweep_at_scale.py [--runs 100000] [--shards 100] [--jobs 2] [--remerge 1000] [--binary build/tethersim] [--work DIR]

Exit status 0 when every check holds, 1 otherwise. Standard library only.
"""
import argparse
import csv
import glob
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

PEAK = re.compile(r"peak memory ([0-9.]+) MiB")


def fail(msg):
    print("sweep_at_scale: FAILED: " + msg)
    sys.exit(1)


def du(path):
    total = 0
    for root, _, files in os.walk(path):
        for f in files:
            try:
                total += os.lstat(os.path.join(root, f)).st_blocks * 512
            except FileNotFoundError:
                pass
    return total


def first_run_started(shard_dir):
    """True once the shard has started a run (written a run's command.txt)."""
    runs = os.path.join(shard_dir, "runs")
    try:
        with os.scandir(runs) as it:
            return any(os.path.exists(os.path.join(e.path, "command.txt")) for e in it)
    except FileNotFoundError:
        return False


class Shard:
    def __init__(self, args, sweep, k):
        self.k = k
        self.dir = os.path.join(args.work, "shards", "shard_%d" % k)
        self.cmd = [args.binary, "sweep", sweep, "--shard", "%d/%d" % (k, args.shards), "--jobs", "1", "--out", self.dir]
        self.log = open(os.path.join(args.work, "logs", "shard_%d.log" % k), "a")
        self.t0 = time.monotonic()
        self.p = subprocess.Popen(self.cmd, stdout=subprocess.DEVNULL, stderr=self.log)
        self.first_run_s = None
        self.cpu_s = 0.0
        self.status = None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=100000)
    ap.add_argument("--shards", type=int, default=100)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--binary", default="build/tethersim")
    ap.add_argument("--remerge", type=int, default=0, help="also merge the runs laid out as this many shard folders")
    ap.add_argument("--work", help="a folder to work in (default: a temporary one, removed after)")
    args = ap.parse_args()
    args.binary = os.path.abspath(args.binary)
    if args.runs % 100 or args.runs < 100:
        fail("--runs must be a multiple of 100")
    keep = args.work is not None
    args.work = os.path.abspath(args.work or tempfile.mkdtemp(prefix="tethersim_scale_"))
    if os.path.exists(os.path.join(args.work, "shards")):
        fail(args.work + " holds an earlier run of this script; choose another folder")
    os.makedirs(os.path.join(args.work, "logs"), exist_ok=True)
    try:
        run(args)
    finally:
        if not keep:
            shutil.rmtree(args.work, ignore_errors=True)


def run(args):
    sweep = os.path.join(args.work, "scale.yaml")
    with open(sweep, "w") as f:
        f.write("name: scale\n"
                "set: [\"duration_s=0.01\", \"output.rate_hz=100\"]\n"
                "parameters:\n"
                "  - key: block.mass_kg\n    range: {start: 0.08, stop: 0.12, count: 100}\n"
                "  - key: block.ground_mu\n    range: {start: 0.3, stop: 0.7, count: %d}\n" % (args.runs // 100))

    t0 = time.monotonic()
    check = subprocess.run([args.binary, "sweep", sweep, "--check", "--shards", str(args.shards),
                            "--out", os.path.join(args.work, "shards")], capture_output=True, text=True)
    check_s = time.monotonic() - t0
    if check.returncode != 0:
        fail("sweep --check: " + check.stderr.strip())
    print("sweep --check: %.1f s" % check_s)
    for line in check.stdout.splitlines():
        if line.startswith(("sweep ", "output", "CPU")):
            print("  " + line)

    # The shards, J at a time; shard 2 (or 1) is killed after a few runs.
    victim = min(2, args.shards)
    pending = list(range(1, args.shards + 1))
    running, done = [], []
    killed = False
    t0 = time.monotonic()
    while pending or running:
        while pending and len(running) < args.jobs:
            running.append(Shard(args, sweep, pending.pop(0)))
        time.sleep(0.005)
        for s in list(running):
            if s.first_run_s is None and first_run_started(s.dir):
                s.first_run_s = time.monotonic() - s.t0
            if not killed and s.k == victim and s.first_run_s is not None:
                finished = glob.glob(os.path.join(s.dir, "runs", "*", "summary.json"))
                if len(finished) >= 3:
                    s.p.send_signal(signal.SIGKILL)
                    killed = True
            pid, status, use = os.wait4(s.p.pid, os.WNOHANG)
            if pid == 0:
                continue
            s.cpu_s += use.ru_utime + use.ru_stime
            s.status = os.waitstatus_to_exitcode(status)
            running.remove(s)
            if s.status == -signal.SIGKILL:
                if os.path.exists(os.path.join(s.dir, "results.csv")):
                    fail("the killed shard wrote results.csv")
                # The runs finished before the kill, by their summaries' inode
                # and time: a resumed shard must not run them again.
                kept = {f: (os.stat(f).st_ino, os.stat(f).st_mtime_ns)
                        for f in glob.glob(os.path.join(s.dir, "runs", "*", "summary.json"))}
                left = len(kept)
                print("shard %d killed with SIGKILL after %d of its runs; started again" % (s.k, left))
                again = Shard(args, sweep, s.k)
                again.first_run_s = s.first_run_s
                again.cpu_s = s.cpu_s
                again.killed_with = left
                again.kept = kept
                running.append(again)
                continue
            if s.status != 0:
                fail("shard %d exited with %s (see %s)" % (s.k, s.status, s.log.name))
            done.append(s)
    shards_s = time.monotonic() - t0
    if not killed:
        fail("shard %d finished before it could be killed" % victim)

    peaks, plans, firsts = [], [], []
    for s in done:
        with open(s.log.name) as f:
            text = f.read()
        m = PEAK.findall(text)
        if not m:
            fail("shard %d printed no peak memory" % s.k)
        peaks.append(max(float(x) for x in m))
        plans.append(os.path.getsize(os.path.join(s.dir, "plan.json")))
        firsts.append(s.first_run_s)
        with open(os.path.join(s.dir, "plan.json")) as f:
            plan = json.load(f)
        expected = (args.runs - s.k + args.shards) // args.shards
        if plan["shard"] != {"k": s.k, "n": args.shards} or len(plan["runs"]) != expected:
            fail("shard %d's plan.json lists %d runs, not its own %d" % (s.k, len(plan["runs"]), expected))
        if hasattr(s, "killed_with"):
            if "resuming: %d of" % s.killed_with not in text:
                fail("the resumed shard did not resume from its %d finished runs" % s.killed_with)
            again = [f for f, was in s.kept.items() if (os.stat(f).st_ino, os.stat(f).st_mtime_ns) != was]
            if again:
                fail("the resumed shard ran %d finished runs again, the first %s" % (len(again), again[0]))
    cpu = sum(s.cpu_s for s in done)
    # The bound on a shard's memory (not a time: that is measured, not asserted).
    if max(peaks) >= 50:
        fail("a shard's peak memory was %.1f MiB, not under 50" % max(peaks))

    shard_dirs = sorted(glob.glob(os.path.join(args.work, "shards", "shard_*")))
    merged, merge_s, merge_mib = merge(args, shard_dirs, "merged")
    check_merged(args, merged)
    disk = du(os.path.join(args.work, "shards"))
    print("%d runs in %d shards, %d at a time: %.1f s wall, %.3f s of CPU a run (%.1f runs/s)"
          % (args.runs, args.shards, args.jobs, shards_s, cpu / args.runs, args.runs / shards_s))
    print("shard start: first run after %.3f s at most (median %.3f s); peak memory %.1f MiB at most; "
          "plan.json %.1f kB at most" % (max(firsts), sorted(firsts)[len(firsts) // 2], max(peaks), max(plans) / 1000))
    print("disk: %.2f GB in all, %.1f kB a run" % (disk / 1e9, disk / args.runs / 1000))
    print("merge of %d shard folders: %.1f s wall, peak memory %.1f MiB; results.csv %.1f MB"
          % (len(shard_dirs), merge_s, merge_mib, os.path.getsize(os.path.join(merged, "results.csv")) / 1e6))
    if args.remerge:
        dirs = relayout(args, sweep, args.remerge)
        remerged, remerge_s, remerge_mib = merge(args, dirs, "remerged")
        check_merged(args, remerged)
        with open(os.path.join(merged, "results.csv")) as a, open(os.path.join(remerged, "results.csv")) as b:
            if a.read() != b.read():
                fail("the merge of %d shard folders differs from the merge of %d" % (args.remerge, args.shards))
        print("merge of %d shard folders: %.1f s wall, peak memory %.1f MiB; results.csv the same bytes"
              % (len(dirs), remerge_s, remerge_mib))
    print("sweep_at_scale: all checks hold")


def merge(args, shard_dirs, name):
    """sweep-merge of shard_dirs into work/name: (folder, wall s, peak MiB)."""
    t0 = time.monotonic()
    merged = os.path.join(args.work, name)
    p = subprocess.Popen([args.binary, "sweep-merge", *shard_dirs, "--out", merged],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    _, status, use = os.wait4(p.pid, 0)
    err = p.stderr.read()
    if os.waitstatus_to_exitcode(status) != 0:
        fail("sweep-merge: " + err.strip())
    return merged, time.monotonic() - t0, use.ru_maxrss / 1024


def relayout(args, sweep, m):
    """The finished runs as m shard folders: hard links to the run folders'
    files, the sweep file's snapshot and a plan.json for shard K of m as the
    sweep writes it (its run ids and values taken from the first layout's
    plans), so that sweep-merge reads them as it reads shards that ran."""
    src, values = {}, {}
    for d in glob.glob(os.path.join(args.work, "shards", "shard_*")):
        with open(os.path.join(d, "plan.json")) as f:
            plan = json.load(f)
        for r in plan["runs"]:
            src[int(r["id"][4:])] = os.path.join(d, "runs", r["id"])
            values[int(r["id"][4:])] = r["values"]
    head = {k: plan[k] for k in ("name", "scenario", "set", "keys", "run_count")}
    dirs = []
    for k in range(1, m + 1):
        out = os.path.join(args.work, "relayout", "shard_%d" % k)
        runs = []
        for i in range(k - 1, args.runs, m):
            to = os.path.join(out, "runs", os.path.basename(src[i]))
            os.makedirs(to)
            for f in os.listdir(src[i]):
                os.link(os.path.join(src[i], f), os.path.join(to, f))
            runs.append(json.dumps({"id": os.path.basename(src[i]), "values": values[i]}, separators=(",", ":")))
        shutil.copy(sweep, os.path.join(out, "sweep.yaml"))
        text = json.dumps(dict(head, shard={"k": k, "n": m}), separators=(",", ":"))[:-1]
        with open(os.path.join(out, "plan.json"), "w") as f:
            f.write(text + ',\n"runs": [\n  ' + ",\n  ".join(runs) + "\n]}\n")
        dirs.append(out)
    return dirs


def check_merged(args, merged):
    with open(os.path.join(merged, "results.csv")) as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    if len(rows) != args.runs:
        fail("results.csv has %d rows for %d runs" % (len(rows), args.runs))
    status_col = header.index("status")
    bad = [r[0] for r in rows if r[status_col] != "ok"]
    if bad:
        fail("%d runs are not ok, the first %s" % (len(bad), bad[0]))
    ids = [r[0] for r in rows]
    if ids != ["run_%04d" % i for i in range(args.runs)]:
        fail("results.csv's run ids are not every run in order")
    # Spot checks of the values against the sweep file's expansion.
    mu_count = args.runs // 100
    for i in (0, 1, args.runs // 3, args.runs - 1):
        mass = 0.08 + (i // mu_count) / 99 * 0.04
        mu = 0.3 + (i % mu_count) / (mu_count - 1) * 0.4
        if abs(float(rows[i][1]) - mass) > 1e-9 or abs(float(rows[i][2]) - mu) > 1e-9:
            fail("run %d's values %s, %s are not the sweep's %g, %g" % (i, rows[i][1], rows[i][2], mass, mu))


if __name__ == "__main__":
    main()
