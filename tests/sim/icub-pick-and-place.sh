#!/usr/bin/env bash
# GraspObject and PlaceObject (examples/RobotSkills PickAndPlaceGroup) on the iCub-like robot with
# the profile ICubSimulation: its right arm and hand, the TCP's position only (the arm's
# orientation control does not converge from there), and a grasp offset of its own. PickAndPlace
# puts the cube to two places on the table (tests/sim/scenes/icub-raised-arm.scene.json); the
# cube's final position comes from the simulator's own report and must lie within 15 mm of the
# place. Failures: a place out of reach (after the grasp), and the cube out of reach (unmoved).
# Usage: icub-pick-and-place.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
group=$src/examples/RobotSkills/source/RobotSkills/statecharts/PickAndPlaceGroup/PickAndPlaceGroup.scgxml
scene=$src/tests/sim/scenes/icub-raised-arm.scene.json
sim=(--sim-speed max --plugin-path "$plugins" --package-path "$src/examples/RobotSkills" --profile ICubSimulation
     --timeout-ms 120000)
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# place NAME X Y Z: PickAndPlace of the cube to (X, Y, Z).
place() {
  local name=$1 rc=0
  "$scc" run --scene "$scene" "${sim[@]}" "$group" PickAndPlace -i 'object="cube"' \
    -i "place={\"x\":$2,\"y\":$3,\"z\":$4}" >"$tmp/$name.out" 2>&1 || rc=$?
  if [[ $rc -ne 0 ]]; then fail "$name: exit status $rc"$'\n'"$(cat "$tmp/$name.out")"; return; fi
  if python3 "$src/tests/sim/object-placed.py" "$tmp/$name.out" "$2" "$3" "$4" "the place" RightHand; then
    echo "ok: $name"
  else
    cat "$tmp/$name.out" >&2
    fails=$((fails + 1))
  fi
}
# expect NAME STATUS PATTERN SCENE -- scc run arguments: the exit status and a line.
expect() {
  local name=$1 status=$2 pattern=$3 at=$4 rc=0 out
  shift 5
  out=$("$scc" run --scene "$at" "${sim[@]}" "$@" 2>&1) || rc=$?
  if [[ $rc -ne $status ]]; then fail "$name: exit status $rc, expected $status"$'\n'"$out"; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then fail "$name: no line matching '$pattern' in"$'\n'"$out"; return; fi
  echo "ok: $name"
}

place "The iCub puts the cube to its right" 280 -190 620
place "The iCub puts the cube to its left" 250 -40 620
expect "A place out of reach fails after the grasp" 3 '^sim: t=[0-9.]+ s: RightHand grasped cube' "$scene" -- \
  "$group" PickAndPlace -i 'object="cube"' -i 'place={"x":500,"y":-110,"z":620}'
python3 - "$scene" "$tmp/far.scene.json" <<'PY'
import json, os, sys
scene = json.load(open(sys.argv[1]))
scene["robot"] = os.path.join(os.path.dirname(sys.argv[1]), scene["robot"])
scene["boxes"][0]["pose"]["xyz"][0] += 200
json.dump(scene, open(sys.argv[2], "w"))
PY
expect "GraspObject of a cube out of reach fails, the cube unmoved" 3 \
  '^sim: object cube at \(480\.0, -110\.0, 620\.0\) mm, moved 0\.0 mm' "$tmp/far.scene.json" -- \
  "$group" GraspObject -i 'object="cube"' -i timeoutMs=3000
[[ $fails -eq 0 ]]
