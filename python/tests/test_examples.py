"""The examples converge: the Python velocity tracker reproduces
rotate_velocity's run under the built-in trackers, and the proportional
controller written from scratch turns the block with three robots."""
import csv
import json

import proportional_three
import tethersim
import velocity_tracker
from conftest import cli, scene

HOLD = ["control.stop_after_settled_s=2"]


def columns(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return {name: [r[i] for r in rows[1:]] for i, name in enumerate(rows[0])}


def test_python_velocity_tracker_reproduces_the_cli(tmp_path):
    path = scene("scenarios/paper/rotate_velocity.yaml")
    status, err = cli("run", path, "--set", HOLD[0], "--out", str(tmp_path / "cli"))
    assert status == 0, err
    with open(tmp_path / "cli" / "summary.json") as f:
        expected = json.load(f)["control"]
    r = velocity_tracker.run(path, HOLD, out=str(tmp_path / "py"))
    assert r["converged"] and expected["converged"]
    assert r["settle_time_s"] == expected["settle_time_s"]
    s = tethersim.load(path)
    assert abs(r["final_angle_error_rad"]) <= s["control.angle_tolerance_rad"] and abs(r["final_x_error_m"]) <= s["control.x_tolerance_m"]
    # Every column but the robots' commands (the mean of left and right here,
    # the tracker's forward part there) is the same to the printed digit.
    py, ref = columns(tmp_path / "py" / "timeseries.csv"), columns(tmp_path / "cli" / "timeseries.csv")
    assert py.keys() == ref.keys()
    for name in ref:
        if not name.endswith("_command_rad_s"):
            assert py[name] == ref[name], name


def test_from_scratch_proportional_controller_converges():
    r = proportional_three.run(HOLD)
    s = tethersim.load(proportional_three.SCENE)
    assert r["converged"]
    assert r["settle_time_s"] < 30.0   # the built-in velocity trackers: 10.5 s
    assert abs(r["final_yaw_error_rad"]) <= s["control.angle_tolerance_rad"]
    assert max(abs(e) for e in r["final_position_error_m"]) <= s["control.x_tolerance_m"]
