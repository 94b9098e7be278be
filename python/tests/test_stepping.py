"""Stepping from Python against the CLI: the same scenario through
Simulation.run(out=...) and `tethersim run` gives the same timeseries.csv
bytes (and the same summary.json but for the wall time); step() and run()
agree; simulations in one process are independent."""
import json

import numpy as np
import pytest
import tethersim
from conftest import cli, read, scene

CASES = [
    ("scenarios/paper/rotate_velocity.yaml", ["duration_s=2"]),
    ("scenarios/default.yaml", ["duration_s=1.5", "output.tether_links=true"]),
    ("scenarios/spatial/turn_three_torque.yaml", ["duration_s=1"]),
    ("scenarios/passive.yaml", ["duration_s=1", "robots.0.drive.wheel_speed_rad_s=4"]),
]


def summary_without_wall(path):
    with open(path) as f:
        s = json.load(f)
    del s["wall_s"], s["real_time_factor"]
    return s


@pytest.mark.parametrize("path,overrides", CASES, ids=[c[0].split("/")[-1] for c in CASES])
def test_run_writes_the_cli_bytes(tmp_path, path, overrides):
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    args = ["run", scene(path)]
    for o in overrides:
        args += ["--set", o]
    status, err = cli(*args, "--out", str(cli_dir))
    assert status == 0, err
    sim = tethersim.Simulation(tethersim.load(scene(path), overrides))
    result = sim.run(out=str(py_dir))
    assert read(py_dir / "timeseries.csv") == read(cli_dir / "timeseries.csv")
    assert read(py_dir / "scene.json") == read(cli_dir / "scene.json")
    assert summary_without_wall(py_dir / "summary.json") == summary_without_wall(cli_dir / "summary.json")
    if "output.tether_links=true" in overrides:
        assert read(py_dir / "tether_links.csv") == read(cli_dir / "tether_links.csv")
    assert result["complete"] and result["steps"] == summary_without_wall(cli_dir / "summary.json")["steps"]


def test_step_then_run_matches_one_run(tmp_path):
    """Stepping by hand and then running to the end gives the CLI's final state."""
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"), ["duration_s=1"])
    a, b = tethersim.Simulation(s), tethersim.Simulation(s)
    a.run()
    b.step(137)
    assert b.steps == 137 and b.time == pytest.approx(0.137, abs=1e-12)
    b.step(0)
    assert b.steps == 137
    b.run()
    assert a.steps == b.steps == 1000
    sa, sb = a.state(), b.state()
    for k in sa:
        assert np.array_equal(sa[k], sb[k]), k


def test_run_until_stops_there():
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/passive.yaml")))
    r = sim.run(until=0.25)
    assert r["steps"] == 250 and sim.time == pytest.approx(0.25, abs=1e-12)


def test_state_shapes_and_values():
    s = tethersim.load(scene("scenarios/spatial/turn_three_velocity.yaml"), ["duration_s=1"])
    sim = tethersim.Simulation(s)
    sim.step(50)
    st = sim.state()
    assert st["time"] == pytest.approx(0.05, abs=1e-12)
    assert st["block_position"].shape == (3,) and st["block_quaternion"].shape == (4,)
    assert np.linalg.norm(st["block_quaternion"]) == pytest.approx(1.0, abs=1e-12)
    assert st["tether_tension"].shape == (3,)
    assert np.allclose(st["tether_tension"], 0.5 * (st["tether_block_end"] + st["tether_far_end"]))
    assert st["tether_links"].shape == (3, 21, 3)
    # the first joint point at the block attachment, the last at the hitch (within a millimetre)
    assert np.allclose(st["tether_links"][:, 0], st["tether_block_attach"], atol=1e-3)
    assert np.allclose(st["tether_links"][:, -1], st["robot_hitch"], atol=1e-3)
    assert st["robot_position"].shape == (3, 3) and st["robot_wheel_speeds"].shape == (3, 4)
    assert st["contact_points"].shape[1] == 3 and st["contact_points"].shape[0] >= 3
    assert st["support_type"] == 3   # resting on its face
    row = sim.row()
    assert row["time_s"] == st["time"] and row["tether2_tension_N"] == st["tether_tension"][1]
    assert row["robot3_x_m"] == st["robot_position"][2, 0]


def test_simulations_in_one_process_are_independent():
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"), ["duration_s=1"])
    alone = tethersim.Simulation(s)
    alone.step(300)
    a, b, other = tethersim.Simulation(s), tethersim.Simulation(s), tethersim.Simulation(
        tethersim.load(scene("scenarios/passive.yaml")))
    for _ in range(30):   # interleaved, one of them commanded differently
        a.step(10)
        b.step(7)
        other.set_wheel_speeds(0, 8.0, 8.0)
        other.step(10)
    b.step(90)
    for k, v in alone.state().items():
        assert np.array_equal(v, a.state()[k]), k
        assert np.array_equal(v, b.state()[k]), k
    assert not np.array_equal(alone.state()["robot_position"], other.state()["robot_position"])


def test_version_is_the_build_info():
    status, _ = cli("--version")
    assert status == 0
    import subprocess
    from conftest import BINARY
    line = subprocess.run([BINARY, "--version"], capture_output=True, text=True).stdout
    assert line.startswith("tethersim " + tethersim.__version__ + " ")
    assert tethersim.build_info["tethersim"] == tethersim.__version__


def test_simulations_stepped_in_threads_are_independent():
    import threading
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"), ["duration_s=1"])
    alone = tethersim.Simulation(s)
    alone.step(400)
    sims = [tethersim.Simulation(s) for _ in range(2)]
    threads = [threading.Thread(target=lambda sim=sim: [sim.step(40) for _ in range(10)]) for sim in sims]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for sim in sims:
        assert sim.steps == 400
        for k, v in alone.state().items():
            assert np.array_equal(v, sim.state()[k]), k
