#!/usr/bin/env python3
"""Renders an animation of a run as a GIF, with a side view (x-z) and a top
view (x-y) side by side: the block (its 3-D pose from the block_qw..qz
columns, or block_angle_rad about +y in older runs; its size from
scene.json), the tethers link by link (from tether_links.csv: run with
--set output.tether_links=true), the robots (in the top view with their
headings), the target pose as a dashed outline, with the time and the
tensions shown. Also writes the first frame and the last as PNGs.

    python3 scripts/animate_run.py RUN_DIR [--out FILE.gif] [--fps 20] [--every N]
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _mpl  # noqa: E402
from _run_files import find_table  # noqa: E402

plt, np = _mpl.load()
from matplotlib import animation  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

# The box's 12 edges as pairs of corner indices (corner k has signs from its bits).
EDGES = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]


def box_corners(p, R, half):
    signs = np.array([[(1 if k & 1 else -1), (1 if k & 2 else -1), (1 if k & 4 else -1)] for k in range(8)])
    return (signs * half) @ R.T + p


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--out")
    ap.add_argument("--fps", type=int, default=20)
    ap.add_argument("--every", type=int, default=0, help="use every N-th row (default: about fps rows per second)")
    ap.add_argument("--block-size", nargs=3, type=float, metavar=("X_M", "Y_M", "Z_M"),
                    help="the block's size when the run has no scene.json (default 0.3 0.3 0.5)")
    args = ap.parse_args()
    links_path = find_table(args.run_dir, "tether_links")
    series_path = find_table(args.run_dir, "timeseries")
    if links_path is None or series_path is None:
        sys.exit(f"{os.path.join(args.run_dir, 'tether_links.csv')} is missing: run the scenario with "
                 "--set output.tether_links=true")
    d = _mpl.read_csv(series_path)
    links = _mpl.read_csv(links_path)
    summary = json.load(open(os.path.join(args.run_dir, "summary.json")))
    scene_path = os.path.join(args.run_dir, "scene.json")
    scene = json.load(open(scene_path)) if os.path.exists(scene_path) else {}
    half = np.array(args.block_size or scene.get("block", {}).get("size_m", [0.3, 0.3, 0.5])) / 2
    # The block's convex parts in its body frame (scene.json's block.parts: a
    # cylinder's prism, a mesh's parts); a box when the run has none.
    block = scene.get("block", {})
    is_box = args.block_size is not None or block.get("shape", "box") == "box" or "parts" not in block
    parts = [box_corners(np.zeros(3), np.eye(3), half)] if is_box else [np.array(q["vertices_m"]) for q in block["parts"]]
    chassis = scene.get("robot", {}).get("chassis_size_m", [0.14, 0.1, 0.03])
    tethers = [c[: -len("_block_end_N")] for c in d if c.endswith("_block_end_N")]
    robots = [c[: -len("_heading_rad")] for c in d if c.endswith("_heading_rad")]
    t = d["time_s"]
    n = len(t)
    # Older runs: no y columns (planar) are zeros.
    for r in robots:
        d.setdefault(r + "_y_m", np.zeros(n))
    d.setdefault("block_y_m", np.zeros(n))
    for name in tethers:
        for c in [c for c in links if c.startswith(name + "_p") and c.endswith("_x_m")]:
            links.setdefault(c[: -len("_x_m")] + "_y_m", np.zeros(len(links[c])))
    link_cols = {name: [[c for c in links if c.startswith(name + "_p") and c.endswith(ax)] for ax in ("_x_m", "_y_m", "_z_m")]
                 for name in tethers}
    dt = t[1] - t[0] if n > 1 else 1.0
    every = args.every or max(1, int(round(1.0 / (args.fps * dt))))
    frames = list(range(0, n, every))
    has_q = "block_qw" in d

    def block_pose(i):
        p = np.array([d["block_x_m"][i], d.get("block_y_m", np.zeros(n))[i], d["block_z_m"][i]])
        if has_q:
            R = _mpl.rotation([d["block_qw"][i], d["block_qx"][i], d["block_qy"][i], d["block_qz"][i]])
        else:
            a = d["block_angle_rad"][i]
            R = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
        return p, R

    # Extents over the whole run: links, robots, winch drums, block corners.
    drum_p = [np.array(t["end"]["point_m"]) for t in scene.get("tethers", []) if t.get("end", {}).get("type") == "winch"]
    pts = [np.column_stack([links[c] for c in cols]).reshape(-1) for name in tethers for cols in [link_cols[name][0]]]
    xs = np.concatenate(pts + [d[r + "_x_m"] for r in robots] + [p[:1] for p in drum_p])
    ys = np.concatenate([links[c] for name in tethers for c in link_cols[name][1]] + [d[r + "_y_m"] for r in robots]
                        + [p[1:2] for p in drum_p])
    zs = np.concatenate([links[c] for name in tethers for c in link_cols[name][2]] + [p[2:] for p in drum_p])
    def placed(p, R):
        return [v @ R.T + p for v in parts]

    corners = np.concatenate([c for i in (0, n - 1) for c in placed(*block_pose(i))])
    x_lo, x_hi = min(np.nanmin(xs), np.nanmin(corners[:, 0])) - 0.15, max(np.nanmax(xs), np.nanmax(corners[:, 0])) + 0.15
    y_lo, y_hi = min(np.nanmin(ys), np.nanmin(corners[:, 1])) - 0.15, max(np.nanmax(ys), np.nanmax(corners[:, 1])) + 0.15
    z_hi = max(np.nanmax(zs), np.nanmax(corners[:, 2])) + 0.15

    fig, (side, top) = plt.subplots(1, 2, figsize=(14, 7), gridspec_kw={"width_ratios": [1, 1]})
    side.set_xlim(x_lo, x_hi)
    side.set_ylim(-0.05, z_hi)
    side.axhline(0, color="0.3", lw=1)
    side.set_xlabel("x [m]")
    side.set_ylabel("z [m]")
    side.set_title("side (from -y)")
    top.set_xlim(x_lo, x_hi)
    top.set_ylim(y_lo, y_hi)
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    top.set_title("top")
    for ax in (side, top):
        ax.set_aspect("equal")
    target = (scene.get("control") or {}).get("target")
    if target:
        for tc in placed(np.array(target["p_m"]), _mpl.rotation(target["q_wxyz"])):
            for ax, (u, v) in ((side, (0, 2)), (top, (0, 1))):
                ax.add_patch(Polygon(_mpl.hull(tc[:, [u, v]]), closed=True, fill=False, ec="#3b6fd1", ls="--", lw=1))
    blocks = {ax: [ax.add_patch(Polygon(np.zeros((4, 2)), closed=True, fc="#c9a66b", ec="k", alpha=0.9)) for _ in parts]
              for ax in (side, top)}
    edges = {ax: [ax.plot([], [], "k-", lw=0.6)[0] for _ in (EDGES if is_box else [])] for ax in (side, top)}
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    lines = {ax: {name: ax.plot([], [], "-o", ms=2, lw=1.5, color=colours[k % len(colours)])[0]
                  for k, name in enumerate(tethers)} for ax in (side, top)}
    # Winches: the drum (a circle at its centre, its radius) and the straight
    # rope from the chain's far end to it. A drum on a robot rides at its hitch.
    drums = {t["name"]: t["end"] for t in scene.get("tethers", []) if t.get("end", {}).get("type") == "winch"}
    drum_patches = {ax: {name: ax.add_patch(Circle((end["point_m"][u], end["point_m"][v]), end["drum_radius_m"],
                                                   fc="#8a6d3b", ec="k"))
                         for name, end in drums.items()}
                    for ax, (u, v) in ((side, (0, 2)), (top, (0, 1)))}
    ropes = {ax: {name: ax.plot([], [], "-", lw=0.8, color=lines[ax][name].get_color())[0] for name in drums if name in tethers}
             for ax in (side, top)}
    bots_side = {r: side.add_patch(Polygon(np.zeros((4, 2)), closed=True, fc="#4a78b5", ec="k")) for r in robots}
    bots_top = {r: top.add_patch(Polygon(np.zeros((4, 2)), closed=True, fc="#4a78b5", ec="k")) for r in robots}
    text = fig.text(0.01, 0.02, "", va="bottom", family="monospace", fontsize=9)
    fig.suptitle(summary.get("scenario", ""))

    hitch = np.array(scene.get("robot", {}).get("hitch_m", [0.0, 0.0, 0.0]))
    wheel_r = scene.get("robot", {}).get("wheel_radius_m", 0.0)

    def drum_at(name, i):
        end = drums[name]
        if "robot" not in end or end["robot"] not in robots:
            return end["point_m"]
        r = end["robot"]
        return _mpl.hitch_world(d[r + "_x_m"][i], d[r + "_y_m"][i], d[r + "_heading_rad"][i], hitch, wheel_r)

    def draw(k):
        i = frames[k]
        p, R = block_pose(i)
        cs = placed(p, R)
        c = cs[0]
        for ax, (u, v) in ((side, (0, 2)), (top, (0, 1))):
            for patch, cp in zip(blocks[ax], cs):
                patch.set_xy(_mpl.hull(cp[:, [u, v]]))
            for line, (a, b) in zip(edges[ax], EDGES):
                line.set_data([c[a, u], c[b, u]], [c[a, v], c[b, v]])
            for name in tethers:
                cols = link_cols[name]
                lines[ax][name].set_data([links[col][i] for col in cols[u]], [links[col][i] for col in cols[v]])
            for name, patch in drum_patches[ax].items():
                patch.set_center((drum_at(name, i)[u], drum_at(name, i)[v]))
            for name, rope in ropes[ax].items():
                cols, drum = link_cols[name], drum_at(name, i)
                rope.set_data([links[cols[u][-1]][i], drum[u]], [links[cols[v][-1]][i], drum[v]])
        for r in robots:
            x, y, h = d[r + "_x_m"][i], d[r + "_y_m"][i], d[r + "_heading_rad"][i]
            lx, ly = chassis[0] / 2, chassis[1] / 2
            fwd, left = np.array([np.cos(h), np.sin(h)]), np.array([-np.sin(h), np.cos(h)])
            bots_top[r].set_xy([np.array([x, y]) + sx * lx * fwd + sy * ly * left
                                for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1))])
            ext = abs(lx * np.cos(h)) + abs(ly * np.sin(h))
            bots_side[r].set_xy([(x - ext, 0.0), (x + ext, 0.0), (x + ext, 2 * chassis[2]), (x - ext, 2 * chassis[2])])
        tens = "  ".join(f"{name} {d[name + '_tension_N'][i]:.2f} N" for name in tethers)
        pose = f"x = {p[0]:+.3f}  y = {p[1]:+.3f} m"
        if "block_yaw_rad" in d:
            pose += f"  roll {d['block_roll_rad'][i]:+.3f}  pitch {d['block_pitch_rad'][i]:+.3f}  yaw {d['block_yaw_rad'][i]:+.3f} rad"
        text.set_text(f"t = {t[i]:6.2f} s   {pose}\n{tens}")
        return [text, *(patch for patches in blocks.values() for patch in patches)]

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
