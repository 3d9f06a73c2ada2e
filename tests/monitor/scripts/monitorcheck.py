"""What the monitor's test scripts share: the checks they print and count, and the URL a
monitor prints on stderr."""
import re
import sys
import time

failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def url_of(proc, pattern=r"monitor at (http://127\.0\.0\.1:\d+/)"):
    """The URL the process prints on stderr, read line by line (at most 20 s), and the lines."""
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


def finish():
    """Says how many checks failed and exits with 1 if any did."""
    print(f"{len(failures)} failed")
    sys.exit(1 if failures else 0)


def snapshots(base, timeout, headers=None):
    """The server-sent events of the monitor at `base`, each as its JSON, up to the one that says
    the run finished (included) or until `timeout` seconds have passed. `headers`, a dict, gets
    the stream's response headers."""
    import json
    import urllib.request

    with urllib.request.urlopen(base + "events", timeout=timeout) as stream:
        if headers is not None:
            headers.update(stream.headers.items())
        start = time.time()
        for raw in stream:
            line = raw.decode().strip()
            if not line.startswith("data: "):
                continue
            snap = json.loads(line[6:])
            yield snap
            if "finished" in snap or time.time() - start > timeout:
                return


def stop(proc):
    """Kills `proc` if it still runs (a check failed before it ended) and reaps it."""
    if proc.poll() is None:
        proc.kill()
        proc.wait()
