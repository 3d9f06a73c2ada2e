#!/usr/bin/env python3
"""The counter loop of examples/CounterLoop as a user runs it (scc run --single-process), long
(bench/HISTORY.md, "A long loop: memory and stopping"): its peak RSS stays flat from 100k to 3M
loops, and --timeout-ms, SIGINT, SIGTERM, SIGHUP and SIGQUIT stop an endless loop at once with
its states broken and exit 3.

usage: long-loop.py SCC EXAMPLES_DIR
"""
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time

scc, examples = sys.argv[1], sys.argv[2]
group = os.path.join(examples, "CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml")
failures = []


def run(loops, *extra):
    return [scc, "run", "--single-process", *extra, group, "CountTo", "-i", f"max={loops}"]


def peak_rss_kb(loops):
    """The largest peak RSS of the runs so far (RUSAGE_CHILDREN keeps the largest child's)."""
    proc = subprocess.run(run(loops), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if proc.returncode != 0 or f"output count = {loops}" not in proc.stdout:
        failures.append(f"the run of {loops} loops failed: {proc.stdout!r}")
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss


small = peak_rss_kb(100_000)
large = peak_rss_kb(3_000_000)
print(f"peak RSS: {small} KB after 100k loops, {large} KB after 3M loops")
if large - small > 4096:
    failures.append(f"RSS grew by {large - small} KB from 100k to 3M loops (at most 4096)")


def stopped(how, expect):
    """Starts an endless loop, stops it by `how`, and checks the exit, the message and the trace."""
    name = how if how == "timeout" else signal.Signals(how).name
    with tempfile.TemporaryDirectory() as tmp:
        trace = os.path.join(tmp, "trace.jsonl")
        extra = ["--trace", trace] + (["--timeout-ms", "300"] if how == "timeout" else [])
        proc = subprocess.Popen(run(2_000_000_000, *extra), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        time.sleep(0.3)
        sent = time.monotonic()
        if how != "timeout":
            proc.send_signal(how)
        try:
            out, _ = proc.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
            failures.append(f"{name}: the run did not stop within 10 s")
            return
        took = time.monotonic() - sent
        print(f"{name}: exit {proc.returncode} {took * 1000:.0f} ms after the stop was due")
        if proc.returncode != 3:
            failures.append(f"{name}: exit {proc.returncode}, expected 3")
        if expect not in out:
            failures.append(f"{name}: output lacks {expect!r}: {out!r}")
        if took > 3:
            failures.append(f"{name}: the stop took {took:.1f} s")
        with open(trace) as f:
            broken = [line for line in f if '"how":"break"' in line and '"kind":"state.left"' in line]
        if not any('"state":"CountTo"' in line for line in broken):
            failures.append(f"{name}: the trace shows no break of CountTo (onBreak did not run)")


stopped("timeout", "the run timed out")
for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
    stopped(sig, "the run was stopped")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
