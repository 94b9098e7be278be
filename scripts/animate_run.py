#!/usr/bin/env python3
"""Renders a side view (x-z) animation of a run as a GIF: the block, the
tethers (from tether_links.csv: run with --set output.tether_links=true), the
robots, with the time and the tensions shown. Also writes the first frame
and the last as PNGs.

    python3 scripts/animate_run.py RUN_DIR [--out FILE.gif] [--fps 20] [--every 1]
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _mpl  # noqa: E402

plt, np = _mpl.load()
from matplotlib import animation  # noqa: E402
from matplotlib.patches import Polygon, Rectangle  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--out")
    ap.add_argument("--fps", type=int, default=20)
    ap.add_argument("--every", type=int, default=0, help="use every N-th row (default: about fps rows per second)")
    ap.add_argument("--block-size", nargs=2, type=float, default=[0.30, 0.50], metavar=("X_M", "Z_M"))
    args = ap.parse_args()
    links_path = os.path.join(args.run_dir, "tether_links.csv")
    if not os.path.exists(links_path):
        sys.exit(f"{links_path} is missing: run the scenario with --set output.tether_links=true")
    d = _mpl.read_csv(os.path.join(args.run_dir, "timeseries.csv"))
    links = _mpl.read_csv(links_path)
    summary = json.load(open(os.path.join(args.run_dir, "summary.json")))
    tethers = [c[: -len("_block_end_N")] for c in d if c.endswith("_block_end_N")]
    robots = [c[: -len("_heading_rad")] for c in d if c.endswith("_heading_rad")]
    t = d["time_s"]
    n = len(t)
    dt = t[1] - t[0] if n > 1 else 1.0
    every = args.every or max(1, int(round(1.0 / (args.fps * dt))))
    frames = list(range(0, n, every))
    hx, hz = args.block_size[0] / 2, args.block_size[1] / 2

    xs = np.concatenate([links[c] for c in links if c.endswith("_x_m")] + [d[r + "_x_m"] for r in robots])
    zs = np.concatenate([links[c] for c in links if c.endswith("_z_m")])
    x_lo, x_hi = np.nanmin(xs) - 0.15, np.nanmax(xs) + 0.15
    z_hi = max(np.nanmax(zs), 2 * hz) + 0.15
    fig, ax = plt.subplots(figsize=(8, 8 * (z_hi + 0.05) / (x_hi - x_lo) + 0.8))
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(-0.05, z_hi)
    ax.set_aspect("equal")
    ax.axhline(0, color="0.3", lw=1)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    block = Polygon(np.zeros((4, 2)), closed=True, fc="#c9a66b", ec="k")
    ax.add_patch(block)
    lines = {name: ax.plot([], [], "-o", ms=2, lw=1.5)[0] for name in tethers}
    bots = {r: ax.add_patch(Rectangle((0, 0), 0.14, 0.05, fc="#4a78b5", ec="k")) for r in robots}
    text = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", family="monospace", fontsize=9)
    ax.set_title(summary.get("scenario", ""))

    def draw(k):
        i = frames[k]
        c = np.array([d["block_x_m"][i], d["block_z_m"][i]])
        a = d["block_angle_rad"][i]  # about +y: x -> (cos a, -sin a) in (x, z)
        R = np.array([[np.cos(a), np.sin(a)], [-np.sin(a), np.cos(a)]])
        corners = np.array([[-hx, -hz], [hx, -hz], [hx, hz], [-hx, hz]]) @ R.T + c
        block.set_xy(corners)
        for name in tethers:
            px = [links[col][i] for col in links if col.startswith(name + "_p") and col.endswith("_x_m")]
            pz = [links[col][i] for col in links if col.startswith(name + "_p") and col.endswith("_z_m")]
            lines[name].set_data(px, pz)
        for r in robots:
            bots[r].set_xy((d[r + "_x_m"][i] - 0.07, 0.0))
        tens = "  ".join(f"{name} {d[name + '_tension_N'][i]:.2f} N" for name in tethers)
        text.set_text(f"t = {t[i]:6.2f} s   angle = {a:+.3f} rad\n{tens}")
        return [block, text, *lines.values(), *bots.values()]

    out = args.out or os.path.join(args.run_dir, "animation.gif")
    base = os.path.splitext(out)[0]
    draw(0)
    fig.savefig(base + "_first.png", dpi=100)
    draw(len(frames) - 1)
    fig.savefig(base + "_last.png", dpi=100)
    anim = animation.FuncAnimation(fig, draw, frames=len(frames), blit=False)
    anim.save(out, writer=animation.PillowWriter(fps=args.fps))
    print(f"wrote {out} ({len(frames)} frames), {base}_first.png, {base}_last.png")


if __name__ == "__main__":
    main()
