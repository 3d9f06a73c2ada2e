#!/usr/bin/env bash
# MoveJoints in Velocity mode on the simulated YouBot, checked on the joint trajectory that
# --sim-record writes: driven at 0.8 rad/s the joint moves at that speed and stops at its target;
# with durationMs it moves velocity * duration and holds; a velocity leading away from the target
# fails at once; a target beyond a joint limit times out naming the joint.
# Usage: move-joints-velocity.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
group=$src/examples/RobotSkills/source/RobotSkills/statecharts/MotionControlGroup/MotionControlGroup.scgxml
base=(--scene "$src/examples/robots/youbot-table.scene.json" --plugin-path "$plugins")
sim=("${base[@]}" --sim-speed max)
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# drive NAME JOINT VELOCITY END TOLERANCE -- MoveJoints inputs: Success; in the record the joint
# moves at VELOCITY (+-10 %) between 20 % and 80 % of its way, and it ends at END (+-TOLERANCE).
# These run in real time (--sim-speed 1): the skill stops a joint from the chart's thread, and at
# --sim-speed max on a loaded machine that reaction comes many simulated ms late. A duration ends
# on the statechart's reading of the clock, hence its wider tolerance.
drive() {
  local name=$1 joint=$2 velocity=$3 end=$4 tolerance=$5 rc=0
  shift 6
  "$scc" run "${base[@]}" --sim-speed 1 --sim-record "$tmp/$name.csv" "$group" MoveJoints -i 'mode="Velocity"' \
    -i "jointVelocities={\"$joint\": $velocity}" "$@" >"$tmp/$name.out" 2>&1 || rc=$?
  if [[ $rc -ne 0 ]]; then fail "$name: exit status $rc"$'\n'"$(cat "$tmp/$name.out")"; return; fi
  if python3 - "$tmp/$name.csv" "$joint" "$velocity" "$end" "$tolerance" <<'PY'; then
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
joint, velocity, end, tolerance = sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
t = [float(r["t"]) for r in rows]
q = [float(r[joint]) for r in rows]
start = q[0]
def at(fraction):  # the first row where the joint has covered `fraction` of its way
    return next(i for i, v in enumerate(q) if abs(v - start) >= fraction * abs(end - start))
a, b = at(0.2), at(0.8)
speed = (q[b] - q[a]) / (t[b] - t[a])
print("%s: %.3f rad/s between %.3f and %.3f s, ends at %.3f" % (joint, speed, t[a], t[b], q[-1]))
ok = abs(speed - velocity) <= 0.1 * abs(velocity) and abs(q[-1] - end) <= tolerance
ok = ok and max(abs(v - start) for v in q) <= abs(end - start) + tolerance  # no overshoot
sys.exit(0 if ok else 1)
PY
    echo "ok: $name"
  else
    fail "$name"$'\n'"$(cat "$tmp/$name.out")"
  fi
}
expect() {
  local name=$1 status=$2 pattern=$3 rc=0 out
  shift 4
  out=$("$scc" run "${sim[@]}" "$group" MoveJoints -i 'mode="Velocity"' "$@" 2>&1) || rc=$?
  if [[ $rc -ne $status ]]; then fail "$name: exit status $rc, expected $status"$'\n'"$out"; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then fail "$name: no line matching '$pattern' in"$'\n'"$out"; return; fi
  echo "ok: $name"
}

# The skill's tolerance is 0.01; the record's last row (every 10 ms) may be a little older than
# the observer reading that said Success, hence 0.02 here.
drive "Velocity to a target" arm_joint_1 0.8 1.0 0.02 -- -i 'jointTargets={"arm_joint_1": 1.0}' -i tolerance=0.01
drive "Velocity backwards to a target" arm_joint_1 -0.5 -0.6 0.02 -- -i 'jointTargets={"arm_joint_1": -0.6}' -i tolerance=0.01
drive "Velocity for a duration" arm_joint_1 -0.5 -0.5 0.03 -- -i durationMs=1000
expect "Velocity away from the target" 3 "velocity -0\.5 of 'arm_joint_1' does not lead from [-0-9.e]+ to its target 1" -- \
  -i 'jointVelocities={"arm_joint_1": -0.5}' -i 'jointTargets={"arm_joint_1": 1.0}'
expect "Velocity beyond a limit times out" 3 'velocity mode not done after 1000 ms: not within 0\.02 of the targets: arm_joint_2 at 1\.[0-9]+ \(target 3\)' -- \
  -i 'jointVelocities={"arm_joint_2": 1.0}' -i 'jointTargets={"arm_joint_2": 3.0}' -i timeoutMs=1000
# 4 s at 1 rad/s against a limit about 1.5 rad away: well under half the travel (the skill's
# "blocked" rule), where 3 s put half the travel (1.5) at the limit itself and the result was a toss-up.
expect "Velocity blocked by a limit during a duration" 3 'blocked during 4000 ms: arm_joint_2 moved 1\.[0-9]+ of 4' -- \
  -i 'jointVelocities={"arm_joint_2": 1.0}' -i durationMs=4000 -i timeoutMs=6000
expect "Velocity mode without a velocity" 3 'jointVelocities is empty' -- -i durationMs=100
[[ $fails -eq 0 ]]
