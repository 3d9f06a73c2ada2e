#!/usr/bin/env python3
"""scc run --monitor and scc monitor over HTTP, as a page would read them: the page, the chart
(with the editor's layout), server-sent events whose active states follow the run, the end of
the run, a second page, loopback only, the replay of the run's trace, and on a simulated robot
the installed conditions as Boolean trees whose literals turn from false to true.

usage: monitor-http.py SCC GROUPFILE WORKDIR
"""
import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

from monitorcheck import check, finish, snapshots, stop, url_of

scc, group, work = sys.argv[1:4]
def get(url, timeout=5):
    with urllib.request.urlopen(url, timeout=timeout) as r:
        return r.status, r.headers.get("Content-Type", ""), r.read().decode()


trace = os.path.join(work, "monitor-trace.jsonl")
run = subprocess.Popen([scc, "run", "--single-process", group, "Steps", "--monitor", "0",
                        "--monitor-wait", "--trace", trace],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
try:
    base, seen = url_of(run)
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
    no_handler = True
    headers = {}
    for snap in snapshots(base, 15, headers):
        leaves = [p for p in snap["active"] if p.startswith("Steps/")]
        if leaves and (not actives or actives[-1] != leaves):
            actives.append(leaves)
        records += snap["records"]
        no_handler = no_handler and "conditions" not in snap
        finished = snap.get("finished")
    check(headers.get("Content-Type", "").startswith("text/event-stream"),
          "GET /events is a stream of server-sent events")
    check(actives == [["Steps/First"], ["Steps/Second"], ["Steps/Third"], ["Steps/Done"]]
          or actives == [["Steps/First"], ["Steps/Second"], ["Steps/Third"]],
          "the active state follows the run: " + json.dumps(actives))
    check(finished is not None and finished.get("endState") == "Done"
          and finished.get("event") == "Success", "the stream ends with how the run ended: " + json.dumps(finished))
    taken = [(r["from"], r["to"]) for r in records if r.get("kind") == "transition"]
    check(taken == [("First", "Second"), ("Second", "Third"), ("Third", "Done")],
          "the transitions taken come as records: " + json.dumps(taken))
    check(no_handler, "without a simulated robot the events carry no conditions")
    out, err = run.communicate(timeout=20)
    check(run.returncode == 0 and "end state: Done" in out, "the run ends as without the monitor")
finally:
    stop(run)

# Ten pages at once: each holds a stream, and the page and the chart still answer.
run = subprocess.Popen([scc, "run", "--single-process", group, "Steps", "--monitor", "0"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
try:
    base, seen = url_of(run)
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
    stop(run)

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
    stop(replay)



def conditions_run():
    """Pushed (ConditionsGroup) on the YouBot's table with the cube pushed sideways at 3 s of
    simulated time: Watch's condition 'cube.y smaller($sideways) && !cube.z smaller(100)' is
    false, then true and fired, and gone once Watch is left (shown as removed, true, a while)."""
    conditions_group = os.path.join(os.path.dirname(os.path.dirname(group)), "ConditionsGroup",
                                    "ConditionsGroup.scgxml")
    # ctest says which scene, or "none" in a build without the simulation.
    scene = os.environ.get("SCC_MONITOR_SCENE") or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "data", "cube-push.scene.json")
    if scene == "none":
        print("skip: the conditions on a simulated robot (built without the simulation)")
        return
    run = subprocess.Popen([scc, "run", "--scene", scene, "--sim-speed", "1", conditions_group,
                            "Pushed", "--monitor", "0", "--monitor-wait"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        base, seen = url_of(run)
        check(base is not None, "scc run --scene --monitor prints the page's URL: " + "".join(seen))
        if base is None:
            return
        messages = 0
        sent = []  # (the leaf states active, the conditions) of each event that has them
        finished = None
        for snap in snapshots(base, 30):
            messages += 1
            leaves = [p for p in snap["active"] if p.startswith("Pushed/")]
            if "conditions" in snap:
                sent.append((leaves, snap["conditions"]))
            finished = snap.get("finished")
        out, _ = run.communicate(timeout=20)
        check(run.returncode == 0 and "end state: Done" in out and finished is not None,
              "Pushed ends in Done (the condition fired Moved): " + " / ".join(out.splitlines()[:2]))

        def watch(c):
            return [x for x in c["installed"] if x["state"] == "Pushed/Watch"]

        def literals(term):
            if term["op"] == "literal":
                return [term]
            return [x for child in term["children"] for x in literals(child)]

        first = next((c for leaves, c in sent if watch(c)), None)
        check(first is not None, "while Watch is active its condition is installed: " +
              json.dumps(sent[:3])[:600])
        if first is None:
            return
        c = watch(first)[0]
        term = c["term"]
        check(c["value"] is False and c["fired"] == 0 and term["op"] == "and"
              and term["value"] is False and [n["op"] for n in term["children"]] == ["literal", "not"],
              "the term is an And of a literal and a Not, false, not fired: " + json.dumps(c)[:500])
        y, z = literals(term)
        check(y["datafield"] == "ObjectMemoryObserver.cube.y" and y["check"] == "smaller"
              and y["args"] == ["$sideways = -15.0"] and y["value"] is False,
              "the literal on cube.y (with $sideways as installed) is false at first: " + json.dumps(y))
        check(z["value"] is False and term["children"][1]["value"] is True,
              "cube.z smaller(100) is false, its Not true: " + json.dumps(term["children"][1]))
        after = [(leaves, c) for leaves, c in sent if "Pushed/After" in leaves]
        check(after and all(not c["installed"] for _, c in after),
              "once Watch is left (After active), no condition is installed: " + json.dumps(after)[:400])
        fired = [x for _, c in sent for x in c["removed"] if x["id"] == watch(first)[0]["id"]]
        check(bool(fired) and fired[0]["value"] is True and fired[0]["fired"] == 1
              and fired[0]["firedAfter"] > 0.3 and literals(fired[0]["term"])[0]["value"] is True,
              "the condition left with Watch is shown as it was last: the cube.y literal true, "
              "fired once, a while after its install: " + json.dumps(fired[:1])[:500])
        check(all(a[1] != b[1] for a, b in zip(sent, sent[1:])) and len(sent) < messages / 2,
              f"the conditions are sent only when they changed ({len(sent)} of {messages} events)")
    finally:
        stop(run)


conditions_run()

bad = subprocess.run([scc, "monitor", group, group], capture_output=True, text=True)
check(bad.returncode == 2 and "not a record of a scc run trace" in bad.stderr,
      "a file that is not a trace is refused at its line: " + bad.stderr.strip())
bad = subprocess.run([scc, "run", "--single-process", group, "Steps", "--monitor", "host:x"],
                     capture_output=True, text=True)
check(bad.returncode == 2 and "[HOST:]PORT" in bad.stderr, "a bad --monitor address: " + bad.stderr.strip())

bad = subprocess.run([scc, "run", "--single-process", group, "Steps", "--monitor-wait"],
                     capture_output=True, text=True)
check(bad.returncode == 2 and "--monitor" in bad.stderr, "--monitor-wait needs --monitor: " + bad.stderr.strip())

finish()
