#!/usr/bin/env python3
"""object-placed.py OUT X Y Z [PLACE [HAND]]: OUT (the output of an `scc run` in a scene) shows a
run that ended in Success, the simulator logged that HAND (any hand if not given) grasped and
released the cube, and its
own report puts the cube within 15 mm of (X, Y, Z) mm. Prints the distance; exits 1 naming what
is missing. Shared by the pick-and-place scripts (tests/sim, tests/clone)."""
import math
import re
import sys

out = open(sys.argv[1]).read()
target = tuple(float(v) for v in sys.argv[2:5])
place = sys.argv[5] if len(sys.argv) > 5 else "the place"
hand = re.escape(sys.argv[6]) if len(sys.argv) > 6 else r"\w+"


def check(ok, what):
    if not ok:
        print("FAIL:", what, file=sys.stderr)
        sys.exit(1)


check(re.search(r"^end state: Success$", out, re.M), "the run ends in Success")
check(re.search(r"^sim: t=[0-9.]+ s: " + hand + " grasped cube", out, re.M), "the sim logged the grasp")
check(re.search(r"^sim: t=[0-9.]+ s: " + hand + " released cube", out, re.M), "the sim logged the release")
m = re.search(r"^sim: object cube at \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\) mm", out, re.M)
check(m, "the sim reports the cube")
at = tuple(float(v) for v in m.groups())
d = math.dist(at, target)
check(d < 15, "cube at (%.1f, %.1f, %.1f) mm, %.1f mm from %s" % (*at, d, place))
print("cube at (%.1f, %.1f, %.1f) mm, %.1f mm from %s" % (*at, d, place))
