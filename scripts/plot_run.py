#!/usr/bin/env python3
"""Draws the thesis's figure set for one run folder (timeseries.csv and
summary.json from `tethersim run`) as PNGs in that folder (or --out):

  tensions.png  desired and measured tension of each tether over time
  block.png     block angle and x position over time, with the target lines
  robots.png    robot positions over time

    python3 scripts/plot_run.py RUN_DIR [--out DIR]
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _mpl  # noqa: E402

plt, np = _mpl.load()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--out")
    args = ap.parse_args()
    out = args.out or args.run_dir
    os.makedirs(out, exist_ok=True)
    csv_path = os.path.join(args.run_dir, "timeseries.csv")
    if not os.path.exists(csv_path):
        csv_path = os.path.join(args.run_dir, "timeseries.partial.csv")
    d = _mpl.read_csv(csv_path)
    summary = json.load(open(os.path.join(args.run_dir, "summary.json")))
    t = d["time_s"]
    tethers = [c[: -len("_block_end_N")] for c in d if c.endswith("_block_end_N")]
    robots = [c[: -len("_heading_rad")] for c in d if c.endswith("_heading_rad")]
    title = summary.get("scenario", "")

    fig, axes = plt.subplots(len(tethers), 1, figsize=(9, 2.6 * len(tethers)), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], tethers):
        ax.plot(t, d[name + "_tension_N"], lw=0.8, label="measured (mean of end sensors)")
        if name + "_desired_N" in d:
            ax.plot(t, d[name + "_desired_N"], lw=1.2, label="desired")
        ax.set_ylabel(f"{name} tension [N]")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle(f"{title}: tether tensions")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "tensions.png"), dpi=110)
    plt.close(fig)

    control = summary.get("control")
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    a1.plot(t, d["block_angle_rad"], lw=1.2, label="block angle")
    a2.plot(t, d["pivot_x_m"], lw=1.2, label="pivot edge x")
    a2.plot(t, d["block_x_m"], lw=0.8, ls="--", label="block centre x")
    if control:
        a1.axhline(control["target_angle_rad"], color="k", lw=0.8, ls=":", label="target")
        a2.axhline(d["pivot_x_m"][0] + control["target_dx_m"], color="k", lw=0.8, ls=":", label="target")
    a1.set_ylabel("angle [rad]")
    a2.set_ylabel("x [m]")
    a2.set_xlabel("time [s]")
    for a in (a1, a2):
        a.grid(alpha=0.3)
        a.legend(loc="best", fontsize=8)
    fig.suptitle(f"{title}: block pose")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "block.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(9, 3.2))
    for name in robots:
        ax.plot(t, d[name + "_x_m"], lw=1.2, label=f"{name} x")
    ax.plot(t, d["block_x_m"], lw=1.0, ls="--", label="block x")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("x [m]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.suptitle(f"{title}: robot positions")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "robots.png"), dpi=110)
    plt.close(fig)
    print(f"wrote tensions.png, block.png, robots.png in {out}")


if __name__ == "__main__":
    main()
