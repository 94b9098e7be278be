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
    assert st["support_type"] == "face"   # resting on its face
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


def test_a_run_driven_from_python_says_so_and_its_resolved_scenario_repeats_the_scenario(tmp_path):
    path = scene("scenarios/paper/rotate_velocity.yaml")
    plain = tethersim.Simulation(tethersim.load(path))
    plain.run(until=0.5, out=str(tmp_path / "plain"))
    summary = json.loads(read(tmp_path / "plain" / "summary.json"))
    assert summary["driven_from_outside"] == ""
    resolved = read(tmp_path / "plain" / "resolved_scenario.yaml").decode()
    assert "repeats the run." in resolved and "\nduration_s: 0.5  # s\n" in resolved
    # The resolved scenario of a run to `until` repeats it through the CLI.
    status, err = cli("run", str(tmp_path / "plain" / "resolved_scenario.yaml"), "--quiet", "--out", str(tmp_path / "cli"))
    assert status == 0, err
    assert read(tmp_path / "cli" / "timeseries.csv") == read(tmp_path / "plain" / "timeseries.csv")

    driven = tethersim.Simulation(tethersim.load(path))
    driven.step(10)
    driven.run(until=0.5, out=str(tmp_path / "driven"), controller=lambda sim, log=None: sim.set_wheel_speeds(0, 0.0, 0.0))
    said = json.loads(read(tmp_path / "driven" / "summary.json"))["driven_from_outside"]
    assert "a Python controller" in said and "commands from Python" in said and "steps from Python" in said
    assert "repeats the scenario, not the run" in read(tmp_path / "driven" / "resolved_scenario.yaml").decode()


def test_a_controller_with_optional_arguments_is_called_with_what_it_requires():
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"))
    seen = []
    tethersim.Simulation(s).run(until=0.05, controller=lambda sim, note=None: seen.append(type(sim).__name__))
    tethersim.Simulation(s).run(until=0.05, controller=lambda t, state, note=None: seen.append(type(state).__name__))
    assert seen[0] == "Simulation" and seen[-1] == "dict"


def test_run_until_must_be_a_finite_time():
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/passive.yaml")))
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError):
            sim.run(until=bad)
    assert sim.steps == 0


def test_one_simulation_is_used_by_one_thread_at_a_time():
    import threading
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/paper/rotate_velocity.yaml")))
    started, errors = threading.Event(), []

    def controller(sim_):
        started.set()
        # Hold the simulation until the other thread has tried it.
        while not errors:
            pass

    def other():
        started.wait()
        try:
            sim.state()
        except RuntimeError as e:
            errors.append(str(e))
    t = threading.Thread(target=other)
    t.start()
    sim.run(until=0.02, controller=controller)
    t.join()
    assert errors == ["this Simulation is in use by another thread"]
    sim.state()   # free again once run() returned


def test_reset_starts_again_and_a_seed_changes_the_noise(tmp_path):
    s = tethersim.load(scene("scenarios/default.yaml"), ["duration_s=0.3", "sensor.noise_std_N=0.02", "seed=3"])
    sim = tethersim.Simulation(s)
    sim.run(until=0.2)
    first = sim.row()
    sim.set_wheel_speeds("robot1", 1.0, 1.0)
    sim.reset()
    assert sim.steps == 0 and sim.time == 0.0 and sim.uses_builtin("robot1")
    sim.run(until=0.2)
    assert sim.row() == first   # the same scenario and seed: the same run
    sim.reset(seed=4)
    sim.run(until=0.2)
    again = sim.row()
    assert again["time_s"] == first["time_s"] and again["tether1_tension_N"] != first["tether1_tension_N"]
    # The seed is the run's: its folder says so and its resolved scenario repeats it.
    sim.reset(seed=4)
    sim.run(out=tmp_path / "seeded")
    assert "seed: 4" in (tmp_path / "seeded" / "resolved_scenario.yaml").read_text()
    assert "seed=4" in json.loads(read(tmp_path / "seeded" / "summary.json"))["overrides"]
    with pytest.raises(tethersim.InputError, match="reset: seed: must be a whole number from 0"):
        sim.reset(seed=-1)
    with pytest.raises(TypeError, match="seed must be an int"):
        sim.reset(seed=1.5)

