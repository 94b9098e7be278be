"""The scenario keys the docs name exist (the commands, links and commits the
docs show: test_doc_commands.py): every `a.b.c` in README.md,
CONTRIBUTING.md and docs/*.md whose first part is a scenario section must be
a scenario key (robots[0].x_m and robots.0.x_m as robots[].x_m), a section
of keys, or a key of the summary.json a run writes; file names (plan.json)
are not keys."""
import glob
import json
import os
import re

import tethersim
from conftest import ROOT, cli, scene

TOKEN = re.compile(r"`([a-z_]+(?:\.[a-z_0-9\[\]]+)+)(?:[=:][^`]*)?`")
FILE_ENDINGS = (".json", ".csv", ".yaml", ".md", ".gz", ".obj", ".stl", ".txt", ".html", ".py", ".sh", ".cpp", ".h")


def pattern(path):
    return re.sub(r"\.(\d+)(?=\.|$)", "[]", re.sub(r"\[\d+\]", "[]", path))


def flat(d, prefix=""):
    for k, v in d.items():
        p = prefix + "." + k if prefix else k
        yield p
        if isinstance(v, dict):
            yield from flat(v, p)


def known_names(tmp_path):
    keys = {pattern(k["path"]) for k in tethersim.schema()}
    names = set(keys)
    for k in keys:
        parts = k.split(".")
        names.update(".".join(parts[:i]) for i in range(1, len(parts)))
    # What summary.json holds, from a box and from a mesh block.
    for i, path in enumerate([None, scene("scenarios/shapes/l_turn_torque.yaml")]):
        out = str(tmp_path / ("run%d" % i))
        status, err = cli("run", *([path] if path else []), "--quiet", "--set", "duration_s=0.05", "--out", out)
        assert status == 0, err
        with open(os.path.join(out, "summary.json")) as f:
            names.update(pattern(p) for p in flat(json.load(f)))
    return names, {k.split(".")[0].split("[")[0] for k in keys}


def unknown(text, names, sections):
    bad = set()
    for m in TOKEN.finditer(text):
        tok = m.group(1)
        if tok.endswith(FILE_ENDINGS) or tok.split(".")[0].split("[")[0] not in sections:
            continue
        if pattern(tok) not in names:
            bad.add(tok)
    return bad


def test_every_key_the_docs_name_exists(tmp_path):
    names, sections = known_names(tmp_path)
    files = [os.path.join(ROOT, "README.md"), os.path.join(ROOT, "CONTRIBUTING.md")]
    files += sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))
    assert len(files) > 10
    bad = {}
    for f in files:
        with open(f) as fh:
            b = unknown(fh.read(), names, sections)
        if b:
            bad[os.path.relpath(f, ROOT)] = sorted(b)
    assert not bad, bad
    # The check sees a key that is not one, in any of its spellings.
    assert unknown("`control.no_such_gain` and `robots.0.x_mm` and `block.mass_kg`", names, sections) == \
        {"control.no_such_gain", "robots.0.x_mm"}
