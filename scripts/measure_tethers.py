#!/usr/bin/env python3
"""Measures tether constructions on the suspended-block scene (thesis Example 1:
a 0.1 kg block hung from two 20-link, 0.5 m tethers at 30 degrees) and prints a
Markdown table: block-end tension error against the exact heavy-chain answer
(0.58077 N, the catenary that tests/statics_test.cpp computes), stretch, noise (std/mean of the mean tension over the last 5 s),
and speed. Uses only the standard library.

    scripts/measure_tethers.py [--binary build/tethersim]
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _run_files import find_table, open_table  # noqa: E402

EXACT_N = 0.580770
SCENARIO = "scenarios/statics/suspended_symmetric.yaml"
SI, DZ = "sequential_impulse", "dantzig"
# (construction, solver, iterations, split impulse, direct pins)
CASES = [
    ("multibody", SI, 3, True, True), ("multibody", SI, 10, True, True), ("multibody", SI, 50, True, True),
    ("multibody", SI, 10, True, False), ("multibody", SI, 20, True, False), ("multibody", SI, 50, True, False),
    ("multibody", SI, 100, True, False), ("multibody", DZ, 50, True, False),
    ("tree", SI, 3, True, True), ("tree", SI, 10, True, True),
    ("tree", SI, 10, True, False), ("tree", SI, 20, True, False), ("tree", SI, 50, True, False),
    ("tree", SI, 100, True, False), ("tree", DZ, 50, True, False),
    ("rigid_chain", SI, 10, True, False), ("rigid_chain", SI, 20, True, False), ("rigid_chain", SI, 50, True, False),
    ("rigid_chain", SI, 100, True, False),
]


def run(binary, construction, solver, iterations, split, direct):
    with tempfile.TemporaryDirectory() as out:
        cmd = [binary, "run", SCENARIO, "--quiet", "--out", out, "--set", f"tether.construction={construction}",
               "--set", f"solver.type={solver}", "--set", f"solver.iterations={iterations}", "--set", f"solver.split_impulse={'true' if split else 'false'}",
               "--set", f"solver.direct_pins={'true' if direct else 'false'}", "--set", "output.rate_hz=1000"]
        rc = subprocess.run(cmd, capture_output=True, text=True).returncode
        summary = json.load(open(os.path.join(out, "summary.json")))
        if rc != 0:
            return {"failed": summary.get("failure", {}).get("message", f"exit {rc}")}
        with open_table(find_table(out, "timeseries", (".csv", ".csv.gz"))) as f:
            rows = list(csv.DictReader(f))
    t_end = float(rows[-1]["time_s"])
    settled = [r for r in rows if float(r["time_s"]) >= 1.0]
    last5 = [r for r in rows if float(r["time_s"]) >= t_end - 5.0]
    block = statistics.mean(float(r["left_block_end_N"]) for r in settled)
    stretch = max(float(r["left_stretch"]) for r in settled)
    mean_t = [float(r["left_tension_N"]) for r in last5]
    return {"block": block, "err": 100 * (block / EXACT_N - 1), "stretch": 100 * stretch,
            "noise": 100 * statistics.pstdev(mean_t) / statistics.mean(mean_t),
            "sps": summary["steps"] / summary["wall_s"], "rtf": summary["real_time_factor"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default="build/tethersim")
    args = ap.parse_args()
    print(f"| construction | solver | iterations | split impulse | direct pins | block-end N | error vs {EXACT_N} N | "
          "max stretch | noise (std/mean, 5 s) | steps/s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for c, solver, it, split, direct in CASES:
        m = run(args.binary, c, solver, it, split, direct)
        if "failed" in m:
            print(f"| {c} | {solver} | {it} | {split} | {direct} | failed: {m['failed']} | | | | |")
        else:
            print(f"| {c} | {solver} | {it} | {split} | {direct} | {m['block']:.4f} | {m['err']:+.3f} % | "
                  f"{m['stretch']:.4f} % | {m['noise']:.3f} % | {m['sps']:.0f} |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
