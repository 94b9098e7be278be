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
    assert s["duration_s"] == 2.0
    assert s.robots == ["robot1", "robot2"]
    assert s.tethers == ["tether1", "tether2"]
    assert s.overrides == ["duration_s=2", "block.mass_kg=0.2"]
    assert s.tracker("robot1")["step_gain_m_N"] == 0.02
    assert s.tether_robot("tether2") == 1
    assert s["control.enabled"]


def test_loads_a_path_object_and_a_dict():
    import pathlib
    assert tethersim.load(pathlib.Path(scene("scenarios/passive.yaml"))).name == tethersim.load(
        scene("scenarios/passive.yaml")).name
    d = tethersim.load({"name": "from_dict", "duration_s": 0.5, "block": {"mass_kg": 0.3}})
    assert d.name == "from_dict"
    assert d["duration_s"] == 0.5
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


def test_special_files_and_output_paths_are_refused_before_any_work(tmp_path):
    # A FIFO is refused with the CLI's message, never opened and waited on.
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)
    with pytest.raises(tethersim.InputError) as e:
        tethersim.load(str(fifo))
    assert str(e.value) == cli_message("run", str(fifo))
    assert "is a FIFO, not a scenario file" in str(e.value)
    # run(out=...) naming a file: refused before the first step.
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/passive.yaml"), ["duration_s=0.05"]))
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    with pytest.raises(tethersim.InputError, match="exists and is not a folder"):
        sim.run(out=str(blocker))
    with pytest.raises(tethersim.InputError, match="cannot create the folder"):
        sim.run(out=str(blocker / "under"))
    assert sim.steps == 0 and blocker.read_text() == "x"
    # A path as bytes is the file's name; "" and a NUL byte name no file.
    s = tethersim.load(os.fsencode(scene("scenarios/passive.yaml")))
    assert s.name == "passive"
    with pytest.raises(tethersim.InputError, match="an empty path names no file"):
        tethersim.load("")
    with pytest.raises(tethersim.InputError, match="the path holds a NUL byte"):
        tethersim.load(scene("scenarios/passive.yaml") + "\0.other")


def test_an_infeasible_task_is_refused_as_the_cli_refuses_it():
    path = scene("scenarios/spatial/slide_diagonal_2_velocity.yaml")
    s = tethersim.load(path)
    with pytest.raises(tethersim.InputError) as e:
        tethersim.Simulation(s)
    assert str(e.value) == cli_message("run", path)


def test_to_dict_holds_every_key_and_loads_back_to_the_same_scenario(tmp_path):
    s = tethersim.load(scene("scenarios/spatial/path_l_torque.yaml"),
                       ["block.mass_kg=0.1234567", "robots.0.tracker.kd_N_m_s_N=0.00071", "seed=11"])
    d = s.to_dict()
    assert d["block"]["mass_kg"] == 0.1234567
    assert d["robots"][0]["tracker"]["kd_N_m_s_N"] == 0.00071
    assert d["seed"] == 11
    # Every key of the schema outside list items is in the dict, and nothing else.
    def leaves(x, at=""):
        if isinstance(x, dict):
            for k, v in x.items():
                yield from leaves(v, at + ("." if at else "") + k)
        elif isinstance(x, list) and x and isinstance(x[0], dict):
            yield at
            for item in x:
                yield from leaves(item, at + "[]")
        else:
            yield at
    declared = {k["path"] for k in tethersim.schema()}
    written = set(leaves(d))
    assert written <= declared, written - declared
    assert {p for p in declared if "[]" not in p} <= written
    # Loaded back, the dict gives the same run, byte for byte.
    again = tethersim.load(d, ["duration_s=0.5"])
    d["duration_s"] = 0.5
    assert again.to_dict() == d
    a, b = tmp_path / "a", tmp_path / "b"
    tethersim.Simulation(tethersim.load(scene("scenarios/spatial/path_l_torque.yaml"),
                                        ["block.mass_kg=0.1234567", "robots.0.tracker.kd_N_m_s_N=0.00071", "seed=11",
                                         "duration_s=0.5"])).run(out=str(a))
    tethersim.Simulation(again).run(out=str(b))
    assert (a / "timeseries.csv").read_bytes() == (b / "timeseries.csv").read_bytes()


def test_keys_by_path_and_the_schema():
    s = tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"))
    assert s["block.mass_kg"] == s.to_dict()["block"]["mass_kg"]
    assert s["robots[1].x_m"] == 0.8 and s["robots.1.x_m"] == 0.8
    assert s["tethers[0].end.type"] == "robot"
    assert s["block.size_m"] == (0.3, 0.3, 0.5)
    with pytest.raises(KeyError):
        s["block.no_such_key"]
    with pytest.raises(IndexError):
        s["robots[5].x_m"]
    # The key path grammar of --set: no empty parts, no leading or trailing dot.
    for bad, why in [("block..mass_kg", "an empty part between two dots"), (".block.mass_kg", "must not start with a dot"),
                     ("block.mass_kg.", "must not end with a dot"), ("robots[x].x_m", "a list index is 1 to 9 digits")]:
        with pytest.raises(KeyError, match=why):
            s[bad]
    keys = {k["path"]: k for k in tethersim.schema()}
    assert keys["block.mass_kg"]["unit"] == "kg" and keys["block.mass_kg"]["min_open"]
    assert keys["solver.type"]["choices"][0] == "sequential_impulse"
    assert keys["robots[].tracker.kp_N_m_N"]["default"] == "config:control.tracker.kp_N_m_N"
    # The tracker and robot model views are cut from the same dict.
    assert s.tracker("robot2") == s.to_dict()["robots"][1]["tracker"]
    assert s.robot_model["wheel_radius_m"] == s["robot.wheel_radius_m"]


def navigate(d, key):
    """What s[key] gave when it navigated to_dict() part by part (the reference)."""
    v = d
    for part in key.replace("[", ".").replace("]", ".").split("."):
        if not part:
            continue
        if isinstance(v, list):
            if not part.isdigit():
                raise KeyError(key)
            if int(part) >= len(v):
                raise IndexError(key)
            v = v[int(part)]
        elif isinstance(v, dict) and part in v:
            v = v[part]
        else:
            raise KeyError(key)
    return v


def outcome(f, key):
    try:
        return ("value", f(key))
    except (KeyError, IndexError) as e:
        return (type(e).__name__, None)


def every_path(v, at=""):
    """Every path to_dict() holds: sections, lists, items, keys, a path end's points."""
    yield at
    if isinstance(v, dict):
        for k, x in v.items():
            yield from every_path(x, at + "." + k if at else k)
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from every_path(x, "%s[%d]" % (at, i))


def schema_paths(d):
    """The schema's paths with each [] as every index of its list and one past its end."""
    out = []
    for k in tethersim.schema():
        paths = [k["path"]]
        while any("[]" in p for p in paths):
            grown = []
            for p in paths:
                if "[]" not in p:
                    grown.append(p)
                    continue
                head, tail = p.split("[]", 1)
                try:
                    n = len(navigate(d, head))
                except (KeyError, IndexError, TypeError):
                    n = 0
                grown += ["%s[%d]%s" % (head, i, tail) for i in range(n + 1)]
            paths = grown
        out += paths
    return out


LOOKUP_CASES = [
    ("scenarios/paper/rotate_velocity.yaml", []),
    ("scenarios/spatial/path_l_velocity.yaml", []),           # control.path items
    ("scenarios/winch/rotate_torque.yaml", []),               # winch ends
    ("scenarios/statics/hanging.yaml", ["tethers.0.end.type=path", "tethers.0.end.path=[[0,0,0,1.5],[0.2,0,0,20]]"]),
]


@pytest.mark.parametrize("path,overrides", LOOKUP_CASES, ids=[c[0].split("/")[-1] for c in LOOKUP_CASES])
def test_a_key_by_path_is_the_dict_navigated(path, overrides):
    """s[key] reads only the key, with the values and errors of navigating to_dict()."""
    s = tethersim.load(scene(path), overrides)
    d = s.to_dict()
    keys = [p for p in every_path(d) if p]
    keys += schema_paths(d)
    keys += [k.replace("[", ".").replace("]", "") for k in keys if "[" in k]   # robots.0.x_m
    keys += ["robots[01].x_m", "robots[0]", "robots", "block", "control", "robots[0].tracker", "robots[999999999]",
             "block.mass_kg.x", "block.size_m[0]", "block.size_m.0", "robots.x_m", "robots[0].no_such_key",
             "no_such_key", "block.no_such_key", "robots[0][0]", "tethers[0].end.path[0]", "tethers[0].end.path[0][1]",
             "tethers[0].end.path[7]", "tethers[0].end.path.x", "control.path[0]", "control.path[0].x"]
    seen = set()
    for key in keys:
        got, expected = outcome(lambda k: s[k], key), outcome(lambda k: navigate(d, k), key)
        assert got == expected, key
        seen.add(got[0])
    assert seen == {"value", "KeyError", "IndexError"}
    # What it gives is new each time: changing it changes nothing.
    s["block"]["mass_kg"] = -1.0
    assert s["block.mass_kg"] == d["block"]["mass_kg"]


def test_a_waypoint_by_index():
    s = tethersim.load(scene("scenarios/statics/hanging.yaml"), LOOKUP_CASES[3][1])
    assert s["tethers[0].end.path[1]"] == (0.2, 0.0, 0.0, 20.0)
    assert s["tethers[0].end.path"] == [(0.0, 0.0, 0.0, 1.5), (0.2, 0.0, 0.0, 20.0)]
    with pytest.raises(IndexError):
        s["tethers[0].end.path[2]"]
    with pytest.raises(KeyError):
        s["tethers[0].end.path[1].t_s"]
    with pytest.raises(KeyError):
        s["tethers[0].end.force_N"]   # not used by a path end
