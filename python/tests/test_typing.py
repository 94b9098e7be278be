"""The module as a Python library: a docstring on every public function,
class, method and property; the type stub (python/tethersim/__init__.pyi)
naming exactly what the module has, with state()'s keys; and the examples
accepted by `mypy --strict` with the stub."""
import ast
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import types

import numpy as np
import pytest
import tethersim
from conftest import ROOT, scene

STUB = os.path.join(ROOT, "python", "tethersim", "__init__.pyi")
EXAMPLES = sorted(os.path.join(ROOT, "examples", f) for f in os.listdir(os.path.join(ROOT, "examples")) if f.endswith(".py"))
CLASSES = ["Scenario", "Simulation"]
DUNDERS = {"__init__", "__getitem__"}
HAS_MYPY = importlib.util.find_spec("mypy") is not None


def stub_tree():
    with open(STUB) as f:
        return ast.parse(f.read(), STUB)


def is_typed_dict(node):
    return isinstance(node, ast.ClassDef) and any(isinstance(b, ast.Name) and b.id == "TypedDict" for b in node.bases)


def stub_class(name):
    (node,) = [n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == name]
    return node


def stub_runtime_names():
    """What the stub says the module holds: its functions, classes (but the
    TypedDicts) and variables; type aliases and TypedDicts exist for type
    checkers only."""
    names = set()
    for n in stub_tree().body:
        if isinstance(n, ast.FunctionDef) or (isinstance(n, ast.ClassDef) and not is_typed_dict(n)):
            names.add(n.name)
        elif isinstance(n, ast.AnnAssign):
            names.add(n.target.id)
    return names


def members(cls):
    """A class's own public members, with the dunders that say what it does
    (not the type's slot: Scenario's __init__ only says it has no constructor)."""
    return {k: v for k, v in vars(cls).items()
            if not k.startswith("_") or (k in DUNDERS and not isinstance(v, types.WrapperDescriptorType))}


def own_doc(name, obj):
    """A docstring without pybind11's signature line."""
    lines = (obj.__doc__ or "").splitlines()
    return "\n".join(l for l in lines if not l.startswith(name + "(")).strip()


def public():
    return {k for k in dir(tethersim) if not k.startswith("_")}


def signature_names(name, obj):
    """A pybind11 function's parameter names, from its signature line."""
    line = next(l for l in obj.__doc__.splitlines() if l.startswith(name + "("))
    inside = line[len(name) + 1:line.rindex(") ->")]
    names, depth, part = [], 0, ""
    for c in inside + ",":
        if c == "," and depth == 0:
            if part.strip():
                names.append(part.split(":")[0].strip())
            part = ""
            continue
        if c in "[(":
            depth += 1
        elif c in "])":
            depth -= 1
        part += c
    return [n for n in names if n != "self"]


def stub_params(node):
    return [a.arg for a in node.args.args if a.arg != "self"]


def test_every_public_name_has_a_docstring():
    assert {"load", "schema", "analyze", "plan_attachments", "Scenario", "Simulation", "Error", "InputError",
            "SimulationFault"} <= public()
    assert tethersim.__doc__.strip()
    for name in sorted(public()):
        obj = getattr(tethersim, name)
        if isinstance(obj, (dict, str)):
            continue   # data (build_info): its docstring would be its type's
        assert len(own_doc(name, obj)) > 20, name
        if isinstance(obj, type):
            for m, v in members(obj).items():
                doc = v.__doc__ if isinstance(v, property) else own_doc(m, v)
                assert doc and len(doc.strip()) > 20, name + "." + m


def test_docstrings_say_units_frames_and_errors():
    for cls in (tethersim.Scenario, tethersim.Simulation):
        assert "world frame" in cls.__doc__, cls
    units = {"set_wheel_speeds": "[rad/s]", "set_wheel_torques": "[N m]", "set_desired_tension": "[N]",
             "set_far_end_force": "[N]", "set_far_end_position": "[m]", "set_winch_torque": "[N m]",
             "set_winch_speed": "[rad/s]", "step": "", "run": "[s]", "reset": "", "uses_builtin": "",
             "use_builtin": "", "set_winch_brake": ""}
    for m, unit in units.items():
        doc = own_doc(m, getattr(tethersim.Simulation, m))
        assert "Raises" in doc and unit in doc, m
    for m in ["set_far_end_force", "set_far_end_position"]:
        assert "world frame" in getattr(tethersim.Simulation, m).__doc__, m
    assert "Raises" in own_doc("load", tethersim.load) and "Raises" in own_doc("__getitem__", tethersim.Scenario.__getitem__)


def test_the_state_docstring_lists_every_key():
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/spatial/turn_three_velocity.yaml")))
    doc = own_doc("state", tethersim.Simulation.state)
    listed = re.findall(r"^  ([a-z_]+): (\S.*?) \[([^\]]*)\] ", doc, re.M)
    assert [k for k, _, _ in listed] == list(sim.state())
    assert all(unit for _, _, unit in listed)
    with open(os.path.join(ROOT, "docs", "python.md")) as f:
        table = set(re.findall(r"^\| `([a-z_]+)` \|", f.read(), re.M))
    assert set(sim.state()) == table


def test_the_stub_names_what_the_module_has():
    assert stub_runtime_names() == public() | {"__version__"}
    for name in CLASSES:
        node = stub_class(name)
        defs = {n.name: n for n in node.body if isinstance(n, ast.FunctionDef)}
        runtime = members(getattr(tethersim, name))
        assert set(defs) == set(runtime), name
        for m, d in defs.items():
            is_property = any(isinstance(x, ast.Name) and x.id == "property" for x in d.decorator_list)
            assert is_property == isinstance(runtime[m], property), name + "." + m
            if not is_property:
                assert stub_params(d) == signature_names(m, runtime[m]), name + "." + m
    for n in stub_tree().body:
        if isinstance(n, ast.FunctionDef):
            assert stub_params(n) == signature_names(n.name, getattr(tethersim, n.name)), n.name
    for name in ["Error", "InputError", "SimulationFault"]:
        bases = [b.id for b in stub_class(name).bases]
        assert bases == [b.__name__ for b in getattr(tethersim, name).__bases__], name


def annotations(name):
    return {n.target.id: ast.unparse(n.annotation) for n in stub_class(name).body if isinstance(n, ast.AnnAssign)}


def required(name):
    return {k for k, a in annotations(name).items() if not a.startswith("NotRequired")}


def check_types(d, name):
    for k, a in annotations(name).items():
        if k not in d:
            continue
        v = d[k]
        if "FloatArray" in a:
            assert isinstance(v, np.ndarray) and v.dtype == np.float64, k
        elif a == "float":
            assert type(v) is float, k
        elif a == "SupportType":
            assert v in ("none", "vertex", "edge", "face"), k


def test_state_keys_are_the_stubs_typed_dict():
    sim = tethersim.Simulation(tethersim.load(scene("scenarios/spatial/turn_three_velocity.yaml")))
    for steps in (0, 50):
        sim.step(steps)
        st = sim.state()
        assert set(st) == set(annotations("State")) == required("State")
        check_types(st, "State")


def test_results_are_the_stubs_typed_dicts():
    controlled = tethersim.Simulation(tethersim.load(scene("scenarios/paper/rotate_velocity.yaml"), ["duration_s=0.05"])).run()
    assert set(controlled) == set(annotations("RunResult"))
    check_types(controlled, "RunResult")
    passive = tethersim.Simulation(tethersim.load(scene("scenarios/passive.yaml"), ["duration_s=0.05"])).run()
    assert set(passive) == required("RunResult")
    a = tethersim.analyze(tethersim.load(scene("scenarios/paper/rotate_velocity.yaml")))
    assert set(a) == set(annotations("Feasibility")) and a["motions"]
    assert all(set(m) == set(annotations("Motion")) for m in a["motions"])
    assert set(tethersim.build_info) == set(annotations("BuildInfo"))
    for k in tethersim.schema():
        assert required("SchemaKey") <= set(k) <= set(annotations("SchemaKey")), k["path"]


def stub_dir(tmp_path):
    d = tmp_path / "stubs" / "tethersim"
    d.mkdir(parents=True, exist_ok=True)
    shutil.copy(STUB, d / "__init__.pyi")
    shutil.copy(os.path.join(ROOT, "python", "tethersim", "py.typed"), d / "py.typed")
    return str(tmp_path / "stubs")


def mypy(tmp_path, *args, module="mypy"):
    env = dict(os.environ, MYPYPATH=stub_dir(tmp_path))
    return subprocess.run([sys.executable, "-m", module, *args], capture_output=True, text=True, env=env, cwd=str(tmp_path))


@pytest.mark.skipif(not HAS_MYPY, reason="mypy is not importable by " + sys.executable)
def test_examples_pass_mypy_strict_with_the_stub(tmp_path):
    assert len(EXAMPLES) >= 2
    p = mypy(tmp_path, "--strict", "--no-incremental", *EXAMPLES)
    assert p.returncode == 0, p.stdout + p.stderr
    p = mypy(tmp_path, "--strict", "--no-incremental", STUB)
    assert p.returncode == 0, p.stdout + p.stderr


@pytest.mark.skipif(not HAS_MYPY, reason="mypy is not importable by " + sys.executable)
def test_mypy_rejects_a_wrong_use(tmp_path):
    """The stub is precise enough to catch mistakes (so the examples' pass means something)."""
    bad = tmp_path / "bad.py"
    bad.write_text("import tethersim\n"
                   "s = tethersim.Simulation(tethersim.load('x.yaml')).state()\n"
                   "n: int = s['support_type']\n"
                   "s['no_such_key']\n")
    p = mypy(tmp_path, "--strict", "--no-incremental", str(bad))
    assert p.returncode == 1
    assert "support_type" in p.stdout or "Literal" in p.stdout, p.stdout
    assert 'has no key "no_such_key"' in p.stdout, p.stdout


@pytest.mark.skipif(not HAS_MYPY, reason="mypy is not importable by " + sys.executable)
def test_stubtest_finds_the_stub_matches_the_module(tmp_path):
    """mypy's stubtest compares every signature with the built module; the
    type-only names and pybind11's metaclass are all it may report."""
    type_only = [n.name for n in stub_tree().body if is_typed_dict(n)]
    type_only += [t.id for n in stub_tree().body if isinstance(n, ast.Assign) for t in n.targets]
    allow = tmp_path / "allow.txt"
    allow.write_text("\n".join(["tethersim." + n for n in type_only] +
                               ["tethersim.Scenario", "tethersim.Simulation", "tethersim.Scenario.__init__"]) + "\n")
    p = mypy(tmp_path, "--allowlist", str(allow), "--ignore-unused-allowlist", "tethersim", module="mypy.stubtest")
    assert p.returncode == 0, p.stdout + p.stderr
