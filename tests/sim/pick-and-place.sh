#!/usr/bin/env bash
# The pick-and-place chart of examples/RobotSkills on the simulated YouBot, run by scc at
# --sim-speed max (GraspObject and PlaceObject of PickAndPlaceGroup): it must end in Success, with
# the cube held and resting at the place (radius 260 mm from the first joint at x = 150 mm, turned
# by -0.5 rad, on the table), both in the chart's output and in the simulator's final report.
# Usage: pick-and-place.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

status=0
"$scc" run --scene "$src/examples/robots/youbot-table.scene.json" --sim-speed max --plugin-path "$plugins" \
  --result "$tmp/result.json" --timeout-ms 120000 \
  "$src/examples/RobotSkills/source/RobotSkills/statecharts/PickAndPlaceGroup/PickAndPlaceGroup.scgxml" PickAndPlace \
  >"$tmp/out" 2>"$tmp/err" || status=$?
cat "$tmp/out" "$tmp/err"
if [[ $status -ne 0 ]]; then
  echo "FAIL: scc run exited $status" >&2
  exit 1
fi
python3 - "$tmp/result.json" "$tmp/out" <<'PY'
import json, math, re, sys
r = json.load(open(sys.argv[1]))
report = open(sys.argv[2]).read()  # the simulator's own lines, not the chart's
def check(ok, what):
    if not ok:
        print("FAIL:", what, "\nresult:", json.dumps(r, indent=1), file=sys.stderr)
        sys.exit(1)
check(r["outcome"] == "finished" and r["endState"] == "Success", "the chart ends in Success")
check(r["outputs"].get("heldObject") == "cube", "the hand grasped the cube")
p = r["outputs"]["objectPosition"]
x, y, z = (p["x"], p["y"], p["z"]) if isinstance(p, dict) else p
ex, ey, ez = 150 + 260 * math.cos(-0.5), 260 * math.sin(-0.5), 120
d = math.dist((x, y, z), (ex, ey, ez))
check(d < 15, f"the cube is at the place: ({x:.1f}, {y:.1f}, {z:.1f}) mm, expected ({ex:.1f}, {ey:.1f}, {ez:.1f}) within 15 mm, off by {d:.1f}")
m = re.search(r"^sim: object cube at \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\) mm", report, re.M)
check(m, "the simulator reports the cube")
ds = math.dist(tuple(float(v) for v in m.groups()), (ex, ey, ez))
check(ds < 15, f"the simulator has the cube {ds:.1f} mm from the place")
print(f"PASS: cube placed at ({x:.1f}, {y:.1f}, {z:.1f}) mm, {d:.1f} mm from the target")
PY
