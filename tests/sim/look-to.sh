#!/usr/bin/env bash
# LookTo (examples/RobotSkills HeadGroup) on the simulated ARMAR and iCub (one state, the iCub's
# joint and frame names from the profile ICubSimulation): it must end in Success with the camera
# looking at the target, checked on the joint angles that --sim-record wrote (forward kinematics
# from the URDF in gaze.py, not LookTo's own output); and fail with the angle left when the target
# is behind the head or beyond the neck's tilt limit. Usage: look-to.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
here=$(dirname "$0")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
group=$src/examples/RobotSkills/source/RobotSkills/statecharts/HeadGroup/HeadGroup.scgxml
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# look NAME URDF X Y Z -- scc run arguments: Success, and the gaze within 0.03 rad of the target.
look() {
  local name=$1 urdf=$2 x=$3 y=$4 z=$5 camera=$6 rc=0
  shift 7
  "$scc" run --sim-speed max --plugin-path "$plugins" --sim-record "$tmp/$name.csv" "$@" \
    "$group" LookTo -i "target={\"x\":$x,\"y\":$y,\"z\":$z}" >"$tmp/$name.out" 2>&1 || rc=$?
  if [[ $rc -ne 0 ]] || ! grep -q '^end state: Success' "$tmp/$name.out"; then
    fail "$name: exit status $rc"$'\n'"$(cat "$tmp/$name.out")"
    return
  fi
  local error
  error=$(python3 "$here/gaze.py" "$src/examples/robots/$urdf" "$tmp/$name.csv" "$camera" "$x" "$y" "$z")
  if python3 -c "import sys; sys.exit(0 if $error <= 0.03 else 1)"; then
    echo "ok: $name: the camera looks $error rad off the target"
  else
    fail "$name: the camera looks $error rad off the target (more than 0.03)"
  fi
}
# expect NAME STATUS PATTERN -- scc run arguments
expect() {
  local name=$1 status=$2 pattern=$3 rc=0 out
  shift 4
  out=$("$scc" run --sim-speed max --plugin-path "$plugins" "$@" 2>&1) || rc=$?
  if [[ $rc -ne $status ]]; then fail "$name: exit status $rc, expected $status"$'\n'"$out"; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then fail "$name: no line matching '$pattern' in"$'\n'"$out"; return; fi
  echo "ok: $name"
}

look armar-left-down armar.urdf 1000 400 1100 Camera -- --robot "$src/examples/robots/armar.urdf"
look armar-right-up armar.urdf 800 -900 2200 Camera -- --robot "$src/examples/robots/armar.urdf"
look icub-table icub.urdf 450 -100 700 camera -- --scene "$src/examples/robots/icub-table.scene.json" \
  --package-path "$src/examples/RobotSkills" --profile ICubSimulation
expect "LookTo behind the head times out" 3 'LookTo: gaze [0-9.]+ rad off the target after 1000 ms \(Neck Yaw at -?1\.[0-9]+' -- \
  --robot "$src/examples/robots/armar.urdf" "$group" LookTo -i 'target={"x":-1000,"y":0,"z":1500}' -i timeoutMs=1000
expect "LookTo below the iCub's tilt limit times out" 3 'LookTo: gaze [0-9.]+ rad off the target after 2000 ms \(neck_yaw at [-0-9.]+, neck_pitch at 0\.(49|5)' -- \
  --scene "$src/examples/robots/icub-table.scene.json" --package-path "$src/examples/RobotSkills" --profile ICubSimulation \
  "$group" LookTo -i 'target={"x":280,"y":-110,"z":620}' -i timeoutMs=2000
expect "LookTo with an unknown joint" 3 "no movable joint 'Neck Roll'" -- \
  --robot "$src/examples/robots/armar.urdf" "$group" LookTo -i 'target={"x":1000,"y":0,"z":1500}' -i 'panJoint="Neck Roll"'
[[ $fails -eq 0 ]]
