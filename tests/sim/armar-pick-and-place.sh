#!/usr/bin/env bash
# Pick and place by the simulated ARMAR (examples/robots/armar-table.scene.json) with the chart
# PickAndPlaceAt of examples/RobotSkills (MoveJoints to a ready pose, MovePlatform to the table,
# GraspObject, PlaceObject; the robot's numbers come from the profile defaults). The box's final
# position is read from the simulator's own report at the end of the run ("sim: object box at
# ..."), not from the chart: it must lie within 15 mm of the place given as input, and the sim
# must have logged the hand grasping and releasing it. The same chart runs on the YouBot with the
# profile YouBotSimulation. Failures: an unknown object, a box out of reach (the platform does not
# move: GraspObject alone), a hand that closes beside the object, and a place out of reach.
# Usage: armar-pick-and-place.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
group=$src/examples/RobotSkills/source/RobotSkills/statecharts/PickAndPlaceGroup/PickAndPlaceGroup.scgxml
sim=(--scene "$src/examples/robots/armar-table.scene.json" --sim-speed max --plugin-path "$plugins"
     --package-path "$src/examples/RobotSkills" --profile ArmarSimulation --timeout-ms 120000)
youbot=(--scene "$src/examples/robots/youbot-table.scene.json" --sim-speed max --plugin-path "$plugins"
        --package-path "$src/examples/RobotSkills" --profile YouBotSimulation --timeout-ms 120000)
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# place NAME X Y Z [HAND OBJECT PLATFORM-X -- scc run arguments]: the object to (X, Y, Z); by
# default ARMAR's box (from (1600, 250, 950)) with the left hand, the platform at x = 1000 mm.
place() {
  local name=$1 x=$2 y=$3 z=$4 hand=${5:-LeftHand} object=${6:-box} platform=${7:-100[0-9]|99[0-9]} rc=0
  local args=("${sim[@]}")
  if [[ $# -gt 7 ]]; then
    shift 8
    args=("$@")
  fi
  "$scc" run "${args[@]}" "$group" PickAndPlaceAt -i "object=\"$object\"" \
    -i "place={\"x\":$x,\"y\":$y,\"z\":$z}" >"$tmp/$name.out" 2>&1 || rc=$?
  if [[ $rc -ne 0 ]]; then fail "$name: exit status $rc"$'\n'"$(cat "$tmp/$name.out")"; return; fi
  if python3 - "$tmp/$name.out" "$x" "$y" "$z" "$hand" "$object" "$platform" <<'PY'; then
import math, re, sys
out = open(sys.argv[1]).read()
target = tuple(float(v) for v in sys.argv[2:5])
hand, obj, platform = sys.argv[5:8]
def check(ok, what):
    if not ok:
        print("FAIL:", what, file=sys.stderr)
        sys.exit(1)
check(re.search(r"^sim: t=[0-9.]+ s: %s grasped %s" % (hand, obj), out, re.M), "the sim logged the grasp")
check(re.search(r"^sim: t=[0-9.]+ s: %s released %s" % (hand, obj), out, re.M), "the sim logged the release")
check(re.search(r"^sim: platform at \((%s)\.[0-9], -?[0-9]\.[0-9]\) mm" % platform, out, re.M), "the platform at the table")
m = re.search(r"^sim: object %s at \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\) mm" % obj, out, re.M)
check(m, "the sim reports the object")
at = tuple(float(v) for v in m.groups())
d = math.dist(at, target)
check(d < 15, "%s at (%.1f, %.1f, %.1f) mm, %.1f mm from the place" % (obj, *at, d))
print("%s at (%.1f, %.1f, %.1f) mm, %.1f mm from the place" % (obj, *at, d))
PY
    echo "ok: $name"
  else
    cat "$tmp/$name.out" >&2
    fails=$((fails + 1))
  fi
}
# expect NAME STATUS PATTERN -- [--youbot] scc run arguments: the exit status and a line.
expect() {
  local name=$1 status=$2 pattern=$3 rc=0 out
  shift 4
  local args=("${sim[@]}")
  if [[ ${1:-} == --youbot ]]; then
    args=("${youbot[@]}")
    shift
  fi
  out=$("$scc" run "${args[@]}" "$@" 2>&1) || rc=$?
  if [[ $rc -ne $status ]]; then fail "$name: exit status $rc, expected $status"$'\n'"$out"; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then fail "$name: no line matching '$pattern' in"$'\n'"$out"; return; fi
  echo "ok: $name"
}

place "ARMAR places the box to the left" 1550 400 950
place "ARMAR places the box to the right" 1650 150 950
# The composite's Failure end state does not carry LocateObject's reason (the runtime reports
# only the end state), so "at once" is checked on the simulated time: under 0.5 s.
# The same chart on the YouBot: only the profile differs (its arm, hand and grasp, no drive).
place "The YouBot places the cube" 378 -125 120 Gripper cube 0 -- "${youbot[@]}"
expect "GraspObject of an unknown object fails at once" 3 '^sim: time 0\.[0-4][0-9]* s' -- \
  "$group" GraspObject -i 'object="ball"'
expect "GraspObject out of reach times out" 3 '^sim: object box at \(1600\.0, 250\.0, 950\.0\) mm, moved 0\.0 mm' -- \
  "$group" GraspObject -i 'object="box"' -i timeoutMs=1000
# The hand closes 80 mm beside the cube: CloseHand (requireObject) fails and the cube stays.
expect "GraspObject beside the object closes on nothing" 3 '^sim: object cube at \(390\.0, 0\.0, 120\.0\) mm, moved 0\.0 mm' -- \
  --youbot "$group" GraspObject -i 'graspOffset={"x":0,"y":80,"z":0}'
expect "A place out of reach fails" 3 '^sim: t=[0-9.]+ s: LeftHand grasped box' -- \
  "$group" PickAndPlaceAt -i 'object="box"' -i 'place={"x":3000,"y":0,"z":950}'
[[ $fails -eq 0 ]]
