"""The CLI's physics faults (NaN, speed, distance, stretch) raise
SimulationFault with the CLI's diagnostic; run(out=...) keeps the rows so far
as timeseries.partial.csv, as the CLI does."""
import json

import pytest
import tethersim
from conftest import cli, read, scene

# The cases of tests/cli_test.cpp (Cli.BlowUpStopsWithStatusThreeAndKeepsAPartialCsv, Cli.EachKindOfBlowUpIsCaught).
CASES = [
    ("scenarios/statics/friction_onset.yaml", ["tethers.0.end.force_N=[1e6,0,0]", "tethers.0.end.ramp_s=0"], "block speed_m_s"),
    ("scenarios/passive.yaml", ["solver.time_step_s=0.1", "output.rate_hz=10", "control.rate_hz=10",
                                "robots.0.drive.wheel_speed_rad_s=8"], "tether1 stretch"),
    ("scenarios/paper/rotate_velocity.yaml", ["robots.0.tracker.step_gain_m_N=1000", "robot.max_wheel_speed_rad_s=5000",
                                              "robot.max_wheel_accel_rad_s2=1e6", "robot.max_wheel_torque_N_m=100",
                                              "duration_s=5", "limits.max_stretch=100"], "speed_m_s"),
    ("scenarios/statics/hanging.yaml", ["tethers.0.end.type=path", "tethers.0.end.path=[[0,0,0,1.5],[0.2,0,0,20]]"],
     "line stretch"),
]


def cli_fault(tmp_path, path, overrides):
    args = ["run", scene(path)]
    for o in overrides:
        args += ["--set", o]
    status, err = cli(*args, "--out", str(tmp_path / "cli"))
    assert status == 3, err
    line = err.strip().splitlines()[-1]
    assert line.startswith("tethersim: ")
    return line[len("tethersim: "):]


@pytest.mark.parametrize("path,overrides,what", CASES, ids=["force", "time_step", "gain", "path"])
def test_fault_raises_the_cli_diagnostic_and_keeps_the_partial_csv(tmp_path, path, overrides, what):
    expected = cli_fault(tmp_path, path, overrides)
    assert what in expected and "simulation stopped at t = " in expected
    sim = tethersim.Simulation(tethersim.load(scene(path), overrides))
    with pytest.raises(tethersim.SimulationFault) as e:
        sim.run(out=str(tmp_path / "py"))
    assert str(e.value) == expected
    assert not (tmp_path / "py" / "timeseries.csv").exists()
    assert read(tmp_path / "py" / "timeseries.partial.csv") == read(tmp_path / "cli" / "timeseries.partial.csv")
    with open(tmp_path / "py" / "summary.json") as f:
        s = json.load(f)
    assert s["complete"] is False and s["failure"]["message"] in expected


def test_step_raises_and_keeps_raising():
    path, overrides, _ = CASES[0]
    sim = tethersim.Simulation(tethersim.load(scene(path), overrides))
    assert issubclass(tethersim.SimulationFault, Exception)
    with pytest.raises(tethersim.SimulationFault, match="block speed_m_s"):
        sim.step(100)
    steps = sim.steps
    with pytest.raises(tethersim.SimulationFault):
        sim.step()
    assert sim.steps == steps   # a faulted simulation does not advance
