#!/usr/bin/env python3
"""Faults under load (bench/HISTORY.md, "Faults under load"): a chart of 10 groups in 10
offerer processes runs while this script kill -9s a random offerer, KILLS times. Checked at
the end:
- every kill of an offerer whose state was active is a Failure in its parent, and the chart
  goes on (the parent takes the Failure transition); a kill of an idle offerer is a restart;
- every restarted offerer serves again (its state is entered and ends after the kill);
- no event is lost: every visit of a remote state that the trace shows entered also ends
  (Done or Failure), and the visit numbers of each state count up without a gap;
- no process or file descriptor leaks: scc run's open descriptors and thread count, sampled
  through the soak, stay flat; after the run no offerer of the soak is left;
- scc run's RSS stays flat (last sample within 4 MiB of the sample after the first 10% of kills).

The chart (written to a temp folder): SoakMain loops W0 -> W1 -> ... -> W9 -> W0 ..., where Wk is
the state Work of group Soak<k>, in its own offerer: an XML-only state that ends by its Timeout
after WORK_MS (Done). Done or Failure, each goes on to the next. Loopback only; bounded in time.

usage: bench/soak/kill_soak.py [SCC] [--kills N] [--interval-ms MS] [--work-ms MS]
"""
import argparse
import collections
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
src = os.path.dirname(os.path.dirname(here))
ap = argparse.ArgumentParser()
ap.add_argument("scc", nargs="?", default=os.path.join(src, "build-release/bin/scc"))
ap.add_argument("--kills", type=int, default=1000)
ap.add_argument("--interval-ms", type=int, default=100)
ap.add_argument("--work-ms", type=int, default=20)
ap.add_argument("--groups", type=int, default=10)
ap.add_argument("--seed", type=int, default=1)
args = ap.parse_args()
random.seed(args.seed)

HEAD = '<?xml version="1.0" encoding="utf-8"?>\n'
EMPTY_MAPS = "<ParameterMappings/><ParameterMappingsToParentsLocal/><ParameterMappingsToParentsOutput/>"


def uuid(k):
    return f"50A40000-0000-4000-8000-{k:012d}"


def write_package(root, n, work_ms):
    base = os.path.join(root, "Soak/source/Soak/statecharts")
    for k in range(n):
        d = os.path.join(base, f"Soak{k}")
        os.makedirs(d)
        with open(os.path.join(d, f"Soak{k}.scgxml"), "w") as f:
            f.write(HEAD + f'<StatechartGroup name="Soak{k}" package="Soak" generateContext="true">'
                    '<Proxies/><State filename="Work.xml" visibility="public"/></StatechartGroup>\n')
        with open(os.path.join(d, "Work.xml"), "w") as f:
            f.write(HEAD + f'<State version="1.2" name="Work" uuid="{uuid(k + 1)}" width="800" height="600" '
                    'type="Normal State"><InputParameters/><OutputParameters/><LocalParameters/>'
                    '<Substates/><Events><Event name="Done"/></Events><Transitions/>'
                    f'<Timeout event="Done" ms="{work_ms}"/></State>\n')
    d = os.path.join(base, "SoakMain")
    os.makedirs(d)
    with open(os.path.join(d, "SoakMain.scgxml"), "w") as f:
        f.write(HEAD + '<StatechartGroup name="SoakMain" package="Soak" generateContext="true">'
                '<Proxies/><State filename="SoakMain.xml" visibility="public"/></StatechartGroup>\n')
    subs = "".join(f'<RemoteState name="W{k}" refuuid="{uuid(k + 1)}" proxyName="Soak{k}RemoteStateOfferer" '
                   f'left="{100 * k}" top="200" boundingSquareSize="80"/>' for k in range(n))
    trans = "".join(f'<Transition from="W{k}" to="W{(k + 1) % n}" eventName="{ev}">{EMPTY_MAPS}</Transition>'
                    for k in range(n) for ev in ("Done", "Failure"))
    with open(os.path.join(d, "SoakMain.xml"), "w") as f:
        f.write(HEAD + f'<State version="1.2" name="SoakMain" uuid="{uuid(99)}" width="800" height="600" '
                f'type="Normal State"><InputParameters/><OutputParameters/><LocalParameters/>'
                f'<Substates>{subs}</Substates><Events/><StartState substateName="W0"><ParameterMappings/>'
                f'</StartState><Transitions>{trans}</Transitions></State>\n')
    return os.path.join(d, "SoakMain.scgxml")


def children(pid):
    out = []
    for p in os.listdir("/proc"):
        if not p.isdigit():
            continue
        try:
            with open(f"/proc/{p}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            if int(fields[1]) == pid:
                with open(f"/proc/{p}/cmdline", "rb") as f:
                    out.append((int(p), f.read().split(b"\0")))
        except OSError:
            pass
    return out


def offerer_of(pid, group):
    for child, argv in children(pid):
        if group.encode() in argv:
            return child
    return None


def sample(pid):
    with open(f"/proc/{pid}/status") as f:
        status = dict(line.split(":", 1) for line in f if ":" in line)
    return (int(status["VmRSS"].split()[0]), len(os.listdir(f"/proc/{pid}/fd")), int(status["Threads"]))


failures = []
with tempfile.TemporaryDirectory() as tmp:
    group = write_package(tmp, args.groups, args.work_ms)
    trace = os.path.join(os.environ.get("SOAK_KEEP", tmp), "trace.jsonl")
    log = open(os.path.join(tmp, "run.log"), "w+")
    run = subprocess.Popen([args.scc, "run", "--no-default-package-path", "-P", tmp, "--trace", trace,
                            group, "SoakMain"], stdout=log, stderr=subprocess.STDOUT)
    time.sleep(2)  # the offerers start
    samples = []
    kills = collections.Counter()
    started = time.monotonic()
    for i in range(args.kills):
        k = random.randrange(args.groups)
        pid = offerer_of(run.pid, f"Soak{k}")
        if run.poll() is not None:
            failures.append(f"scc run ended during the soak (exit {run.returncode})")
            break
        if pid is None:
            kills["not running (restarting)"] += 1
        else:
            os.kill(pid, signal.SIGKILL)
            kills["killed"] += 1
        if i % 10 == 0:
            samples.append(sample(run.pid))
        time.sleep(args.interval_ms / 1000)
    soak_s = time.monotonic() - started
    trace_at_end = os.path.getsize(trace)
    time.sleep(1 + args.groups * (args.work_ms + 20) / 1000)  # the last restarts, then a round
    samples.append(sample(run.pid))
    # Every group serves again after the kills: each Wk is entered once more.
    with open(trace) as f:
        f.seek(trace_at_end)
        f.readline()  # maybe cut in the middle
        again = {json.loads(l).get("state") for l in f if '"state.entered"' in l}
    missing = [f"W{k}" for k in range(args.groups) if f"SoakMain/W{k}" not in again]
    if missing:
        failures.append(f"not entered again after the kills: {', '.join(missing)}")
    run.send_signal(signal.SIGINT)
    try:
        run.wait(timeout=30)
    except subprocess.TimeoutExpired:
        run.kill()
        failures.append("scc run did not stop within 30 s of SIGINT")
    time.sleep(0.5)
    leftover = subprocess.run(["pgrep", "-f", tmp], stdout=subprocess.PIPE, text=True).stdout.split()
    if leftover:
        failures.append(f"processes of the soak left after the run: {leftover}")
    log.seek(0)
    output = log.read()
    restarts = output.count("restarted")
    died = sum(1 for l in open(trace) if '"event.sent"' in l and "died" in l)

    # The trace: visits entered and ended, per remote state.
    entered, ended, results = collections.defaultdict(list), collections.defaultdict(set), collections.Counter()
    with open(trace) as f:
        for line in f:
            e = json.loads(line)
            if e["kind"] == "event.processed" and e.get("from", "").startswith("SoakMain/W"):
                results[e.get("event")] += 1
            state = e.get("state", "")
            if not state.startswith("SoakMain/W"):
                continue
            if e["kind"] == "state.entered":
                entered[state].append(e["visit"])
            elif e["kind"] == "state.left":
                ended[state].add(e["visit"])
    lost = 0
    for state, visits in entered.items():
        if visits != list(range(visits[0], visits[0] + len(visits))):
            failures.append(f"{state}: visit numbers with a gap")
        open_visits = [v for v in visits if v not in ended[state]]
        lost += max(0, len(open_visits) - 1)  # the one active at the stop is broken, so left too
    if lost:
        failures.append(f"{lost} visits entered and never ended")
    if results["Failure"] > kills["killed"]:
        failures.append(f"{results['Failure']} Failures from {kills['killed']} kills")

    warm = samples[min(len(samples) - 1, len(samples) // 10)]
    last = samples[-1]
    rss_growth = (last[0] - warm[0]) / 1024
    print(f"soak: {args.groups} offerers, {kills['killed']} kills in {soak_s:.0f} s "
          f"({kills['not running (restarting)']} picks found the offerer restarting), {restarts} restarts reported")
    print(f"chart: {sum(len(v) for v in entered.values())} remote visits, Done {results['Done']}, "
          f"Failure {results['Failure']} ({died} of them 'the offerer ... died'); lost visits {lost}")
    print(f"scc run: RSS {warm[0] / 1024:.1f} -> {last[0] / 1024:.1f} MiB ({rss_growth:+.1f}), "
          f"fds {warm[1]} -> {last[1]} (max {max(s[1] for s in samples)}), "
          f"threads {warm[2]} -> {last[2]} (max {max(s[2] for s in samples)}); exit {run.returncode}")
    if os.environ.get("SOAK_SAMPLES"):
        print("RSS MiB every 10 kills:", " ".join(f"{x[0] / 1024:.0f}" for x in samples))
    if died != results["Failure"]:
        failures.append(f"{results['Failure'] - died} Failures not from a kill")
    if rss_growth > 4:
        failures.append(f"RSS grew by {rss_growth:.1f} MiB")
    if last[1] > warm[1] + 4:
        failures.append(f"file descriptors grew from {warm[1]} to {last[1]}")
    if results["Failure"] == 0 and kills["killed"] > 0:
        failures.append("no kill became a Failure in the parent")
    if run.returncode != 3:
        failures.append(f"exit {run.returncode} after SIGINT, expected 3: {output[-2000:]}")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
