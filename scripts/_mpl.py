"""Imports matplotlib (Agg) and numpy, re-running the calling script under
Debian's /usr/bin/python3 when the python3 on PATH lacks them (as a pyenv
build does; scripts/setup.sh installs python3-matplotlib for Debian's)."""
import os
import sys


def load():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
        return plt, np
    except ImportError:
        debian = "/usr/bin/python3"
        if os.path.exists(debian) and os.path.realpath(sys.executable) != os.path.realpath(debian) \
                and not os.environ.get("TETHERSIM_REEXEC"):
            os.environ["TETHERSIM_REEXEC"] = "1"
            os.execv(debian, [debian] + sys.argv)
        sys.exit("matplotlib and numpy are needed: apt-get install python3-matplotlib python3-numpy")


def read_csv(path):
    """A CSV of numbers (plain, or gzip when its name ends in .gz) as {column: numpy array}."""
    plt, np = load()
    import csv
    from _run_files import open_table
    with open_table(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    cols = {}
    for i, name in enumerate(header):
        vals = []
        for r in data:
            try:
                vals.append(float(r[i]))
            except (ValueError, IndexError):
                vals.append(float("nan"))
        cols[name] = np.array(vals)
    return cols


def rotation(q):
    """Rotation matrix of a unit quaternion (w, x, y, z)."""
    _, np = load()
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def hull(points):
    """Convex hull of 2-D points (monotone chain), counter-clockwise, not closed."""
    _, np = load()
    pts = sorted(map(tuple, points))
    if len(pts) < 3:
        return np.array(pts)

    def half(seq):
        out = []
        for p in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out
    lower, upper = half(pts), half(reversed(pts))
    return np.array(lower[:-1] + upper[:-1])


def hitch_world(x_m, y_m, heading_rad, hitch_m, wheel_radius_m):
    """A robot's hitch (where a drum on it sits) in the world, from its
    chassis centre's x, y and heading and robot.hitch_m (robot frame; the
    chassis centre rides at the wheel radius)."""
    _, np = load()
    c, s = np.cos(heading_rad), np.sin(heading_rad)
    return [x_m + hitch_m[0] * c - hitch_m[1] * s, y_m + hitch_m[0] * s + hitch_m[1] * c, wheel_radius_m + hitch_m[2]]
