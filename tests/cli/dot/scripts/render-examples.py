#!/usr/bin/env python3
"""scc dot's output is valid DOT that Graphviz draws without a warning: every state of every
group under examples/ (and of the test fixtures of tests/cli/dot/data) in both layouts and with
--params, each rendered by the program its first line names (dot -Tsvg or neato -n -Tsvg). Then
--svg itself: the file is an SVG that names the states drawn. A group with validation errors
(examples/broken) must be refused (exit 1). Skipped (exit 77) where Graphviz is not installed.

usage: render-examples.py SCC SOURCE_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

RENDER = re.compile(r"render with: (dot -Tsvg|neato -n -Tsvg)$")


def states_of(group_file):
    """The names of the states a group file lists, read from their state files."""
    names = []
    folder = os.path.dirname(group_file)
    for entry in ET.parse(group_file).getroot().iter("State"):
        path = os.path.join(folder, entry.get("filename"))
        if os.path.isfile(path):
            names.append(ET.parse(path).getroot().get("name"))
    return names


def group_files(root):
    out = []
    for folder, dirs, files in os.walk(root):
        dirs.sort()
        out += [os.path.join(folder, f) for f in sorted(files) if f.endswith(".scgxml")]
    return out


def main(scc, src):
    if shutil.which("dot") is None or shutil.which("neato") is None:
        print("SKIP: Graphviz (dot, neato) is not installed: apt-get install graphviz")
        return 77
    env = dict(os.environ, NO_COLOR="1", SCC_PACKAGE_PATH="")
    failures = []
    rendered = 0
    groups = group_files(os.path.join(src, "examples")) + group_files(
        os.path.join(src, "tests", "cli", "dot", "data"))
    for group in groups:
        rel = os.path.relpath(group, src)
        for state in states_of(group):
            for extra in ([], ["--layout", "graphviz"], ["--params"]):
                # The examples' groups use each other's (Waving uses RobotSkills's).
                cmd = [scc, "dot", "-P", os.path.join(src, "examples"), *extra, group, state]
                run = subprocess.run(cmd, capture_output=True, text=True, env=env)
                if "/broken/" in group:
                    if run.returncode != 1:
                        failures.append(f"{rel} {state}: exit {run.returncode}, expected 1 (errors)")
                    continue
                if run.returncode != 0:
                    failures.append(f"{rel} {state} {' '.join(extra)}: exit {run.returncode}: {run.stderr}")
                    continue
                m = RENDER.search(run.stdout.splitlines()[0])
                if not m:
                    failures.append(f"{rel} {state}: no 'render with:' on the first line")
                    continue
                svg = subprocess.run(m.group(1).split(), input=run.stdout, capture_output=True,
                                     text=True)
                if svg.returncode != 0 or svg.stderr or "<svg" not in svg.stdout:
                    failures.append(f"{rel} {state} {' '.join(extra)}: {m.group(1)} exit "
                                    f"{svg.returncode}: {svg.stderr.strip()}")
                    continue
                rendered += 1

    # --svg: the file itself, in both layouts.
    with tempfile.TemporaryDirectory() as tmp:
        cases = [
            ("examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/"
             "CounterLoopGroup.scgxml", "CountTo", [], ["CountTo", "Count : Counter", "Done", "Continue"]),
            ("examples/BreakHierarchy/source/BreakHierarchy/statecharts/BreakHierarchyGroup/"
             "BreakHierarchyGroup.scgxml", "Mission", ["--layout", "graphviz"],
             ["Mission", "Work : Task", "Doing : Step", "LongWait : Wait"]),
        ]
        for group, state, extra, names in cases:
            out = os.path.join(tmp, state + ".svg")
            run = subprocess.run([scc, "dot", *extra, "--svg", out, os.path.join(src, group), state],
                                 capture_output=True, text=True, env=env)
            if run.returncode != 0 or run.stdout or run.stderr:
                failures.append(f"--svg {state}: exit {run.returncode}, output {run.stdout!r} {run.stderr!r}")
                continue
            with open(out, encoding="utf-8") as f:
                text = f.read()
            if not text.startswith("<?xml") or "<svg" not in text:
                failures.append(f"--svg {state}: {out} is not an SVG: {text[:80]!r}")
            for name in names:
                if f">{name}</text>" not in text:
                    failures.append(f"--svg {state}: the SVG has no text '{name}'")
        left = sorted(os.listdir(tmp))
        if left != ["CountTo.svg", "Mission.svg"]:
            failures.append(f"--svg left these files: {left}")

    for f in failures:
        print("FAIL:", f)
    print(f"{rendered} pictures rendered by Graphviz without a warning")
    return 1 if failures or rendered == 0 else 0


sys.exit(main(os.path.realpath(sys.argv[1]), os.path.realpath(sys.argv[2])))
