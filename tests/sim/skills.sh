#!/usr/bin/env bash
# The skills of examples/RobotSkills run on their own by scc on the simulated YouBot: MoveJoints
# succeeds with the joint at its target, fails at once on an unknown joint, and times out with
# a reason when a target lies beyond a joint limit; CloseHand with requireObject fails on an
# empty hand; MovePlatform gets the platform to a pose or times out with the distance left. Usage: skills.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
skills=$src/examples/RobotSkills/source/RobotSkills/statecharts
sim=(--scene "$src/examples/robots/youbot-table.scene.json" --sim-speed max --plugin-path "$plugins")
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
# expect NAME STATUS PATTERN -- scc run arguments: the exit status and a line of the output.
expect() {
  local name=$1 status=$2 pattern=$3
  shift 4
  local out rc=0
  out=$("$scc" run "${sim[@]}" "$@" 2>&1) || rc=$?
  if [[ $rc -ne $status ]]; then fail "$name: exit status $rc, expected $status"$'\n'"$out"; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then fail "$name: no line matching '$pattern' in"$'\n'"$out"; return; fi
  echo "ok: $name"
}

mc=$skills/MotionControlGroup/MotionControlGroup.scgxml
hg=$skills/HandGroup/HandGroup.scgxml
# Its tolerance is the line's 0.01: with the default 0.02 the line held only if the simulation ran
# on after Success (the chart ends as the joint enters 0.48-0.52), which at --sim-speed max it may not.
expect "MoveJoints reaches its target" 0 '^sim: joint arm_joint_1 = 0\.(49|50|51)' -- \
  "$mc" MoveJoints -i 'jointTargets={"arm_joint_1": 0.5}' -i tolerance=0.01
expect "MoveJoints on an unknown joint" 3 "no movable joint 'arm_joint_9'" -- \
  "$mc" MoveJoints -i 'jointTargets={"arm_joint_9": 0.5}'
expect "MoveJoints beyond a limit times out" 3 'not within 0.02 of the targets after 1500 ms: arm_joint_2 at 1\.(4|5)[0-9]* \(target 3\)' -- \
  "$mc" MoveJoints -i 'jointTargets={"arm_joint_2": 3.0}' -i timeoutMs=1500
expect "CloseHand on nothing, requireObject" 3 "hand 'Gripper' closed on nothing" -- \
  "$hg" CloseHand -i requireObject=true
expect "OpenHand on an unknown hand" 3 "no hand 'Hand9'" -- "$hg" OpenHand -i 'hand="Hand9"'
pg=$skills/PlatformGroup/PlatformGroup.scgxml
expect "MovePlatform drives to a pose" 0 '^sim: platform at \((49[0-9]|50[0-9])\.[0-9], (19[0-9]|20[0-9])\.[0-9]\) mm, yaw 0\.(4[5-9]|5[0-5])' -- \
  "$pg" MovePlatform -i x=500 -i y=200 -i yaw=0.5
expect "MovePlatform times out" 3 'MovePlatform: [0-9.]+ mm and [0-9.]+ rad from the target after 50 ms' -- \
  "$pg" MovePlatform -i x=5000 -i timeoutMs=50
expect "StopRobot" 0 '^end state: Success' -- "$mc" StopRobot
# Timeouts run on simulated time: after a 300 ms timeout the joint has moved 0.3 s worth (about
# 0.5 rad), at five times real time (on wall time it would have reached its limit, 1.5 rad). Not
# at --sim-speed max: there the simulation does not wait for the state's run() thread, and on a
# loaded machine a thread descheduled for 10 ms let 300 ms more of robot time pass before it
# read the joint (a flaky check, seen under full-suite load).
sim_max=("${sim[@]}")
sim=(--scene "$src/examples/robots/youbot-table.scene.json" --sim-speed 5 --plugin-path "$plugins")
expect "A timeout is simulated time" 3 'after 300 ms: arm_joint_2 at 0\.[0-9]+ \(target 3\)' -- \
  "$mc" MoveJoints -i 'jointTargets={"arm_joint_2": 3.0}' -i timeoutMs=300
sim=("${sim_max[@]}")
expect "ShapeHand takes a named shape" 0 '^sim: joint gripper_finger_joint_l = 1[45]\.[0-9]' -- \
  "$hg" ShapeHand -i 'shape="Half"'
expect "ShapeHand with an unknown shape" 3 "hand 'Gripper' has no shape 'Fist' \(it has Open, Closed, Half\)" -- \
  "$hg" ShapeHand -i 'shape="Fist"'
tg=$skills/TCPControlGroup/TCPControlGroup.scgxml
expect "MoveTCP reaches a position" 0 '^end state: Success' -- \
  "$tg" MoveTCP -i x=300 -i y=100 -i z=250
expect "MoveTCP on an unknown chain" 3 "no kinematic chain 'LeftArm' \(it has Arm\)" -- \
  "$tg" MoveTCP -i 'chain="LeftArm"' -i x=300 -i y=0 -i z=250
expect "MoveTCP out of reach times out" 3 "MoveTCP: TCP of 'Arm' is [0-9.]+ mm from the target after 300 ms" -- \
  "$tg" MoveTCP -i x=2000 -i y=0 -i z=250 -i timeoutMs=300
# The iCub at its table: the right TCP forward of the hanging pose, a compliant
# hold of the free hand, and a sensor it does not have.
sim=(--scene "$src/examples/robots/icub-table.scene.json" --sim-speed max --plugin-path "$plugins")
expect "MoveTCP on the iCub's right arm" 0 '^end state: Success' -- \
  "$tg" MoveTCP -i 'chain="RightArm"' -i x=150 -i y=-150 -i z=600
expect "ZeroForce holds a free hand" 0 '^end state: Success' -- "$tg" ZeroForce
expect "ZeroForce on an unknown sensor" 3 "no force/torque sensor 'FT X'" -- \
  "$tg" ZeroForce -i 'sensor="FT X"'
expect "ShapeHand Pinch on the iCub" 0 '^sim: joint r_hand_thumb = 1[12]\.[0-9]' -- \
  "$hg" ShapeHand -i 'hand="RightHand"' -i 'shape="Pinch"'
[[ $fails -eq 0 ]]
