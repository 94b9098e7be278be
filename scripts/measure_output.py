#!/usr/bin/env python3
"""Measures what EstimateRunOutput (src/app/output_estimate.cpp) assumes: the
mean bytes per CSV cell of timeseries.csv and tether_links.csv, their gzip
ratio under output.compress, and the size of the other files of a run folder
(summary.json, scene.json, resolved_scenario.yaml) against the numbers of
tethers and robots, over the shipped scenarios run for --duration seconds.

    python3 scripts/measure_output.py build/tethersim [--duration 5]
"""
import argparse
import glob
import gzip
import json
import os
import subprocess
import sys
import tempfile


def cells(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        header = f.readline()
        n_cols = header.count(",") + 1
        body = f.read()
    rows = body.count("\n")
    return len(header), len(body), rows * n_cols


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binary")
    ap.add_argument("--duration", type=float, default=5.0)
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    scenarios = sorted(p for p in glob.glob(os.path.join(root, "scenarios", "**", "*.yaml"), recursive=True)
                       if "/sweeps/" not in p)
    tot = {"ts": [0, 0, 0], "links": [0, 0, 0]}
    other = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, sc in enumerate(scenarios):
            plain, packed = os.path.join(tmp, f"p{k}"), os.path.join(tmp, f"z{k}")
            base = [args.binary, "run", sc, "--quiet", "--set", f"duration_s={args.duration}",
                    "--set", "output.tether_links=true"]
            rp = subprocess.run(base + ["--out", plain], capture_output=True).returncode
            rz = subprocess.run(base + ["--set", "output.compress=true", "--out", packed], capture_output=True).returncode
            if rp != 0 or rz != 0:
                print(f"skipped {os.path.relpath(sc, root)}: exit {rp}, {rz}", file=sys.stderr)
                continue
            for key, stem in (("ts", "timeseries"), ("links", "tether_links")):
                _, body, n = cells(os.path.join(plain, stem + ".csv"))
                tot[key][0] += body
                tot[key][1] += n
                tot[key][2] += os.path.getsize(os.path.join(packed, stem + ".csv.gz"))
                tot[key].append(os.path.getsize(os.path.join(plain, stem + ".csv")))
            sizes = sum(os.path.getsize(os.path.join(plain, f))
                        for f in ("summary.json", "scene.json", "resolved_scenario.yaml"))
            with open(os.path.join(plain, "scene.json")) as f:
                scene = json.load(f)
            features = [1, len(scene["tethers"]), len(scene["robots"]), scene["control"] is not None,
                        scene["block"].get("shape") == "cylinder"]
            other.append((features, sizes, os.path.relpath(sc, root)))
    for key in ("ts", "links"):
        body, n, gz = tot[key][:3]
        whole = sum(tot[key][3:])
        print(f"{key}: {body / n:.3f} bytes per cell over {n} cells; gzip ratio {gz / whole:.4f}")
    for f, b, name in other:
        print(f"other: {f[1]} tethers {f[2]} robots control {int(f[3])} cylinder {int(f[4])}: {b} bytes  {name}")
    coef = least_squares([f for f, _, _ in other], [b for _, b, _ in other])
    print("other fit: base {:.0f} + {:.0f} per tether + {:.0f} per robot + {:.0f} with control "
          "+ {:.0f} for a cylinder".format(*coef))
    err = [(sum(c * x for c, x in zip(coef, f)) - b) / b for f, b, _ in other]
    print(f"other fit: relative error {min(err):+.3f} .. {max(err):+.3f}")


def least_squares(rows, y):
    """The coefficients c minimising |rows c - y| (normal equations, Gauss-Jordan)."""
    n = len(rows[0])
    a = [[sum(r[i] * r[j] for r in rows) for j in range(n)] + [sum(r[i] * v for r, v in zip(rows, y))] for i in range(n)]
    for i in range(n):
        p = max(range(i, n), key=lambda k: abs(a[k][i]))
        a[i], a[p] = a[p], a[i]
        for k in range(n):
            if k != i:
                f = a[k][i] / a[i][i]
                a[k] = [x - f * z for x, z in zip(a[k], a[i])]
    return [a[i][n] / a[i][i] for i in range(n)]

if __name__ == "__main__":
    main()
