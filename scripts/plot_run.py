#!/usr/bin/env python3
"""Draws the thesis's figure set for one run folder (timeseries.csv and
summary.json from `tethersim run`) as PNGs in that folder (or --out):

  tensions.png  desired and measured tension of each tether over time
  block.png     block tilt, yaw, x and y over time, with the target lines
  robots.png    robot positions over time
  topview.png   the scene from above: the block's footprint at the start, the
                end and (under control) the target, the robots' and the
                reference point's tracks

    python3 scripts/plot_run.py RUN_DIR [--out DIR]
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import _mpl  # noqa: E402
from _run_files import find_table  # noqa: E402

plt, np = _mpl.load()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--out")
    args = ap.parse_args()
    out = args.out or args.run_dir
    os.makedirs(out, exist_ok=True)
    csv_path = find_table(args.run_dir, "timeseries")
    if csv_path is None:
        sys.exit(f"{args.run_dir}: no timeseries.csv (nor .csv.gz, .partial.csv): the run kept its summary only "
                 "(output.timeseries: false)")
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
    a1.plot(t, d["block_angle_rad"], lw=1.2, label="block tilt (about +y)")
    if "block_yaw_rad" in d:
        a1.plot(t, d["block_yaw_rad"], lw=1.0, label="block yaw")
    a2.plot(t, d["pivot_x_m"], lw=1.2, label="pivot edge x")
    a2.plot(t, d["block_x_m"], lw=0.8, ls="--", label="block centre x")
    if "block_y_m" in d:
        a2.plot(t, d["block_y_m"], lw=0.8, ls="-.", label="block centre y")
    if control:
        a1.axhline(control["target_angle_rad"], color="k", lw=0.8, ls=":", label="target tilt")
        if control.get("target_yaw_rad"):
            a1.axhline(d["block_yaw_rad"][0] + control["target_yaw_rad"], color="0.4", lw=0.8, ls=":", label="target yaw")
        a2.axhline(d["pivot_x_m"][0] + control["target_dx_m"], color="k", lw=0.8, ls=":", label="target x (pivot)")
    a1.set_ylabel("angle [rad]")
    a2.set_ylabel("position [m]")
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
    scene_path = os.path.join(args.run_dir, "scene.json")
    scene = json.load(open(scene_path)) if os.path.exists(scene_path) else {}
    TopView(d, summary, scene, robots, os.path.join(out, "topview.png"), title)
    print(f"wrote tensions.png, block.png, robots.png, topview.png in {out}")


def Hull(points):
    """Convex hull of 2-D points, counter-clockwise, closed (for plotting)."""
    ring = _mpl.hull(points)
    return np.vstack([ring, ring[:1]]) if len(ring) else ring


def Footprint(d, i, size, parts=None):
    """The block seen from above at row i, from its pose (quaternion if logged):
    its base corners, or with parts (scene.json's convex parts, body frame) one
    outline per part."""
    hx, hy, hz = (v / 2 for v in size)
    c = np.array([d["block_x_m"][i], d["block_y_m"][i], d["block_z_m"][i]])
    if "block_qw" in d:
        w, x, y, z = (d[k][i] for k in ("block_qw", "block_qx", "block_qy", "block_qz"))
        R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    else:
        a = d["block_angle_rad"][i]
        R = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    if parts:
        return [Hull((np.array(q["vertices_m"]) @ R.T + c)[:, :2]) for q in parts]
    corners = np.array([[-hx, -hy, -hz], [hx, -hy, -hz], [hx, hy, -hz], [-hx, hy, -hz], [-hx, -hy, -hz]])
    return [(corners @ R.T + c)[:, :2]]


def TopView(d, summary, scene, robots, path, title):
    size = summary.get("block", {}).get("size_m", [0.3, 0.3, 0.5])
    block = scene.get("block", {})
    parts = block.get("parts") if block.get("shape", "box") != "box" else None
    fig, ax = plt.subplots(figsize=(7, 7))
    n = len(d["time_s"])
    for i, style, label in ((0, "-", "block at the start"), (n - 1, "-", "block at the end")):
        for k, f in enumerate(Footprint(d, i, size, parts)):
            line = ax.plot(f[:, 0], f[:, 1], style, lw=1.5 if i else 1.0, label=label if k == 0 else None,
                           color=None if k == 0 else line[0].get_color())
    target = (summary.get("control") or {}).get("target_block_footprint_m")
    target_pose = (scene.get("control") or {}).get("target")
    if parts and target_pose:
        # One outline per part at the target pose (the footprint's one hull would fill an L's notch).
        R = _mpl.rotation(target_pose["q_wxyz"])
        for k, q in enumerate(parts):
            f = Hull((np.array(q["vertices_m"]) @ R.T + np.array(target_pose["p_m"]))[:, :2])
            ax.plot(f[:, 0], f[:, 1], ":", color="k", lw=1.2, label="target" if k == 0 else None)
    elif target:
        f = np.array(target + [target[0]])
        ax.plot(f[:, 0], f[:, 1], ":", color="k", lw=1.2, label="target")
    ax.plot(d["pivot_x_m"], d.get("pivot_y_m", d["block_y_m"] * 0), lw=0.8, color="0.4", label="pivot track")
    for r in robots:
        ax.plot(d[r + "_x_m"], d[r + "_y_m"], lw=1.0, label=f"{r} track")
        ax.plot(d[r + "_x_m"][-1], d[r + "_y_m"][-1], "o", ms=4, color=ax.lines[-1].get_color())
    # Winch drums: a circle of the drum's radius at its centre; a drum on a
    # robot where its robot's hitch ends.
    hitch = scene.get("robot", {}).get("hitch_m", [0.0, 0.0, 0.0])
    for k, t in enumerate(t for t in scene.get("tethers", []) if t.get("end", {}).get("type") == "winch"):
        p, rad = t["end"]["point_m"], t["end"]["drum_radius_m"]
        if t["end"].get("robot") in robots:
            r = t["end"]["robot"]
            p = _mpl.hitch_world(d[r + "_x_m"][-1], d[r + "_y_m"][-1], d[r + "_heading_rad"][-1], hitch, 0.0)
        ax.add_patch(plt.Circle((p[0], p[1]), rad, fc="#8a6d3b", ec="k", label="winch drum" if k == 0 else None))
        ax.annotate(t["name"], (p[0], p[1]), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=7)
    ax.set_title(f"{title}: top view")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
