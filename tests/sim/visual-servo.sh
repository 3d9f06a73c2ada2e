#!/usr/bin/env bash
# VisualServo (examples/RobotSkills VisualServoGroup) on the iCub, run by scc: the TCP servos to a
# pre-grasp pose at the cube (tests/sim/scenes/icub-above-cube.scene.json) and ends within the
# tolerance of the cube's position plus the offset; a cube pushed away while the hand approaches
# (icub-moving-cube.scene.json) is followed to where it ends up; a timeout fails with the distance
# left; an unknown object fails at once. Usage: visual-servo.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
vs=$src/examples/RobotSkills/source/RobotSkills/statecharts/VisualServoGroup/VisualServoGroup.scgxml
scenes=$src/tests/sim/scenes
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# servo NAME SCENE OX OY OZ: VisualServo to the cube + (OX, OY, OZ), tolerance 10 mm; checks the
# simulated TCP against the simulated cube at the end. MOVED: how far the cube must have moved.
# servo NAME SCENE OX OY OZ MOVED: VisualServo to the cube + (OX, OY, OZ) with tolerance 10 mm,
# checked on the simulated TCP and cube at the end; the cube must have moved at least MOVED mm.
check_py='
import math, re, sys
out = sys.stdin.read()
offset, moved = [float(v) for v in sys.argv[1:4]], float(sys.argv[4])
num = r"\(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\)"
tcp = [float(v) for v in re.search(r"^sim: tcp TCP R at " + num, out, re.M).groups()]
cube = re.search(r"^sim: object cube at " + num + r" mm, moved ([0-9.]+) mm", out, re.M)
target = [float(c) + o for c, o in zip(cube.groups()[:3], offset)]
d = math.dist(tcp, target)
# Within the tolerance (10 mm), plus what the held arm settles after the stop.
ok = "end state: Success" in out and d < 10 + 3 and float(cube.group(4)) >= moved
print(f"  TCP {tcp} is {d:.1f} mm from the cube + offset {target}; the cube moved {cube.group(4)} mm")
sys.exit(0 if ok else 1)
'
servo() {
  local name=$1 scene=$2 ox=$3 oy=$4 oz=$5 moved=$6 out rc=0
  out=$("$scc" run --scene "$scene" --sim-speed max --plugin-path "$plugins" "$vs" VisualServo \
    -i "offset={\"x\":$ox,\"y\":$oy,\"z\":$oz}" -i tolerance=10 2>&1) || rc=$?
  if [[ $rc -ne 0 ]]; then fail "$name: exit status $rc"$'\n'"$out"; return; fi
  if python3 -c "$check_py" "$ox" "$oy" "$oz" "$moved" <<<"$out"; then echo "ok: $name"; else fail "$name"$'\n'"$out"; fi
}
expect() {
  local name=$1 status=$2 pattern=$3 out rc=0
  shift 3
  out=$("$scc" run --scene "$scenes/icub-above-cube.scene.json" --sim-speed max --plugin-path "$plugins" \
    "$vs" VisualServo "$@" 2>&1) || rc=$?
  if [[ $rc -ne $status ]]; then fail "$name: exit status $rc, expected $status"$'\n'"$out"; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then fail "$name: no line matching '$pattern' in"$'\n'"$out"; return; fi
  echo "ok: $name"
}

servo "VisualServo reaches the pre-grasp pose at the cube" "$scenes/icub-above-cube.scene.json" -15 0 15 0
servo "VisualServo follows a pushed cube" "$scenes/icub-moving-cube.scene.json" -15 0 40 25
expect "VisualServo times out" 3 "VisualServo: TCP of 'RightArm' is [0-9.]+ mm from its target at 'cube' after 200 ms" \
  -i timeoutMs=200
expect "VisualServo on an unknown object" 3 "no object 'ball' in ObjectMemory" -i 'object="ball"'
[[ $fails -eq 0 ]]
