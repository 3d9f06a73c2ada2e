#!/usr/bin/env python3
"""Prints a JUnit report of scc test as lines a golden test can compare: each suite with its
counts, each case with what it holds (times and output left out, they differ from run to run),
and checks what an XSD cannot: that the counts of <testsuites> and of each <testsuite> are those
of the cases in it, and that every time is the sum of its parts (within rounding).

usage: junit-summary.py REPORT.xml
"""
import sys
import xml.etree.ElementTree as ET

root = ET.parse(sys.argv[1]).getroot()
bad = []


def counts(cases):
    c = {"tests": 0, "failures": 0, "errors": 0, "skipped": 0}
    for case in cases:
        c["tests"] += 1
        for kind, key in (("failure", "failures"), ("error", "errors"), ("skipped", "skipped")):
            if case.find(kind) is not None:
                c[key] += 1
    return c


def check(element, cases, what):
    for key, value in counts(cases).items():
        if int(element.get(key, "0")) != value:
            bad.append(f"{what}: {key}={element.get(key)}, but its cases say {value}")


all_cases = []
for suite in root.findall("testsuite"):
    cases = suite.findall("testcase")
    all_cases += cases
    check(suite, cases, f"suite {suite.get('name')}")
    total = sum(float(c.get("time")) for c in cases)
    if abs(total - float(suite.get("time"))) > 0.0005 * (len(cases) + 1):
        bad.append(f"suite {suite.get('name')}: time {suite.get('time')}, its cases {total:.3f}")
    print(f"suite {suite.get('name')}: tests={suite.get('tests')} failures={suite.get('failures')} "
          f"errors={suite.get('errors')} skipped={suite.get('skipped')}")
    for case in cases:
        line = f"  {case.get('classname')}.{case.get('name')} (line {case.get('line')})"
        for kind in ("failure", "error", "skipped"):
            e = case.find(kind)
            if e is not None:
                line += f": {kind}"
                if e.get("type"):
                    line += f" [{e.get('type')}]"
                line += f" {e.get('message')}"
                events = (e.text or "").count('"kind":')
                if events:
                    line += f" (+{events} trace events)"
        out = [k for k in ("system-out", "system-err") if case.find(k) is not None]
        if out:
            line += " with " + " and ".join(out)
        print(line)
check(root, all_cases, "testsuites")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
