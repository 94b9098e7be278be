"""Commands from Python: wheel speeds and torques (the robot leaves its
built-in tracker), desired tensions for the built-in trackers, the far ends
of force and fixed tethers, and a controller called at control.rate_hz."""
import json
import os

import numpy as np
import pytest
import tethersim
from conftest import cli, read, scene


def test_wheel_speeds_and_torques_drive_the_robots():
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/passive.yaml")))
    assert sim.uses_builtin("robot1") and sim.uses_builtin(1)
    sim.set_wheel_speeds("robot1", 2.0, 2.0)
    sim.set_wheel_torques(1, 0.01, 0.01)
    assert not sim.uses_builtin("robot1") and not sim.uses_builtin("robot2")
    sim.step(1000)
    s = sim.state()
    assert np.allclose(s["robot_wheel_speeds"][0], 2.0, atol=0.05)
    assert np.array_equal(s["robot_wheel_torques"][1], [0.01] * 4)
    assert s["robot_forward_speed"][0] == pytest.approx(2.0 * 0.025, abs=0.002)
    sim.set_wheel_speeds("robot1", 1.0, 3.0)   # the right side faster: a left turn
    sim.step(300)
    s = sim.state()
    # A left turn against the taut tether, which holds the hitch: 0.12 rad/s
    # measured (0.36 when the block was a rigid body and slid sideways).
    assert s["robot_yaw_rate"][0] > 0.1
    # Each side at its command; in the turn against the taut tether the wheels
    # of a side slip against each other (measured 2.957 and 3.063 rad/s on the
    # right): the side's mean within 0.05, each wheel within 0.08.
    assert np.mean(s["robot_wheel_speeds"][0][[0, 2]]) == pytest.approx(1.0, abs=0.05)
    assert np.mean(s["robot_wheel_speeds"][0][[1, 3]]) == pytest.approx(3.0, abs=0.05)
    assert np.allclose(s["robot_wheel_speeds"][0][[0, 2]], 1.0, atol=0.08)
    assert np.allclose(s["robot_wheel_speeds"][0][[1, 3]], 3.0, atol=0.08)
    sim.use_builtin("robot1")   # back to its scenario drive: standing still
    sim.step(500)
    assert np.allclose(sim.state()["robot_wheel_speeds"][0], 0.0, atol=0.05)


def test_desired_tensions_for_the_built_in_trackers():
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"))
    sim = tethersim.Simulation(s)
    sim.set_desired_tension("robot1", 0.3)    # by robot
    sim.set_desired_tension("tether2", 0.3)   # by tether
    assert sim.uses_builtin("robot1")         # the tracker keeps driving it
    sim.step(10)
    assert np.array_equal(sim.state()["desired_tension"], [0.3, 0.3])
    tensions = []
    for _ in range(300):
        sim.step(10)
        tensions.append(sim.state()["tether_tension"])
    assert np.allclose(np.mean(tensions[-50:], axis=0), 0.3, atol=0.03)
    assert abs(sim.state()["block_angle"]) < 0.01   # pulled evenly from both sides, it stays upright
    sim.use_builtin("robot1")   # the grasp controller's tension again
    sim.step(10)
    assert sim.state()["desired_tension"][0] != 0.3 and sim.state()["desired_tension"][1] == 0.3


def test_bad_commands_raise():
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/passive.yaml")))
    with pytest.raises(KeyError, match="robot9"):
        sim.set_wheel_speeds("robot9", 1, 1)
    with pytest.raises(IndexError):
        sim.set_wheel_torques(5, 0, 0)
    with pytest.raises(ValueError, match="control.enabled is false"):
        sim.set_desired_tension("tether1", 0.5)
    with pytest.raises(ValueError, match="not a force end"):
        sim.set_far_end_force("tether1", [1, 0, 0])
    with pytest.raises(ValueError, match="3 finite numbers"):
        sim.set_far_end_position("tether1", [0, 0])


@pytest.mark.parametrize("command, args, message", [
    ("set_wheel_speeds", ("robot1", float("nan"), 1.0), "set_wheel_speeds: left: must be a finite number \\(got nan\\)"),
    ("set_wheel_speeds", ("robot1", 1.0, float("inf")), "set_wheel_speeds: right: must be a finite number \\(got inf\\)"),
    ("set_wheel_torques", ("robot2", float("-inf"), 0.0), "set_wheel_torques: left: must be a finite number"),
    ("set_wheel_torques", ("robot2", 0.0, float("nan")), "set_wheel_torques: right: must be a finite number"),
    ("set_desired_tension", ("tether1", float("nan")), "set_desired_tension: tension: must be a finite number"),
    ("set_desired_tension", ("tether1", -0.1), "set_desired_tension: tension: must be 0 or more"),
    ("step", (-1,), "step: n: must be 0 or more"),
    ("run", (float("nan"),), "run: until: must be a finite number"),
    ("run", (-1.0,), "run: until: must be a time of 0 s or more"),
])
def test_command_arguments_are_checked_before_the_step(command, args, message):
    # A bad argument raises InputError (a tethersim.Error and a ValueError)
    # and changes nothing: the simulation steps on as if it was never given.
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/default.yaml"), ["duration_s=0.05"]))
    builtin = [sim.uses_builtin(r) for r in sim.robots]
    with pytest.raises(tethersim.InputError, match=message) as e:
        getattr(sim, command)(*args)
    assert isinstance(e.value, tethersim.Error) and isinstance(e.value, ValueError)
    assert [sim.uses_builtin(r) for r in sim.robots] == builtin
    sim.step(20)
    assert np.all(np.isfinite(sim.state()["block_position"]))


def test_a_run_driven_from_python_is_viewed(tmp_path):
    # Torques under a velocity tracker leave the speed command column nan in
    # timeseries.csv ("no command of this kind"): `view` draws the run.
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/control/hold_velocity.yaml"), ["duration_s=0.1"]))
    sim.set_wheel_torques("robot1", 0.01, 0.01)
    out = tmp_path / "driven"
    sim.run(out=os.fsencode(out))   # bytes, as os.fsencode gives: the folder named, not "b'...'"
    assert "nan" in (out / "timeseries.csv").read_text()
    status, err = cli("view", str(out))
    assert status == 0, err
    assert (out / "replay.html").exists()


def test_command_names_and_indices_are_checked(tmp_path):
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/passive.yaml")))
    with pytest.raises(TypeError, match="robot must be a name \\(str\\) or an index \\(int\\), not float"):
        sim.set_wheel_speeds(1.5, 1, 1)
    with pytest.raises(IndexError, match="robot index 1267650600228229401496703205376 out of range"):
        sim.set_wheel_speeds(2 ** 100, 1, 1)
    with pytest.raises(tethersim.InputError, match="run: until: is more than 1000000000 time steps"):
        sim.run(until=1e300)
    with pytest.raises(TypeError, match="until must be a time in seconds"):
        sim.run(until="1")
    with pytest.raises(TypeError, match="not bool"):
        sim.run(until=True)
    with pytest.raises(tethersim.InputError, match="run: out .*holds a NUL byte"):
        sim.run(out=str(tmp_path / "a\0b"))
    # A refused command leaves the run as it was: not driven from Python.
    with pytest.raises(tethersim.InputError, match="set_far_end_force: .*not a force end"):
        sim.set_far_end_force("tether1", [1, 0, 0])
    assert sim.run(until=0.01, out=tmp_path / "run")["complete"]
    assert json.loads(read(tmp_path / "run" / "summary.json"))["driven_from_outside"] == ""
    with pytest.raises(tethersim.InputError, match="run: until: is before the simulation's time"):
        sim.run(until=0.005)


def test_the_errors_share_one_base():
    assert issubclass(tethersim.InputError, tethersim.Error) and issubclass(tethersim.InputError, ValueError)
    assert issubclass(tethersim.SimulationFault, tethersim.Error)
    assert issubclass(tethersim.Error, Exception) and not issubclass(tethersim.SimulationFault, ValueError)


def test_far_end_force_and_position():
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/statics/friction_onset.yaml")))
    sim.set_far_end_force("pull", [0.2, 0.0, 0.0])   # at once, in place of the 20 s ramp
    sim.step(1000)
    assert sim.state()["tether_far_end"][0] == pytest.approx(0.2, abs=1e-9)
    with pytest.raises(ValueError, match="not a fixed or path end"):
        sim.set_far_end_position("pull", [0, 0, 0])

    sim = tethersim.Simulation(tethersim.load(scene("scenarios/statics/hanging.yaml")))
    for k in range(1, 101):   # the anchor carried 0.1 m along +x in 1 s
        sim.set_far_end_position("line", [0.001 * k, 0.0, 1.5])
        sim.step(10)
    sim.step(2000)
    s = sim.state()
    assert np.allclose(s["tether_far_attach"][0], [0.1, 0.0, 1.5], atol=1e-4)
    assert 0.01 < s["block_position"][0] < 0.2   # the block follows, swinging under it


def test_controller_is_called_at_the_control_rate(tmp_path):
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"), ["duration_s=0.5", "control.rate_hz=50"])
    sim = tethersim.Simulation(s)
    times = []
    r = sim.run(controller=lambda sim: times.append(sim.time))
    assert r["steps"] == 500 and sim.control_every == 20
    assert times == pytest.approx([0.02 * k for k in range(25)], abs=1e-12)


def test_a_controller_that_does_nothing_leaves_the_bytes_alone(tmp_path):
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"), ["duration_s=1"])
    tethersim.Simulation(s).run(out=str(tmp_path / "a"))
    tethersim.Simulation(s).run(out=str(tmp_path / "b"), controller=lambda sim: sim.state())
    assert read(tmp_path / "a" / "timeseries.csv") == read(tmp_path / "b" / "timeseries.csv")


def test_a_controller_error_propagates_and_writes_nothing(tmp_path):
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/passive.yaml"), ["duration_s=1"]))

    def broken(sim):
        if sim.time > 0.2:
            raise ZeroDivisionError("my controller")

    with pytest.raises(ZeroDivisionError, match="my controller"):
        sim.run(out=str(tmp_path / "run"), controller=broken)
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == []
    with pytest.raises(RuntimeError, match="inside its own controller"):
        tethersim.Simulation(tethersim.load(scene("scenarios/passive.yaml"))).run(controller=lambda sim: sim.step())


def test_a_two_argument_controller_gets_time_and_state():
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"), ["duration_s=0.1"])
    seen = []
    tethersim.Simulation(s).run(controller=lambda t, state: seen.append((t, state["block_position"][2])))
    assert [t for t, _ in seen] == pytest.approx([0.01 * k for k in range(10)], abs=1e-12)
    assert all(abs(z - 0.25) < 1e-3 for _, z in seen)


def test_analyze_and_plan_attachments():
    """The naive two-robot turn cannot be done; the planned set can, and runs."""
    coarse = ["plan.surface_spacing_m=0.1", "plan.azimuths=8", "plan.robot_distance_steps=1"]
    s = tethersim.load(scene("scenarios/plan/turn_two_velocity.yaml"), coarse)
    a = tethersim.analyze(s)
    assert not a["feasible"] and a["reason"].startswith("turn +z")
    turn = [m for m in a["motions"] if m["motion"] == "turn +z"][0]
    assert turn["needed"] and turn["unit"] == "N m" and turn["margin"] < 0
    p = tethersim.plan_attachments(s)
    assert not p["evenly_spaced"]["feasible"]
    planned = p["planned"]
    assert planned["feasible"] and planned["margin_N"] > 0
    assert planned["scenario"]["name"] == "turn_two_velocity_planned"
    assert tethersim.analyze(planned["scenario"])["feasible"]
    assert len(planned["choices"]) == 2
    for k, c in enumerate(planned["choices"]):
        assert planned["scenario"][f"tethers[{k}].block_point_m"] == pytest.approx(c["p_B"], abs=0)
    # The same plan twice; and the planned scenario runs.
    again = tethersim.plan_attachments(s)["planned"]["choices"]
    assert again == planned["choices"]
    sim = tethersim.Simulation(planned["scenario"])
    sim.step(200)
    assert sim.time == pytest.approx(0.2)
    with pytest.raises(ValueError, match="control.enabled"):
        tethersim.plan_attachments(tethersim.load(scene("scenarios/plan/turn_two_velocity.yaml"), ["control.enabled=false"]))


def test_a_winch_on_a_robot_is_found_by_its_robot():
    sc = tethersim.load(scene("scenarios/winch/rotate_on_robots.yaml"))
    assert sc.tether_robot("tether1") == 0
    assert sc.tether_robot("tether2") == 1
    sim = tethersim.Simulation(sc)
    sim.set_desired_tension("robot2", 0.3)   # the winch robot2 carries
    sim.step(200)
    s = sim.state()
    assert s["desired_tension"][1] == pytest.approx(0.3)
    assert s["tether_winch_torque"][1] == pytest.approx(0.3 * 0.01, abs=1e-9)


def test_winch_commands():
    # The hoist's winch holds its drum (speed mode, 0) until told to reel in.
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/winch/hoist.yaml")))
    sim.set_winch_speed("line", 0.0)
    sim.step(500)
    s0 = sim.state()
    assert s0["tether_winch_length"][0] == pytest.approx(0.75, abs=1e-4)
    sim.set_winch_speed("line", 4.0)   # 0.04 m/s of rope at the 1 cm drum
    sim.step(1000)
    s1 = sim.state()
    assert s1["tether_winch_speed"][0] == pytest.approx(0.04, rel=0.005)
    assert s1["tether_winch_length"][0] == pytest.approx(0.75 - 0.04, abs=2e-3)
    # Motor torque off, the brake (5 N at the drum) on: held; off: it falls, paying out.
    sim.set_winch_torque("line", 0.0)
    sim.set_winch_brake("line", True)
    sim.step(300)
    assert abs(sim.state()["tether_winch_speed"][0]) < 1e-3
    sim.set_winch_brake("line", False)
    sim.step(100)
    assert sim.state()["tether_winch_speed"][0] < -0.1
    with pytest.raises(tethersim.InputError, match="set_winch_torque: torque: must be a finite number"):
        sim.set_winch_torque("line", float("nan"))
    fixed = tethersim.Simulation(tethersim.load(scene("scenarios/statics/hanging.yaml")))
    with pytest.raises(ValueError, match="not a winch"):
        fixed.set_winch_speed("line", 1.0)
    with pytest.raises(ValueError, match="not a winch"):
        fixed.set_winch_brake("line", True)
