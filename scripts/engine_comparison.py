#!/usr/bin/env python3
"""The analogue of the thesis's figure 4.3 (Bullet against ODE): runs
scenarios/engine/tip_over.yaml with each constraint solver Bullet offers for
each tether construction and prints a Markdown table of how smooth the tether
tensions are while the block tips onto its side. Smoothness is the RMS of
the tension minus its 50 ms moving average (its high-frequency part), over
the time the block takes to tip to -1.45 rad. Standard library only.

    scripts/engine_comparison.py [--binary build/tethersim] [--out DIR]
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _run_files import find_table, open_table  # noqa: E402

SCENARIO = "scenarios/engine/tip_over.yaml"
RUNS = [("multibody", s) for s in ("sequential_impulse", "dantzig", "lemke", "pgs")] + \
       [("rigid_chain", s) for s in ("sequential_impulse", "nncg", "dantzig", "lemke", "pgs")]
WINDOW = 50  # samples at 1 kHz


def high_freq_rms(x):
    if len(x) <= WINDOW:
        return float("nan")
    acc, out = sum(x[:WINDOW]), []
    for i in range(WINDOW, len(x)):
        mean = acc / WINDOW
        out.append(x[i - WINDOW // 2] - mean)
        acc += x[i] - x[i - WINDOW]
    return math.sqrt(sum(v * v for v in out) / len(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default="build/tethersim")
    ap.add_argument("--out", default="out/engine")
    ap.add_argument("--timeout", type=float, default=120.0, help="wall seconds allowed per run")
    args = ap.parse_args()
    print("| construction | solver | tipped at (s) | mean tension t1 / t2 (N) | high-frequency RMS t1 / t2 (N) | "
          "max stretch t1 / t2 | wall s |")
    print("|---|---|---|---|---|---|---|")
    for construction, solver in RUNS:
        out = os.path.join(args.out, f"{construction}_{solver}")
        cmd = [args.binary, "run", SCENARIO, "--quiet", "--out", out, "--set", f"tether.construction={construction}",
               "--set", f"solver.type={solver}"]
        try:
            rc = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout).returncode
        except subprocess.TimeoutExpired:
            print(f"| {construction} | {solver} | not finished in {args.timeout:.0f} s of wall time | | | | |", flush=True)
            continue
        summary = json.load(open(os.path.join(out, "summary.json")))
        csv_path = find_table(out, "timeseries", (".csv", ".csv.gz") if rc == 0 else (".partial.csv", ".partial.csv.gz"))
        with open_table(csv_path) as f:
            rows = list(csv.DictReader(f))
        tipped = next((float(r["time_s"]) for r in rows if float(r["block_angle_rad"]) < -1.45), None)
        end = tipped if tipped is not None else float(rows[-1]["time_s"])
        window = [r for r in rows if 0.5 <= float(r["time_s"]) <= end]
        cells = []
        for key in ("tether1", "tether2"):
            t = [float(r[f"{key}_tension_N"]) for r in window]
            cells.append((sum(t) / max(len(t), 1), high_freq_rms(t)))
        stretch = " / ".join(f"{t['max_stretch'] * 100:.2f} %" for t in summary["tethers"])
        status = "" if rc == 0 else f" (stopped: {summary.get('failure', {}).get('message', rc)})"
        print(f"| {construction} | {solver}{status} | {tipped if tipped is not None else 'no'} | "
              f"{cells[0][0]:.3f} / {cells[1][0]:.3f} | {cells[0][1]:.4f} / {cells[1][1]:.4f} | {stretch} | "
              f"{summary['wall_s']:.1f} |", flush=True)


if __name__ == "__main__":
    main()
