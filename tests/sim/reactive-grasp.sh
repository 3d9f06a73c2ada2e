#!/usr/bin/env bash
# Reactive grasping (paper figure 14): ReactiveGrasp (examples/RobotSkills VisualServoGroup) on
# the iCub, whose thumb lands on a block next to the cube (examples/robots/icub-obstacle.scene.json).
# From the trace: the force condition of GuardedServo fired (Collision), the servo inside it was
# broken (left with how "break": its onBreak ran), CorrectGrasp measured a real contact force and
# moved the grasp pose away from the block (up), the servo was entered again, and the run ended
# in Success with the TCP at the corrected pose. Without the block the same run has no collision.
# Usage: reactive-grasp.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
vs=$src/examples/RobotSkills/source/RobotSkills/statecharts/VisualServoGroup/VisualServoGroup.scgxml
inputs=(-i 'offset={"x":-15,"y":0,"z":15}' -i tolerance=10 -i clearance=30)

# run NAME SCENE: scc run ReactiveGrasp on SCENE, writing NAME.jsonl, NAME.json and NAME.out.
run() {
  local status=0
  "$scc" run --scene "$2" --sim-speed max --plugin-path "$plugins" --timeout-ms 120000 \
    --trace "$tmp/$1.jsonl" --result "$tmp/$1.json" "$vs" ReactiveGrasp "${inputs[@]}" \
    >"$tmp/$1.out" 2>&1 || status=$?
  cat "$tmp/$1.out"
  if [[ $status -ne 0 ]]; then
    echo "FAIL: scc run on $(basename "$2") exited $status" >&2
    exit 1
  fi
}
run obstacle "$src/examples/robots/icub-obstacle.scene.json"
run free "$src/tests/sim/scenes/icub-above-cube.scene.json"

python3 - "$tmp" <<'PY'
import json, math, re, sys
tmp = sys.argv[1]
fails = 0
def check(ok, what):
    global fails
    print(("ok: " if ok else "FAIL: ") + what)
    fails += not ok
def load(name):
    trace = [json.loads(line) for line in open(f"{tmp}/{name}.jsonl")]
    result = json.load(open(f"{tmp}/{name}.json"))
    out = open(f"{tmp}/{name}.out").read()
    cube = [float(v) for v in re.search(r"^sim: object cube at \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\)", out, re.M).groups()]
    tcp = [float(v) for v in re.search(r"^sim: tcp TCP R at \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\)", out, re.M).groups()]
    return trace, result, cube, tcp
def vec(v): return [v["x"], v["y"], v["z"]]
servo, approach = "ReactiveGrasp/Approach/Servo", "ReactiveGrasp/Approach"

trace, result, cube, tcp = load("obstacle")
check(result["outcome"] == "finished" and result["endState"] == "Success", f"with the block the run ends in Success ({result.get('endState')})")
fired = [e for e in trace if e["kind"] == "event.sent" and e["event"] == "Collision" and e["from"] == approach]
check(len(fired) >= 1, f"the force condition fired Collision from {approach} ({len(fired)} times)")
taken = [e for e in trace if e["kind"] == "transition" and e["event"] == "Collision" and e["from"] == "Approach" and e["to"] == "Correct"]
check(len(taken) == len(fired), "each Collision interrupted the approach (transition Approach -> Correct)")
left = [e for e in trace if e["kind"] == "state.left" and e["state"] == servo]
check(bool(left) and left[0]["how"] == "break" and "tcpPosition" in left[0]["outputs"],
      "the first servo was broken, not exited, and its onBreak recorded where it stopped")
entered = [e["visit"] for e in trace if e["kind"] == "state.entered" and e["state"] == servo]
check(len(entered) == len(fired) + 1, f"the servo was entered again after each correction (visits {entered})")
check(bool(left) and left[-1]["how"] == "exit", "the last servo ended by itself (Success)")
corrections = [e for e in trace if e["kind"] == "state.left" and e["state"] == "ReactiveGrasp/Correct"]
if corrections:
    contact = vec(corrections[0]["outputs"]["contactForce"])
    check(math.hypot(*contact) > 3, f"ODE produced a real contact force: {contact} N")
    check(contact[2] > 0.7 * math.hypot(*contact), "the block pushed the hand up (it lies under the thumb)")
offset = vec(result["outputs"]["offset"])
check(offset[2] - 15 > 20, f"the grasp pose moved up, away from the block: offset {[round(v, 1) for v in offset]} mm (started at z 15)")
target = [c + o for c, o in zip(cube, offset)]
d = math.dist(tcp, target)
# The servo stops within its tolerance; the held arm may settle by a millimetre or two after that.
check(d < 10 + 3, f"the TCP ends at the corrected pose: {tcp} is {d:.1f} mm from {[round(v, 1) for v in target]} (tolerance 10)")
check(math.dist(vec(result["outputs"]["tcpPosition"]), tcp) < 2, "the output tcpPosition is where the simulated TCP is")

trace, result, cube, tcp = load("free")
check(result["endState"] == "Success", "without the block the run ends in Success too")
check(not any(e["kind"] == "event.sent" and e["event"] == "Collision" for e in trace), "... with no collision")
check(math.dist(tcp, [c + o for c, o in zip(cube, [-15, 0, 15])]) < 10 + 3, "... at the first grasp pose")
sys.exit(1 if fails else 0)
PY
