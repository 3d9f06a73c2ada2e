#!/usr/bin/env python3
"""scc run --monitor and scc monitor over HTTP, as a page would read them: the page, the chart
(with the editor's layout), server-sent events whose active states follow the run, the end of
the run, a second page, loopback only, and the replay of the run's trace.

usage: monitor-http.py SCC GROUPFILE WORKDIR
"""
import json
import os
import re
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

scc, group, work = sys.argv[1:4]
failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def url_of(proc, pattern):
    """The URL the process prints on stderr, read line by line (at most 20 s)."""
    deadline = time.time() + 20
    lines = []
    while time.time() < deadline:
        line = proc.stderr.readline()
        if not line:
            break
        lines.append(line)
        m = re.search(pattern, line)
        if m:
            return m.group(1), lines
    return None, lines


def get(url, timeout=5):
    with urllib.request.urlopen(url, timeout=timeout) as r:
        return r.status, r.headers.get("Content-Type", ""), r.read().decode()


trace = os.path.join(work, "monitor-trace.jsonl")
run = subprocess.Popen([scc, "run", "--single-process", group, "Steps", "--monitor", "0",
                        "--monitor-wait", "--trace", trace],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
try:
    base, seen = url_of(run, r"monitor at (http://127\.0\.0\.1:\d+/)")
    check(base is not None, "scc run --monitor 0 prints the page's URL on 127.0.0.1: " + "".join(seen))
    if base is None:
        sys.exit(1)
    port = int(base.rsplit(":", 1)[1].strip("/"))
    status, ctype, page = get(base)
    check(status == 200 and "text/html" in ctype and "EventSource" in page,
          "GET / is the page, from the binary")
    check("http://" not in page.replace("http://www.w3.org/2000/svg", ""),
          "the page loads nothing from the network")
    status, ctype, chart = get(base + "chart")
    chart = json.loads(chart)
    root = chart["root"]
    check(chart["mode"] == "live" and root["path"] == "Steps", "GET /chart names the run's state")
    subs = {s["name"]: s for s in root["substates"]}
    check(set(subs) == {"First", "Second", "Third", "Done"} and subs["Second"]["left"] == 230,
          "the chart has the substates with the editor's layout")
    check([t["event"] for t in root["transitions"]] == ["Next"] * 3 and root["start"] == "First",
          "the chart has the transitions and the start state")
    # Another machine's address is not served: only loopback is bound.
    try:
        addr = socket.gethostbyname(socket.gethostname())
    except OSError:
        addr = "127.0.0.1"
    if not addr.startswith("127."):
        s = socket.socket()
        s.settimeout(2)
        check(s.connect_ex((addr, port)) != 0, "the monitor does not listen on " + addr)
        s.close()
    # A name that is not this server's (DNS rebinding) is refused; a second run cannot take
    # the port (cpp-httplib's SO_REUSEPORT would let it share it).
    req = urllib.request.Request(base + "chart", headers={"Host": f"evil.example:{port}"})
    try:
        urllib.request.urlopen(req, timeout=5)
        check(False, "a request for another host name is refused")
    except urllib.error.HTTPError as e:
        check(e.code == 403, "a request for another host name is refused (403)")
    second = subprocess.run([scc, "run", "--single-process", group, "Steps", "--monitor", str(port)],
                            capture_output=True, text=True, timeout=30)
    check(second.returncode == 2 and "cannot listen" in second.stderr,
          "a second run on the same port is a usage error: " + second.stderr.strip())
    # The events: the chart starts when a page reads them (--monitor-wait).
    actives = []
    finished = None
    records = []
    with urllib.request.urlopen(base + "events", timeout=15) as stream:
        check(stream.headers.get("Content-Type", "").startswith("text/event-stream"),
              "GET /events is a stream of server-sent events")
        start = time.time()
        for raw in stream:
            line = raw.decode().strip()
            if not line.startswith("data: "):
                continue
            snap = json.loads(line[6:])
            leaves = [p for p in snap["active"] if p.startswith("Steps/")]
            if leaves and (not actives or actives[-1] != leaves):
                actives.append(leaves)
            records += snap["records"]
            if "finished" in snap:
                finished = snap["finished"]
                break
            if time.time() - start > 15:
                break
    check(actives == [["Steps/First"], ["Steps/Second"], ["Steps/Third"], ["Steps/Done"]]
          or actives == [["Steps/First"], ["Steps/Second"], ["Steps/Third"]],
          "the active state follows the run: " + json.dumps(actives))
    check(finished is not None and finished.get("endState") == "Done"
          and finished.get("event") == "Success", "the stream ends with how the run ended: " + json.dumps(finished))
    taken = [(r["from"], r["to"]) for r in records if r.get("kind") == "transition"]
    check(taken == [("First", "Second"), ("Second", "Third"), ("Third", "Done")],
          "the transitions taken come as records: " + json.dumps(taken))
    out, err = run.communicate(timeout=20)
    check(run.returncode == 0 and "end state: Done" in out, "the run ends as without the monitor")
finally:
    if run.poll() is None:
        run.kill()
        run.wait()

# Ten pages at once: each holds a stream, and the page and the chart still answer.
run = subprocess.Popen([scc, "run", "--single-process", group, "Steps", "--monitor", "0"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
try:
    base, seen = url_of(run, r"monitor at (http://127\.0\.0\.1:\d+/)")
    streams = [urllib.request.urlopen(base + "events", timeout=10) for _ in range(10)]
    for st in streams:
        st.readline()  # each has its first event
    start = time.time()
    status, _, _ = get(base + "chart", timeout=3)
    check(status == 200 and time.time() - start < 1, "with ten pages open, GET /chart answers at once")
    for st in streams:
        st.close()
    run.communicate(timeout=20)
    check(run.returncode == 0, "the run with ten pages ends as without them")
finally:
    if run.poll() is None:
        run.kill()
        run.wait()

# The replay of that run's trace.
replay = subprocess.Popen([scc, "monitor", trace, group, "--listen", "127.0.0.1:0"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
try:
    base, seen = url_of(replay, r"at (http://127\.0\.0\.1:\d+/)")
    check(base is not None, "scc monitor prints the page's URL: " + "".join(seen))
    if base:
        _, _, chart = get(base + "chart")
        check(json.loads(chart)["mode"] == "replay", "the replay's chart says replay")
        _, ctype, text = get(base + "trace")
        with open(trace) as f:
            check(text == f.read(), "GET /trace is the trace as scc run wrote it")
    replay.send_signal(signal.SIGINT)
    replay.wait(timeout=10)
    check(replay.returncode == 0, "SIGINT ends scc monitor with 0")
finally:
    if replay.poll() is None:
        replay.kill()
        replay.wait()

bad = subprocess.run([scc, "monitor", group, group], capture_output=True, text=True)
check(bad.returncode == 2 and "not a record of a scc run trace" in bad.stderr,
      "a file that is not a trace is refused at its line: " + bad.stderr.strip())
bad = subprocess.run([scc, "run", "--single-process", group, "Steps", "--monitor", "host:x"],
                     capture_output=True, text=True)
check(bad.returncode == 2 and "[HOST:]PORT" in bad.stderr, "a bad --monitor address: " + bad.stderr.strip())

bad = subprocess.run([scc, "run", "--single-process", group, "Steps", "--monitor-wait"],
                     capture_output=True, text=True)
check(bad.returncode == 2 and "--monitor" in bad.stderr, "--monitor-wait needs --monitor: " + bad.stderr.strip())

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
