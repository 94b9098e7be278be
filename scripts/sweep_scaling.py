#!/usr/bin/env python3
"""Measures how a sweep uses the machine: the wall time of a 20-run sweep with
--jobs 1 against --jobs 2 (parallel efficiency), and the sweep process's
peak memory for 20 against 200 runs (it should not grow with the number of
runs). Standard library only.

    scripts/sweep_scaling.py [--binary build/tethersim] [--duration 2]
"""
import argparse
import os
import re
import subprocess
import tempfile
import time


def sweep(binary, runs, jobs, duration, tmp, tag):
    spec = os.path.join(tmp, f"{tag}.yaml")
    with open(spec, "w") as f:
        f.write(f"name: {tag}\nset: [\"duration_s={duration}\"]\nparameters:\n"
                f"  - key: block.mass_kg\n    range: {{start: 0.08, stop: 0.12, count: {runs}}}\n")
    t0 = time.monotonic()
    p = subprocess.run([binary, "sweep", spec, "--jobs", str(jobs), "--out", os.path.join(tmp, tag)],
                       capture_output=True, text=True, check=True)
    wall = time.monotonic() - t0
    m = re.search(r"peak memory ([0-9.]+) MiB", p.stderr)
    return wall, float(m.group(1)) if m else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default="build/tethersim")
    ap.add_argument("--duration", type=float, default=2.0)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        w1, _ = sweep(args.binary, 20, 1, args.duration, tmp, "j1")
        w2, m20 = sweep(args.binary, 20, 2, args.duration, tmp, "j2")
        _, m200 = sweep(args.binary, 200, 2, 0.2, tmp, "m200")
    print(f"20 runs of {args.duration:g} s: --jobs 1 {w1:.1f} s, --jobs 2 {w2:.1f} s: ratio {w2 / w1:.3f} "
          f"(parallel efficiency {w1 / (2 * w2) * 100:.0f} %; target ratio <= 0.55)")
    print(f"sweep process peak memory: 20 runs {m20:.1f} MiB, 200 runs {m200:.1f} MiB")


if __name__ == "__main__":
    main()
