#!/usr/bin/env python3
"""Runs every scenario in scenarios/paper/ (the thesis's section 4.2
experiments) and prints a Markdown table comparing the velocity and the
torque controllers: convergence, settle time, final errors, overshoot, the
RMS tension-tracking error of each tether and its tension's std over the
last 20 s (the hold). With --scenarios scenarios/winch, the same experiments
with two fixed winches (their torque and speed trackers). Standard library only.

    scripts/paper_table.py [--binary build/tethersim] [--jobs N] [--out DIR] [--set key=value ...]
                           [--write PAGE --section NAME]

With --set the overrides apply to every run, e.g. the five-fold tighter
tolerances: --set control.angle_tolerance_rad=0.02 --set control.x_tolerance_m=0.01
With --write the tables also replace the section NAME of PAGE (between
<!-- BEGIN NAME: ... --> and <!-- END NAME -->), headed by the commit, the
date and the build they were measured with; docs/validation.md holds the
sections paper-thesis and paper-tight:

    scripts/paper_table.py --jobs 2 --write docs/validation.md --section paper-thesis
    scripts/paper_table.py --jobs 2 --set control.angle_tolerance_rad=0.02 --set control.x_tolerance_m=0.01
        --write docs/validation.md --section paper-tight   # (one line)
"""
import argparse
import concurrent.futures
import csv
import glob
import json
import os
import statistics
import subprocess
import time
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _doc_section import stamp, write_section  # noqa: E402
from _run_files import find_table, open_table  # noqa: E402

CASES = [("rotate", "-0.5 rad"), ("translate", "0.3 m (with -0.08 rad)"), ("rotate_translate_05", "-0.5 rad, 0.3 m"),
         ("rotate_translate_06", "-0.6 rad, 0.3 m"), ("rotate_translate_04", "-0.4 rad, 0.3 m")]


def run_one(binary, scenario, out_dir, sets):
    name = os.path.splitext(os.path.basename(scenario))[0]
    out = os.path.join(out_dir, name)
    cmd = [binary, "run", scenario, "--quiet", "--out", out]
    for s in sets:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    summary_path = os.path.join(out, "summary.json")
    if not os.path.exists(summary_path):
        return name, {"error": proc.stderr.strip() or f"exit {proc.returncode}"}
    return name, json.load(open(summary_path))


def hold_noise(out_dir, name, tethers, window_s=20.0):
    """Each tether's tension std over the run's last window_s (the hold), in N."""
    path = find_table(os.path.join(out_dir, name), "timeseries", (".csv", ".csv.gz"))
    try:
        with open_table(path or os.path.join(out_dir, name, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
    except OSError:
        return [None] * len(tethers)
    end = float(rows[-1]["time_s"]) if rows else 0.0
    out = []
    for t in tethers:
        v = [float(r[t + "_tension_N"]) for r in rows if float(r["time_s"]) >= end - window_s]
        out.append(statistics.pstdev(v) if len(v) > 1 else None)
    return out


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default="build/tethersim")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--out", default="out/paper")
    ap.add_argument("--set", action="append", default=[], dest="sets")
    ap.add_argument("--scenarios", default="scenarios/paper")
    ap.add_argument("--write", metavar="PAGE", help="also write the tables into a section of this Markdown page")
    ap.add_argument("--section", default="paper", help="the section of PAGE to write (default: paper)")
    args = ap.parse_args()
    files = sorted(glob.glob(os.path.join(args.scenarios, "*.yaml")))
    if not files:
        sys.exit(f"no scenarios in {args.scenarios}")
    t0 = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as ex:
        results = dict(ex.map(lambda f: run_one(args.binary, f, args.out, args.sets), files))
    wall_s = time.monotonic() - t0

    lines = []
    emit = lines.append   # the tables are collected, then printed and written
    emit("| case | controller | converged | settle time (s) | final angle error (rad) | final x error (m) | "
          "angle overshoot (rad) | x overshoot (m) | tension RMS error t1 / t2 (N) | tension std, last 20 s, t1 / t2 (N) | "
          "out-of-reach steps | real-time factor |")
    emit("|---|---|---|---|---|---|---|---|---|---|---|---|")
    failures = 0
    for case, label in CASES:
        for ctl in ("velocity", "torque", "speed"):
            s = results.get(f"{case}_{ctl}")
            if s is None:
                continue
            if "error" in s or "control" not in s:
                failures += 1
                msg = s.get("error") or s.get("failure", {}).get("message", "no control summary")
                emit(f"| {label} | {ctl} | failed: {msg} | | | | | | | | | |")
                continue
            c = s["control"]
            rms = " / ".join(fmt(t.get("tracking_rms_error_N"), ".3f") for t in s["tethers"])
            noise = " / ".join(fmt(v, ".4f") for v in hold_noise(args.out, f"{case}_{ctl}", [t["name"] for t in s["tethers"]]))
            failures += 0 if c["converged"] else 1
            emit(f"| {label} | {ctl} | {'yes' if c['converged'] else 'no'} | {fmt(c['settle_time_s'], '.1f')} | "
                  f"{c['final_angle_error_rad']:+.3f} | {c['final_x_error_m']:+.3f} | {c['angle_overshoot_rad']:.3f} | "
                  f"{c['x_overshoot_m']:.3f} | {rms} | {noise} | {c['infeasible_steps']} | {s['real_time_factor']:.1f} |")
    # Scenes of the folder outside the table (scenarios/winch/'s mixed team and
    # heavy block): listed; only a run that failed counts against the exit status.
    shown = {f"{case}_{ctl}" for case, _ in CASES for ctl in ("velocity", "torque", "speed")}
    others = sorted(n for n in results if n not in shown)
    if others:
        emit("\n| other scene | converged | settle time (s) | final angle error (rad) | final x error (m) | real-time factor |")
        emit("|---|---|---|---|---|---|")
    for name in others:
        s = results[name]
        if "error" in s or "failure" in s:
            failures += 1
            emit(f"| {name} | failed: {s.get('error') or s['failure']['message']} | | | | |")
        elif "control" in s and s["control"].get("enabled", True) and "converged" in s["control"]:
            c = s["control"]   # not counted: some are meant not to converge (heavy_rotate_robots)
            emit(f"| {name} | {'yes' if c['converged'] else 'no'} | {fmt(c['settle_time_s'], '.1f')} | "
                  f"{c['final_angle_error_rad']:+.3f} | {c['final_x_error_m']:+.3f} | {s['real_time_factor']:.1f} |")
        else:
            emit(f"| {name} | (no controller) | | | | {s['real_time_factor']:.1f} |")
    emit(f"\n{len(files)} runs in {wall_s:.0f} s of wall time with {args.jobs} jobs")
    text = "\n".join(lines)
    print(text)
    if args.write:
        sets = " ".join(f"`--set {x}`" for x in args.sets) or "no overrides"
        head = (f"{stamp(args.binary)} `{args.scenarios}`, {sets}: `python3 scripts/paper_table.py --jobs {args.jobs}"
                + "".join(f" --set {x}" for x in args.sets) + f" --write PAGE --section {args.section}`.\n\n")
        write_section(args.write, args.section, head + text, "scripts/paper_table.py")
        print(f"wrote section {args.section} of {args.write}", file=sys.stderr)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
