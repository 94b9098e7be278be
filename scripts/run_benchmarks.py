#!/usr/bin/env python3
"""Runs bench/world_benchmark (built with -DTETHERSIM_BUILD_BENCHMARKS=ON, which
scripts/setup.sh does) and prints a Markdown table: steps per second,
real-time factor (simulated seconds per wall second), nanoseconds per link
per step and the constraint solver's mean iterations per step, for each
scene, and the largest tether stretch where a case reports it (the peers'
scene). Extra arguments go to the benchmark binary, e.g.
--benchmark_filter=TetherOnly. One process, so ratios between rows are fair.
"""
import json
import subprocess
import sys

BIN = "build/bench/world_benchmark"


def main():
    cmd = [BIN, "--benchmark_format=json", "--benchmark_min_time=1"] + sys.argv[1:]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    data = json.loads(out)
    print(f"commit-independent context: {data['context'].get('num_cpus')} CPUs, "
          f"{data['context'].get('mhz_per_cpu')} MHz, build {data['context'].get('library_build_type')}")
    print()
    print("| benchmark | steps/s | real-time factor | ns per link per step | solver iterations | max stretch |")
    print("|---|---|---|---|---|---|")
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            print(f"| {b['name']} | error: {b.get('error_message')} | | | | |")
            continue
        stretch = f"{b['max_stretch_pct']:.3f} %" if "max_stretch_pct" in b else ""
        its = f"{b['solver_iterations']:.1f}" if b.get("solver_iterations") else ""
        print(f"| {b['name']} | {b['steps_per_s']:.0f} | {b['real_time_factor']:.1f} | {b['ns_per_link_step']:.0f} | {its} | {stretch} |")


if __name__ == "__main__":
    main()
