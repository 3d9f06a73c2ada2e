#!/usr/bin/env python3
"""SIGINT, SIGTERM, SIGHUP and SIGQUIT end `scc run` at once in the phases around the chart's own
run: while a FIFO given as --trace waits for a reader, while the offerers start (an
SCC_OFFERER wrapper that never registers, and does not exec), and while a FIFO given as --result
waits for a reader. Each ends with exit 3 and a message naming the phase, within 100 ms of the
signal (checked at 1 s, so that a loaded machine does not fail it), and leaves no process of the
wrapper behind. Before, every one of them was ignored (the run hung, or waited 20 s).

usage: pre-chart-signals.py SCC EXAMPLES_DIR
"""
import os
import signal
import stat
import subprocess
import sys
import tempfile
import time

scc, examples = sys.argv[1], sys.argv[2]
group = os.path.join(examples, "CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml")
failures = []
MARK = "314159.26"  # a sleep no other process runs: what the wrapper leaves if not killed


def leftovers():
    out = subprocess.run(["pgrep", "-f", f"sleep {MARK}"], stdout=subprocess.PIPE, text=True).stdout
    return [int(p) for p in out.split()]


def case(name, argv, env, ready, sig, expect):
    """Starts scc run, waits until `ready(output so far)` holds, sends `sig`, checks the end."""
    with tempfile.TemporaryFile(mode="w+") as log:
        proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, env=env, text=True)
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and proc.poll() is None:
            log.seek(0)
            if ready(log.read()):
                break
            time.sleep(0.05)
        time.sleep(0.3)  # well into the phase
        if proc.poll() is not None:
            log.seek(0)
            failures.append(f"{name}: scc run ended before the signal: {log.read()!r}")
            return
        sent = time.monotonic()
        proc.send_signal(sig)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            failures.append(f"{name}: {sig.name} did not end the run within 10 s")
            return
        took = time.monotonic() - sent
        log.seek(0)
        out = log.read()
    print(f"{name}: {sig.name}: exit {proc.returncode} after {took * 1000:.0f} ms")
    if proc.returncode != 3:
        failures.append(f"{name}: exit {proc.returncode}, expected 3: {out!r}")
    if expect not in out:
        failures.append(f"{name}: output lacks {expect!r}: {out!r}")
    if took > 1:
        failures.append(f"{name}: the run took {took:.2f} s to end after {sig.name}")


with tempfile.TemporaryDirectory() as tmp:
    env = dict(os.environ, NO_COLOR="1")

    trace = os.path.join(tmp, "trace.fifo")
    os.mkfifo(trace)
    case("trace FIFO", [scc, "run", "--single-process", "--trace", trace, group, "CountTo", "-i", "max=3"],
         env, lambda out: True, signal.SIGINT,
         f"scc run: stopped by SIGINT while opening the trace '{trace}'; no state ran")

    result = os.path.join(tmp, "result.fifo")
    os.mkfifo(result)
    case("result FIFO", [scc, "run", "--single-process", "--result", result, group, "CountTo", "-i", "max=3"],
         env, lambda out: "output count = 3" in out, signal.SIGTERM,
         f"scc run: stopped by SIGTERM while writing the result to '{result}'")

    wrapper = os.path.join(tmp, "offerer-that-never-registers.sh")
    with open(wrapper, "w") as f:
        f.write(f"#!/bin/sh\necho wrapper started\nsleep {MARK}\n")
    os.chmod(wrapper, stat.S_IRWXU)
    for sig in (signal.SIGHUP, signal.SIGQUIT):
        case(f"offerers starting", [scc, "run", group, "CountTo", "-i", "max=3"],
             dict(env, SCC_OFFERER=wrapper), lambda out: "wrapper started" in out, sig,
             f"scc run: stopped by {sig.name} while starting the offerers of SccUtility; no state ran")
        time.sleep(0.2)
        left = leftovers()
        if left:
            failures.append(f"offerers starting, {sig.name}: the wrapper's sleep is still there: {left}")
            for pid in left:
                os.kill(pid, signal.SIGKILL)

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
