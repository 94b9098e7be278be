#!/usr/bin/env python3
"""Runs bench/world_benchmark (built with -DTETHERSIM_BUILD_BENCHMARKS=ON, which
scripts/setup.sh does) and prints a Markdown table: steps per second,
real-time factor (simulated seconds per wall second), nanoseconds per link
per step and the constraint solver's mean iterations per step, for each
scene, and the largest tether stretch where a case reports it (the peers'
scene). Other arguments go to the benchmark binary, e.g.
--benchmark_filter=TetherOnly. One process, so ratios between rows are fair.

    scripts/run_benchmarks.py [--build build] [--write PAGE [--section NAME]] [benchmark options]

With --write the table also replaces the section NAME (default: benchmarks)
of PAGE, headed by the commit, the date and the build it was measured with:
`python3 scripts/run_benchmarks.py --write docs/benchmarks.md` regenerates
the table of docs/benchmarks.md. Measure on an otherwise idle machine.
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _doc_section import stamp, write_section  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build", help="the build folder (bench/world_benchmark and tethersim)")
    ap.add_argument("--write", metavar="PAGE", help="also write the table into a section of this Markdown page")
    ap.add_argument("--section", default="benchmarks", help="the section of PAGE to write (default: benchmarks)")
    args, bench_args = ap.parse_known_args()
    cmd = [os.path.join(args.build, "bench", "world_benchmark"), "--benchmark_format=json",
           "--benchmark_min_time=1"] + bench_args
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    data = json.loads(out)
    ctx = data["context"]
    lines = [f"{ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz; the benchmark library's build "
             f"{ctx.get('library_build_type')} (tethersim is built Release).", "",
             "| benchmark | steps/s | real-time factor | ns per link per step | solver iterations | max stretch |",
             "|---|---|---|---|---|---|"]
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            lines.append(f"| {b['name']} | error: {b.get('error_message')} | | | | |")
            continue
        stretch = f"{b['max_stretch_pct']:.3f} %" if "max_stretch_pct" in b else ""
        its = f"{b['solver_iterations']:.1f}" if b.get("solver_iterations") else ""
        lines.append(f"| {b['name']} | {b['steps_per_s']:.0f} | {b['real_time_factor']:.1f} | "
                     f"{b['ns_per_link_step']:.0f} | {its} | {stretch} |")
    text = "\n".join(lines)
    print(text)
    if args.write:
        given = " ".join(bench_args)
        head = (f"{stamp(os.path.join(args.build, 'tethersim'))} `python3 scripts/run_benchmarks.py"
                + (f" {given}" if given else "") + "`.\n\n")
        write_section(args.write, args.section, head + text, "scripts/run_benchmarks.py")
        print(f"wrote section {args.section} of {args.write}", file=sys.stderr)


if __name__ == "__main__":
    main()
