#!/usr/bin/env python3
"""The task battery (docs/control.md, "Task battery"): runs the seeded sweeps
of scenarios/battery/ (each run plans its robots' attachments and starts, then
runs the plan: plan.before_run) and prints the table: planned and converged
(entered the tolerances and stayed, at least control.settle_hold_s), planned
and failed, refused by the planner (exit 4), refused up front by the run's
analysis (exit 2), and faults (exit 3); and whether any run toppled the block
(its body z axis more than 1.2 rad from vertical at the end).

    python3 scripts/task_battery.py [--jobs N] [--out DIR] [--tethersim PATH]

The sweeps are ordinary `tethersim sweep` folders (resumable, shardable with
--shard and scripts/slurm_sweep.sh); --summarize-only reads folders already run.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SWEEPS = ["planar", "tilt"]


def tilt_of(summary):
    q = summary.get("final_block", {}).get("quaternion_wxyz")
    if not q:
        return None
    w, x, y, z = q
    # The body z axis's angle from world z: R[2][2] = 1 - 2 (x^2 + y^2).
    c = max(-1.0, min(1.0, 1.0 - 2.0 * (x * x + y * y)))
    return math.acos(c)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--out", default=os.path.join("out", "battery"))
    ap.add_argument("--tethersim", default=os.path.join(ROOT, "build", "tethersim"))
    ap.add_argument("--summarize-only", action="store_true")
    a = ap.parse_args()
    rows = []
    for name in SWEEPS:
        folder = os.path.join(a.out, name)
        if not a.summarize_only:
            cmd = [a.tethersim, "sweep", os.path.join(ROOT, "scenarios", "battery", name + ".yaml"), "--jobs",
                   str(a.jobs), "--out", folder]
            r = subprocess.run(cmd)
            if r.returncode not in (0, 1):
                sys.exit("task_battery: %s exited %d" % (" ".join(cmd), r.returncode))
        with open(os.path.join(folder, "results.csv"), newline="") as f:
            for row in csv.DictReader(f):
                row["sweep"] = name
                rd = os.path.join(folder, "runs", row["run_id"])
                sp = os.path.join(rd, "summary.json")
                row["tilt_rad"] = None
                if os.path.exists(sp):
                    with open(sp) as g:
                        row["tilt_rad"] = tilt_of(json.load(g))
                ep = os.path.join(rd, "error.json")
                row["exit_status"] = None
                if os.path.exists(ep):
                    with open(ep) as g:
                        row["exit_status"] = json.load(g).get("exit_status")
                rows.append(row)

    def kind(r):
        if r["status"] == "ok":
            return "planned, converged" if r["converged"] in ("true", "True", "1") else "planned, not converged"
        return {4: "refused by the planner", 2: "refused by the run's analysis", 3: "fault"}.get(r["exit_status"], "error")

    kinds = ["planned, converged", "planned, not converged", "refused by the planner", "refused by the run's analysis",
             "fault", "error"]
    print("| sweep | tasks | " + " | ".join(kinds) + " | toppled |")
    print("|---|---|" + "---|" * len(kinds) + "---|")
    for name in SWEEPS + ["all"]:
        sel = [r for r in rows if name == "all" or r["sweep"] == name]
        counts = [sum(1 for r in sel if kind(r) == k) for k in kinds]
        toppled = sum(1 for r in sel if r["tilt_rad"] is not None and r["tilt_rad"] > 1.2)
        print("| %s | %d | %s | %d |" % (name, len(sel), " | ".join(str(c) for c in counts), toppled))
    planned = [r for r in rows if r["status"] == "ok"]
    if planned:
        ok = sum(1 for r in planned if kind(r) == "planned, converged")
        print("\nof the planned: %d of %d converged and stayed (%.0f %%)" % (ok, len(planned), 100.0 * ok / len(planned)))
    print("\nnot converged:")
    for r in rows:
        if kind(r) == "planned, not converged":
            keys = [k for k in r if "." in k]
            print("  %s %s: %s; final angle error %s rad, x error %s m" % (
                r["sweep"], r["run_id"], ", ".join("%s=%s" % (k, r[k]) for k in keys), r.get("final_angle_error_rad"),
                r.get("final_x_error_m")))


if __name__ == "__main__":
    main()
