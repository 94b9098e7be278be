#!/usr/bin/env python3
"""Soak test (not part of the default test run): the block held at -0.5 rad
(scenarios/control/hold_velocity.yaml) for one simulated hour. Prints the
largest drift of the block angle from the target after the first minute, the
wall time, and the peak memory of a one-minute run against the one-hour run
(flat memory: the ratio stays near 1). Standard library only.

    scripts/soak.py [--binary build/tethersim] [--hours 1] [--scenario FILE]
"""
import argparse
import csv
import os
import resource
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _run_files import find_table, open_table  # noqa: E402


def run(binary, scenario, seconds, out):
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    t0 = time.monotonic()
    proc = subprocess.run([binary, "run", scenario, "--quiet", "--out", out, "--set", f"duration_s={seconds}",
                           "--set", "output.rate_hz=10"], capture_output=True, text=True)
    wall = time.monotonic() - t0
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    if proc.returncode != 0:
        sys.exit(f"run failed: {proc.stderr.strip()}")
    return wall, max(peak, before)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default="build/tethersim")
    ap.add_argument("--hours", type=float, default=1.0)
    ap.add_argument("--scenario", default="scenarios/control/hold_velocity.yaml")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        _, rss_short = run(args.binary, args.scenario, 60, os.path.join(tmp, "short"))
        wall, rss_long = run(args.binary, args.scenario, 3600 * args.hours, os.path.join(tmp, "long"))
        with open_table(find_table(os.path.join(tmp, "long"), "timeseries", (".csv", ".csv.gz"))) as f:
            rows = list(csv.DictReader(f))
    target = -0.5
    drift = max(abs(float(r["block_angle_rad"]) - target) for r in rows if float(r["time_s"]) >= 60)
    final = float(rows[-1]["block_angle_rad"])
    print(f"simulated {3600 * args.hours:.0f} s in {wall:.0f} s wall ({3600 * args.hours / wall:.1f}x real time)")
    print(f"largest drift from {target} rad after the first minute: {drift:.4f} rad (target < 0.02); final {final:.4f} rad")
    print(f"peak RSS: 60 s run {rss_short / 1024:.1f} MiB, {args.hours:g} h run {rss_long / 1024:.1f} MiB "
          f"(ratio {rss_long / rss_short:.2f})")
    sys.exit(0 if drift < 0.02 else 1)


if __name__ == "__main__":
    main()
