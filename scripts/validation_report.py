#!/usr/bin/env python3
"""Runs the physics tests that compare tethersim with closed forms and writes
their comparisons into docs/validation.md: for every quantity, the reference
(the closed form or bound), the error measured in this run and the test's
tolerance, side by side. The numbers are the ones the tests assert: each
test records them (tests/validation_record.h) and this script reads the
test binaries' XML reports. Tests labelled known_failing are run too and
marked, so the page shows how far they stay.

    scripts/validation_report.py [--build build] [--write docs/validation.md] [--jobs 2]
    scripts/validation_report.py --print          # the tables on stdout, the page untouched

The test binaries must be built (cmake --build build --target statics_test
winch_test ground_friction_test tether_limits_test friction_creep_test
shapes_test). About 10 minutes on 2 cores. Standard library only.
"""
import argparse
import concurrent.futures
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from _doc_section import ROOT, stamp, write_section  # noqa: E402

# (binary, gtest filter, section title, the reference in a line)
GROUPS = [
    ("statics_test", "*", "Statics: thesis Examples 1 and 2, the hanging tether",
     "scenarios/statics/: the suspended block against the heavy-chain (catenary) answer and the massless 3x2 "
     "system, the hanging line's two sensors, the block's breakaway on the ground"),
    ("winch_test", "Winch.*:WinchKnownFailing.*", "Winches",
     "scenarios/winch/hoist.yaml, lower_on_brake.yaml, robot_reel.yaml against the drum's equations of motion"),
    ("friction_creep_test", "*", "Static friction: no creep",
     "scenarios/control/hold_velocity.yaml with the controller off, 60 s"),
    ("tether_limits_test", "LongChain.*:LightTether.*", "Long and light tethers in the thesis scene",
     "the thesis scene under control, 3 s, at the defaults"),
    ("shapes_test", "ShapesAtRest.*:ShapesRoll.*:ShapesKnownFailing.LShaped*:ShapesKnownFailing.Standing*:"
     "ShapesKnownFailing.Lying*",
     "Shapes at rest and rolling", "a body alone on the ground for 2 s; a lying cylinder towed by its top"),
    ("ground_friction_test", "*", "Block-ground friction in every direction",
     "thesis Example 2 with the pull turned about z: breakaway at mu (M g - f_z), the slide along the pull, no turn"),
]


def run_group(build, binary, flt, xml_dir):
    exe = os.path.join(build, "tests", binary)
    if not os.access(exe, os.X_OK):
        raise SystemExit(f"{exe}: not built (cmake --build {build} --target {binary})")
    xml = os.path.join(xml_dir, binary + ".xml")
    subprocess.run([exe, "--gtest_filter=" + flt, "--gtest_output=xml:" + xml], cwd=ROOT,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if not os.path.exists(xml):
        raise SystemExit(f"{exe}: wrote no report")
    return binary, xml


def records(xml):
    """(test, failed, quantity, reference, measured, tolerance, unit) per recorded comparison, in order;
    and (test, first line of its failure) for each test that recorded none (it stopped at an earlier
    assertion)."""
    out, silent = [], []
    for case in ET.parse(xml).getroot().iter("testcase"):
        test = case.get("classname") + "." + case.get("name")
        failure = case.find("failure")
        props = [p for p in case.iter("property") if p.get("name", "").startswith("validation_")]
        props.sort(key=lambda p: int(p.get("name").split("_")[1]))
        for p in props:
            quantity, reference, measured, tolerance, unit = p.get("value").split("|")
            out.append((test, failure is not None, quantity, reference, float(measured), float(tolerance), unit))
        if not props and failure is not None:
            lines = (failure.get("message") or "").strip().splitlines() if failure is not None else []
            silent.append((test, lines[-1].strip() if lines else "failed"))
        if failure is not None and "KnownFailing" not in test:
            print(f"warning: {test} failed (it is not known_failing)", file=sys.stderr)
    return out, silent


RELATIVE_UNITS = ("relative", "of the length", "of the mean")


def show(v, unit, signed):
    u = unit.split(":", 1)[-1]
    if u in RELATIVE_UNITS:
        s = f"{100 * v:+.2g} %" if signed else f"{100 * v:.2g} %"
        return s if u == "relative" else f"{s} {u}"
    return (f"{v:+.2g}" if signed else f"{v:.2g}") + f" {u}"


def table(rows):
    lines = ["| test | quantity | reference | measured | tolerance | within |", "|---|---|---|---|---|---|"]
    last = None
    for test, failed, quantity, reference, measured, tolerance, unit in rows:
        bound = unit.startswith("bound:")
        within = measured < tolerance if bound else abs(measured) <= tolerance
        label = f"`{test}`" + (" (known_failing)" if "KnownFailing" in test else "")
        lines.append(f"| {label if test != last else ''} | {quantity} | {reference} | "
                     f"{show(measured, unit, not bound)} | {'< ' if bound else '+- '}{show(tolerance, unit, False)} | "
                     f"{'yes' if within else '**no**'} |")
        last = test
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build", help="the build folder (its tests/ binaries and tethersim)")
    ap.add_argument("--write", default=os.path.join(ROOT, "docs", "validation.md"), help="the page to write")
    ap.add_argument("--print", action="store_true", help="print the tables instead of writing the page")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    build = os.path.abspath(args.build)
    with tempfile.TemporaryDirectory() as d:
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as ex:
            xmls = dict(ex.map(lambda g: run_group(build, g[0], g[1], d), GROUPS))
        parts = [stamp(os.path.join(build, "tethersim")) + " Regenerate with `python3 scripts/validation_report.py`."]
        missing = []
        for binary, _, title, what in GROUPS:
            rows, silent = records(xmls[binary])
            if not rows:
                missing.append(binary)
            part = f"### {title}\n\n`tests/{binary}.cpp`: {what}.\n\n{table(rows)}"
            if silent:
                part += ("\n\nStopped before a comparison: " +
                         "; ".join(f"`{t}`" + (" (known_failing)" if "KnownFailing" in t else "") + f": {m}"
                                   for t, m in silent) + ".")
            parts.append(part)
    body = "\n\n".join(parts) + "\n"
    if args.print:
        print(body)
    else:
        write_section(args.write, "validation", body, "scripts/validation_report.py")
        print(f"wrote {os.path.relpath(args.write)}")
    if missing:
        sys.exit("no comparisons recorded by: " + ", ".join(missing))


if __name__ == "__main__":
    main()
