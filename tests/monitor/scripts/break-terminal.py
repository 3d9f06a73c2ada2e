#!/usr/bin/env python3
"""scc run --break through a terminal (a pty), as a person would use it: the run pauses before
the state, says so with its inputs, steps to the next state on "s", goes on on Enter; the time it
was paused does not count against --timeout-ms nor a state's own timeout; SIGINT while paused stops the run at once (exit
3); with a simulated robot the simulation stands still while paused.

usage: break-terminal.py SCC GROUPFILE ROBOT.urdf
"""
import json
import os
import pty
import select
import signal
import subprocess
import sys
import time

from monitorcheck import check, finish

scc, group, robot = sys.argv[1:4]
class Terminal:
    def __init__(self, args):
        self.master, slave = pty.openpty()
        self.proc = subprocess.Popen(args, stdin=slave, stdout=slave, stderr=slave, close_fds=True)
        os.close(slave)
        self.seen = ""

    def wait_for(self, text, timeout=10):
        deadline = time.time() + timeout
        while text not in self.seen and time.time() < deadline:
            ready, _, _ = select.select([self.master], [], [], 0.1)
            if ready:
                try:
                    self.seen += os.read(self.master, 4096).decode(errors="replace")
                except OSError:
                    break
        return text in self.seen

    def type(self, text):
        os.write(self.master, text.encode())

    def end(self, timeout=15):
        try:
            self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.wait_for("\0", 0.3)  # what is left to read
        os.close(self.master)
        return self.proc.returncode


# Steps: First, Second, Third each wait 1.2 s (3.6 s in all); paused 2 s before Second and for
# the step to Third, with --timeout-ms 4500: it ends in Done all the same.
t = Terminal([scc, "run", "--single-process", group, "Steps", "--break", "Second", "--timeout-ms", "4500"])
start = time.time()
check(t.wait_for("paused before entering Steps/Second"), "the run pauses before Second: " + t.seen[-300:])
check(0.9 < time.time() - start < 4, "after First's 1.2 s")
time.sleep(2)
t.type("s\n")
check(t.wait_for("paused before entering Steps/Third"), "s steps to the next state, Third")
time.sleep(1)
t.type("\n")
code = t.end()
check(code == 0 and "end state: Done" in t.seen, f"Enter goes on and the run ends in Done, exit {code}")
total = time.time() - start
check(total > 6, f"the pauses took their time ({total:.1f} s), beyond --timeout-ms 4500")

# Patience's own 2 s timeout runs while Inner (1.2 s) and Later (1.2 s) do, and fires in Later.
# Paused 2 s before Later, the statechart clock stands still: the timeout still has 0.8 s to go
# when the run goes on (on wall time it would have fired during the pause).
def patience_paused(how, options):
    """Runs Patience paused 2 s before Later; checks its timeout fires 0.5-1.6 s after the resume."""
    t = Terminal([scc, "run"] + options + [group, "Patience", "--break", "Later"])
    check(t.wait_for("paused before entering Patience/Later"), f"{how}: the run pauses before Later: " + t.seen[-300:])
    time.sleep(2)
    t.type("\n")
    resumed = time.time()
    code = t.end()
    after = time.time() - resumed
    check(code == 0 and "event: TooLate" in t.seen, f"{how}: Patience ends by its timeout, exit {code}")
    check(0.5 < after < 1.6, f"{how}: its timeout fired {after:.2f} s after the run went on (0.8 s of its 2 s were left)")


patience_paused("wall time", ["--single-process"])

t = Terminal([scc, "run", "--single-process", group, "Steps", "--break", "Steps/First"])
check(t.wait_for("paused before entering Steps/First"), "a path names the state too")
t.proc.send_signal(signal.SIGINT)
stopped = time.time()
code = t.end()
check(code == 3 and time.time() - stopped < 2, f"SIGINT while paused stops the run at once (exit {code})")

# On a simulated robot the statechart clock is the simulation's: a pause stops the simulation,
# so Patience's timeout still fires 0.8 s after the run goes on, and the simulated time at the
# end is the 2 s of the timeout, not the wall time with the pause.
result = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"break-sim-{os.getpid()}.json")
if robot == "none":
    print("note: built without the simulation: the simulated run is left out")
else:
    start = time.time()
    patience_paused("a simulated robot", ["--robot", robot, "--sim-speed", "1", "--result", result])
    try:
        with open(result) as f:
            sim_time = json.load(f)["sim"]["time"]
        os.unlink(result)
    except (OSError, KeyError, ValueError) as e:
        sim_time = None
        check(False, f"the result names the simulated time: {e}")
    wall = time.time() - start
    if sim_time is not None:
        check(1.9 < sim_time < 2.5 and wall > 3.5,
              f"simulated time at the end {sim_time:.3f} s (the 2 s timeout), wall {wall:.1f} s with the pause")

finish()
