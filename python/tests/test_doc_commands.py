"""What the docs show works: every command of a ```sh block in README.md,
CONTRIBUTING.md and docs/*.md runs (the short ones) or parses (the long
ones, each listed below with the reason); every ```python block of the
guide pages runs; every relative link and #anchor resolves; every commit
the docs date a figure by exists; no development vocabulary.

Commands run in a scratch folder that links the source tree's scenarios,
config, scripts, examples and bench and holds build/tethersim (the binary
under test), block by block in each page's order, so that `run --out
out/demo` then `view out/demo` work as a reader would type them. A `run`
gets `--set duration_s=0.05`; a `sweep` runs as `sweep --check`. A command
"parses" when its program exists, each option it gives is one the program's
`--help` lists, each `--set` key is a scenario key and each input it names
exists (or is the output of an earlier command checked the same way)."""
import glob
import os
import re
import shlex
import subprocess
import sys

import pytest

import tethersim
from conftest import BINARY, ROOT

PAGES = [os.path.join(ROOT, "README.md"), os.path.join(ROOT, "CONTRIBUTING.md")] + sorted(
    glob.glob(os.path.join(ROOT, "docs", "*.md")))
GUIDE_PYTHON = {"README.md", "getting-started.md", "python.md"}   # pages whose python blocks run

# Commands checked for parsing only, and why (a regular expression on the command).
PARSE_ONLY = [
    (r"^bash scripts/(setup|test|make_package|fuzz|package_test|slurm_\w+)\.sh\b",
     "installs packages, builds or runs the whole suite: syntax-checked with bash -n"),
    (r"^bash \.ci/run\b", "the whole CI: syntax-checked with bash -n"),
    (r"^bash scripts/update_schema_doc\.sh\b", "rewrites docs/scenario-schema.md: syntax-checked"),
    (r"tethersim plan-attachments\b", "the search takes 10-60 s"),
    (r"scripts/(validation_report|paper_table|task_battery|run_benchmarks|engine_comparison|sweep_at_scale|"
     r"sweep_scaling|soak|measure_tethers)\.py\b", "minutes of runs (or needs the benchmark build): --help and options"),
    (r"tethersim sweep-merge\b", "needs shard folders"),
]
NOT_OURS = ("apt-get", "cp", "cd", "cmake", "xdg-open", "valgrind", "g++", "mkdir", "./build/velocity_tracker")


def blocks(path):
    """(language, text) of each fenced block, in order."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return [(m.group(1), m.group(2)) for m in re.finditer(r"^```(\w*)\n(.*?)^```", text, re.S | re.M)]


def commands(text):
    """The commands of an sh block: continuation lines joined, comments dropped, `&&` split."""
    out = []
    for line in text.replace("\\\n", " ").splitlines():
        words = shlex.split(line, comments=True)
        while words:
            cut = words.index("&&") if "&&" in words else len(words)
            if words[:cut]:
                out.append(words[:cut])
            words = words[cut + 1:]
    return out


def parse_only_reason(line):
    for pattern, reason in PARSE_ONLY:
        if re.search(pattern, line):
            return reason
    return None


def help_options(argv, cwd):
    p = subprocess.run(argv + ["--help"], capture_output=True, text=True, cwd=cwd, timeout=60)
    assert p.returncode == 0, f"{' '.join(argv)} --help: {p.stderr}"
    return set(re.findall(r"(--[a-z][a-z0-9-]*)", p.stdout)) | set(re.findall(r"(?<![\w-])(-[a-zA-Z])\b", p.stdout))


KEYS = None


def scenario_key(path):
    global KEYS
    if KEYS is None:
        pat = lambda k: re.sub(r"\.(\d+)(?=\.|$)", "[]", re.sub(r"\[\d+\]", "[]", k))   # noqa: E731
        KEYS = {pat(k["path"]) for k in tethersim.schema()}
    return re.sub(r"\.(\d+)(?=\.|$)", "[]", re.sub(r"\[\d+\]", "[]", path)) in KEYS


def placeholder(word):
    """SCENARIO, RUN_DIR, OUT/shard_3, [--shards N]: a name the reader fills in."""
    return word.startswith("[") or word.endswith("]") or bool(re.search(r"(^|/)[A-Z][A-Z0-9_]*(/|$|\*|\.\.\.)", word))


class Scratch:
    """A folder that looks like the source tree to the commands, with build/tethersim the binary under test."""

    def __init__(self, tmp_path):
        self.dir = str(tmp_path)
        for d in ("scenarios", "config", "scripts", "examples", "bench", "tests", "docs"):
            os.symlink(os.path.join(ROOT, d), os.path.join(self.dir, d))
        os.makedirs(os.path.join(self.dir, "build"))
        os.symlink(BINARY, os.path.join(self.dir, "build", "tethersim"))
        self.made = set()   # outputs of commands that were only parsed

    def exists(self, rel):
        return os.path.exists(os.path.join(self.dir, rel)) or any(rel == m or rel.startswith(m + "/") for m in self.made)


def check_tethersim(words, scratch, parse_only):
    """Runs (or, with parse_only, parses) one tethersim command; returns what was done."""
    argv = [os.path.join(scratch.dir, "build", "tethersim")] + words[1:]
    sub = words[1] if len(words) > 1 and not words[1].startswith("-") else None
    opts = help_options(argv[:2] if sub else argv[:1], scratch.dir)
    inputs, outputs, it = [], [], iter(range(2 if sub else 1, len(words)))
    for i in it:
        w = words[i]
        if w.startswith("-"):
            assert w.split("=")[0] in opts, f"{' '.join(words)}: {w} is not an option of tethersim {sub or ''}"
            if w in ("--set", "--out", "--as", "--shard", "--shards", "--jobs", "-j", "--frame-rate", "--js-root"):
                v = words[next(it)]
                if w == "--set":
                    assert scenario_key(v.split("=")[0]), f"{' '.join(words)}: {v.split('=')[0]} is not a scenario key"
                if w == "--out":
                    outputs.append(v)
        elif not placeholder(w):
            inputs.append(w)
    missing = [x for x in inputs if not os.path.exists(os.path.join(scratch.dir, x))]
    assert all(scratch.exists(x) for x in missing), f"{' '.join(words)}: no {missing}"
    if sub == "sweep" and inputs:   # its folder, for a later view; the sweep itself runs as --check
        scratch.made.add("out/sweeps/" + os.path.splitext(os.path.basename(inputs[0]))[0])
    if parse_only or missing or any(placeholder(w) for w in words):
        scratch.made.update(outputs)
        return "parsed"
    if sub == "run":
        argv += ["--set", "duration_s=0.05", "--quiet"]
    if sub == "sweep" and "--check" not in words:
        argv = [argv[0], "sweep", inputs[0], "--check"]
    p = subprocess.run(argv, capture_output=True, text=True, cwd=scratch.dir, timeout=300)
    ok = (0, 4) if sub in ("analyze", "plan-attachments") else (0,)
    assert p.returncode in ok, f"{' '.join(words)}: exit {p.returncode}: {p.stderr[-2000:]}"
    return "ran as --check" if sub == "sweep" and "--check" not in words else "ran"


def check_python_script(words, scratch, parse_only):
    script = next(w for w in words if w.endswith(".py"))
    path = os.path.join(scratch.dir, script)
    assert os.path.exists(path), f"{' '.join(words)}: no {script}"
    rest = words[words.index(script) + 1:]
    opts = help_options([sys.executable, path], scratch.dir)
    for w in rest:
        if w.startswith("-") and not w.startswith("--benchmark_"):
            assert w.split("=")[0] in opts, f"{' '.join(words)}: {w} is not an option of {script}"
    inputs = [w for w in rest if not w.startswith("-") and "/" in w and not placeholder(w)]
    assert all(scratch.exists(x) for x in inputs), f"{' '.join(words)}: no {inputs}"
    if parse_only or any(not os.path.exists(os.path.join(scratch.dir, x)) for x in inputs):
        return "parsed"
    p = subprocess.run([sys.executable, path] + rest, capture_output=True, text=True, cwd=scratch.dir, timeout=300)
    assert p.returncode == 0, f"{' '.join(words)}: exit {p.returncode}: {p.stderr[-2000:]}"
    return "ran"


def check_command(words, scratch):
    line = " ".join(words)
    reason = parse_only_reason(line)
    prog = words[0]
    if prog in ("tethersim", "build/tethersim"):
        return check_tethersim(words, scratch, reason is not None)
    if prog in ("python3", "/usr/bin/python3") and len(words) > 1 and words[1].endswith(".py"):
        return check_python_script(words, scratch, reason is not None)
    if prog == "bash":
        path = os.path.join(ROOT, words[1])
        assert os.path.exists(path), f"{line}: no {words[1]}"
        p = subprocess.run(["bash", "-n", path], capture_output=True, text=True)
        assert p.returncode == 0, f"{line}: {p.stderr}"
        return "parsed"
    if prog == "ctest":
        with open(os.path.join(ROOT, "tests", "CMakeLists.txt")) as f:
            cmake = f.read()
        for i, w in enumerate(words):
            if w == "-L":
                for label in words[i + 1].split("|"):
                    assert re.search(r"\b" + re.escape(label) + r"\b", cmake), f"{line}: no label {label}"
        return "parsed"
    assert prog in NOT_OURS, f"{line}: a command the docs test does not know (add it to NOT_OURS or PARSE_ONLY)"
    return "skipped"


@pytest.mark.parametrize("page", [os.path.relpath(p, ROOT) for p in PAGES])
def test_every_command_runs_or_parses(page, tmp_path):
    scratch = Scratch(tmp_path)
    done = []
    for lang, text in blocks(os.path.join(ROOT, page)):
        if lang in ("sh", "bash"):
            for words in commands(text):
                done.append((check_command(words, scratch), " ".join(words)))
        elif lang == "python" and os.path.basename(page) in GUIDE_PYTHON:
            p = subprocess.run([sys.executable, "-c", text], capture_output=True, text=True, cwd=scratch.dir,
                               timeout=300)
            assert p.returncode == 0, f"{page}: a python block failed: {p.stderr[-2000:]}"
            done.append(("ran", "python block"))
    print("\n".join(f"{what}: {cmd}" for what, cmd in done))


def test_the_quick_start_commands_are_what_ci_runs():
    with open(os.path.join(ROOT, "README.md")) as f:
        readme = f.read()
    quick = readme[readme.index("## Quick start"):]
    sh = re.search(r"```sh\n(.*?)```", quick, re.S).group(1)
    assert [c for c in commands(sh)] == [["bash", "scripts/setup.sh"], ["bash", "scripts/test.sh"]]
    with open(os.path.join(ROOT, ".ci", "run")) as f:
        assert "\nbash scripts/test.sh\n" in f.read()


def slug(heading):
    h = re.sub(r"[^\w\- ]", "", heading.strip().lower().replace("`", ""))
    return h.replace(" ", "-")


def anchors(path):
    with open(path, encoding="utf-8") as f:
        text = re.sub(r"^```.*?^```", "", f.read(), flags=re.S | re.M)
    seen, out = {}, set()
    for m in re.finditer(r"^#{1,6} (.+)$", text, re.M):
        s = slug(m.group(1))
        out.add(s if s not in seen else f"{s}-{seen[s]}")
        seen[s] = seen.get(s, 0) + 1
    return out


def test_every_relative_link_and_anchor_resolves():
    bad = []
    for page in PAGES:
        with open(page, encoding="utf-8") as f:
            text = re.sub(r"^```.*?^```", "", f.read(), flags=re.S | re.M)
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):
                continue
            file, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(page), file)) if file else page
            if not os.path.exists(dest):
                bad.append(f"{os.path.relpath(page, ROOT)}: {target}: no file")
            elif anchor and dest.endswith(".md") and anchor not in anchors(dest):
                bad.append(f"{os.path.relpath(page, ROOT)}: {target}: no heading with that anchor")
    assert not bad, "\n".join(bad)
    assert slug("Wrench feasibility: `tethersim analyze`") == "wrench-feasibility-tethersim-analyze"


def test_every_commit_the_docs_name_exists():
    if subprocess.run(["git", "-C", ROOT, "rev-parse"], capture_output=True).returncode != 0:
        pytest.skip("not a git checkout")
    named = set()
    for page in PAGES:
        with open(page, encoding="utf-8") as f:
            named.update(re.findall(r"\bcommits? (?:[0-9a-f]{7,40}(?:,? (?:and )?)?)+", f.read()))
    hashes = {h for phrase in named for h in re.findall(r"\b[0-9a-f]{7,40}\b", phrase) if re.search(r"\d", h)}
    assert len(hashes) > 5
    bad = [h for h in sorted(hashes)
           if subprocess.run(["git", "-C", ROOT, "cat-file", "-t", h], capture_output=True, text=True).stdout.strip()
           != "commit"]
    assert not bad, f"commits the docs name that this repository does not have: {bad}"


def test_no_development_vocabulary():
    bad = []
    for page in PAGES:
        with open(page, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                for m in re.finditer(r"\b(?:[Ss]top \d+|[Ii]ssue \d+|this stop|the brief|[Ss]ession \d+)\b", line):
                    if "bullet3 issue" not in line:
                        bad.append(f"{os.path.relpath(page, ROOT)}:{n}: {m.group(0)}")
    assert not bad, "\n".join(bad)
