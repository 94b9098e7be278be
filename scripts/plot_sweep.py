#!/usr/bin/env python3
"""Plots a metric of a sweep (results.csv from `tethersim sweep`) against one
varied parameter (a line plot) or two (a heat map); runs that did not
converge are marked with x, failed runs with a red square.

    python3 scripts/plot_sweep.py SWEEP_DIR --metric settle_time_s [--x KEY] [--y KEY] [--out FILE.png]
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _mpl  # noqa: E402

plt, np = _mpl.load()
METRICS = ("status", "error", "converged", "settle_time_s", "final_angle_error_rad", "final_x_error_m",
           "angle_overshoot_rad", "x_overshoot_m", "tension_rms_error_N", "max_tension_N", "max_stretch",
           "infeasible_steps", "simulated_s", "wall_s", "real_time_factor")


def num(s):
    try:
        return float(s)
    except ValueError:
        return float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep_dir")
    ap.add_argument("--metric", default="settle_time_s")
    ap.add_argument("--x")
    ap.add_argument("--y")
    ap.add_argument("--out")
    args = ap.parse_args()
    rows = list(csv.DictReader(open(os.path.join(args.sweep_dir, "results.csv"))))
    if not rows:
        sys.exit("results.csv has no rows")
    params = [k for k in rows[0] if k != "run_id" and k not in METRICS]
    if args.metric not in rows[0]:
        sys.exit(f"no column {args.metric}; columns: {', '.join(rows[0])}")
    x = args.x or params[0]
    y = args.y or (params[1] if len(params) > 1 and not args.x else None)
    out = args.out or os.path.join(args.sweep_dir, f"{args.metric}.png")
    metric = np.array([num(r[args.metric]) for r in rows])
    conv = np.array([r.get("converged") == "true" for r in rows])
    failed = np.array([r["status"] != "ok" for r in rows])
    fig, ax = plt.subplots(figsize=(7, 5))
    if y is None:
        xv = np.array([num(r[x]) for r in rows])
        order = np.argsort(xv)
        ax.plot(xv[order], metric[order], "-o", label=args.metric)
        ax.plot(xv[~conv & ~failed], metric[~conv & ~failed], "kx", ms=10, label="not converged")
        ax.plot(xv[failed], np.zeros(failed.sum()), "rs", label="failed")
        ax.set_xlabel(x)
        ax.set_ylabel(args.metric)
        ax.legend()
        ax.grid(alpha=0.3)
    else:
        xs = sorted({num(r[x]) for r in rows})
        ys = sorted({num(r[y]) for r in rows})
        grid = np.full((len(ys), len(xs)), np.nan)
        for r, m in zip(rows, metric):
            grid[ys.index(num(r[y])), xs.index(num(r[x]))] = m
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
        fig.colorbar(im, ax=ax, label=args.metric)
        ax.set_xticks(range(len(xs)), [f"{v:.3g}" for v in xs])
        ax.set_yticks(range(len(ys)), [f"{v:.3g}" for v in ys])
        for r, c, f in zip(rows, conv, failed):
            i, j = ys.index(num(r[y])), xs.index(num(r[x]))
            if f:
                ax.text(j, i, "failed", ha="center", va="center", color="r", fontsize=8)
            elif not c:
                ax.text(j, i, "x", ha="center", va="center", color="w", fontsize=14)
        ax.set_xlabel(x)
        ax.set_ylabel(y)
    ax.set_title(f"{os.path.basename(os.path.normpath(args.sweep_dir))}: {args.metric}")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
