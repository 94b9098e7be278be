"""tethersim.load: files, dicts and overrides validated as the CLI validates
them; bad input raises InputError carrying the CLI's one-line message."""
import os

import pytest
import tethersim
from conftest import ROOT, cli, scene


def cli_message(*args):
    status, err = cli(*args)
    assert status == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("tethersim: "), err
    return lines[0][len("tethersim: "):]


def test_loads_a_file_with_overrides():
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"), ["duration_s=2", "block.mass_kg=0.2"])
    assert s.name == "rotate_velocity"
    assert s.duration_s == 2.0
    assert s.robots == ["robot1", "robot2"]
    assert s.tethers == ["tether1", "tether2"]
    assert s.overrides == ["duration_s=2", "block.mass_kg=0.2"]
    assert s.tracker("robot1")["step_gain_m_N"] == 0.02
    assert s.tether_robot("tether2") == 1
    assert s.control_enabled


def test_loads_a_path_object_and_a_dict():
    import pathlib
    assert tethersim.load(pathlib.Path(scene("scenarios/passive.yaml"))).name == tethersim.load(
        scene("scenarios/passive.yaml")).name
    d = tethersim.load({"name": "from_dict", "duration_s": 0.5, "block": {"mass_kg": 0.3}})
    assert d.name == "from_dict"
    assert d.duration_s == 0.5
    assert d.source == "<dict>"


def test_input_error_is_an_exception_with_the_cli_message(tmp_path):
    assert issubclass(tethersim.InputError, Exception)
    path = scene("scenarios/passive.yaml")
    with pytest.raises(tethersim.InputError) as e:
        tethersim.load(path, ["block.mass_kg=-1"])
    assert str(e.value) == cli_message("run", path, "--set", "block.mass_kg=-1", "--out", str(tmp_path / "never"))
    assert not (tmp_path / "never").exists()


@pytest.mark.parametrize("case", ["dotted_key.yaml", "description_map.yaml"])
def test_bad_files_raise_the_cli_message(case):
    path = os.path.join(ROOT, "tests", "bad_input", case)
    with pytest.raises(tethersim.InputError) as e:
        tethersim.load(path)
    assert str(e.value) == cli_message("run", path)


def test_unknown_key_in_a_dict_and_a_missing_file():
    with pytest.raises(tethersim.InputError, match="no_such_key"):
        tethersim.load({"block": {"no_such_key": 1}})
    with pytest.raises(tethersim.InputError) as e:
        tethersim.load("/nonexistent/scene.yaml")
    assert str(e.value) == cli_message("run", "/nonexistent/scene.yaml")


def test_an_infeasible_task_is_refused_as_the_cli_refuses_it():
    path = scene("scenarios/spatial/slide_diagonal_2_velocity.yaml")
    s = tethersim.load(path)
    with pytest.raises(tethersim.InputError) as e:
        tethersim.Simulation(s)
    assert str(e.value) == cli_message("run", path)
