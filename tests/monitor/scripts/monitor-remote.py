#!/usr/bin/env python3
"""scc run --monitor follows a remote state into its offerer: Visit's substate Away is
MonitorGroup::Steps, which runs in MonitorGroup's offerer (another process); the page's chart
has Away's substates, and the server-sent events name them active as the offerer runs them
(First, Second, Third), under the caller's path Visit/Away.

usage: monitor-remote.py SCC PACKAGEDIR CALLERGROUPFILE
"""
import json
import os
import subprocess
import sys
import urllib.request

from monitorcheck import check, finish, snapshots, stop, url_of

scc, packages, group = sys.argv[1:4]
def offerers_of(pid):
    """The scc-offerer processes among `pid`'s children."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                parent = int(f.read().rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                cmd = f.read().split(b"\0")[0].decode(errors="replace")
        except (OSError, ValueError, IndexError):
            continue
        if parent == pid and cmd.endswith("scc-offerer"):
            found.append(int(entry))
    return found


run = subprocess.Popen([scc, "run", "-P", packages, group, "Visit", "--monitor", "0", "--monitor-wait"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
try:
    base, _ = url_of(run)
    check(base is not None, "scc run --monitor 0 prints the page's URL")
    if base is None:
        sys.exit(1)
    with urllib.request.urlopen(base + "chart", timeout=5) as r:
        chart = json.loads(r.read().decode())
    away = next((s for s in chart["root"]["substates"] if s["name"] == "Away"), None)
    check(away is not None and away["kind"] == "remote" and away["state"] is not None
          and {s["name"] for s in away["state"]["substates"]} == {"First", "Second", "Third", "Done"},
          "the chart has the remote state with the substates of its target")
    leaves = []
    finished = None
    offerers = []
    for snap in snapshots(base, 20):
        inside = [p for p in snap["active"] if p.startswith("Visit/Away/")]
        if inside and (not leaves or leaves[-1] != inside):
            leaves.append(inside)
            offerers = offerers or offerers_of(run.pid)
        finished = snap.get("finished")
    check(offerers != [], f"Away runs in an offerer, another process (scc-offerer pids {offerers})")
    check(leaves[:3] == [["Visit/Away/First"], ["Visit/Away/Second"], ["Visit/Away/Third"]],
          "the remote visit's active state follows its run in the offerer: " + json.dumps(leaves))
    check(finished is not None and finished.get("endState") == "Back",
          "the run ends in Back: " + json.dumps(finished))
    out, err = run.communicate(timeout=20)
    check(run.returncode == 0 and "end state: Back" in out, f"scc run exits 0 (exit {run.returncode})")
finally:
    stop(run)

finish()
