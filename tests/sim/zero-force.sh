#!/usr/bin/env bash
# ZeroForce yields to a push: someone presses on the iCub's right hand (a scripted push of the
# scene, tests/sim/scenes/icub-push-hand.scene.json: 8 N towards -y from 0.8 s to 1.4 s). Under
# ZeroForce the TCP moves along the push and the skill still ends in Success once the push is
# over; without it (the arm only holds its joints while SccUtility's Wait runs) the TCP stays.
# Without a push, ZeroForce stays too. Positions are the "sim: tcp" lines of scc run's report,
# against a run without push or compliance. ZeroForce runs with threshold 3 N and gain 10: with
# the defaults (1 N, 20) its hold chatters on the arm's own dynamics and seldom stays calm for
# holdMs. Usage: zero-force.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
tg=$src/examples/RobotSkills/source/RobotSkills/statecharts/TCPControlGroup/TCPControlGroup.scgxml
utility=$src/packages/SccUtility/source/SccUtility/statecharts/SccUtility/SccUtility.scgxml
plain=$src/examples/robots/icub-table.scene.json
pushed=$src/tests/sim/scenes/icub-push-hand.scene.json

# tcp SCENE GROUP STATE ARGS...: runs the state (it must end in Success) and prints TCP R's x y z.
tcp() {
  local scene=$1 out rc=0
  shift
  out=$("$scc" run --scene "$scene" --sim-speed max --plugin-path "$plugins" "$@" 2>&1) || rc=$?
  if [[ $rc -ne 0 ]] || ! grep -q '^end state: Success' <<<"$out"; then
    echo "FAIL: scc run $* on $(basename "$scene") exited $rc:" >&2
    echo "$out" >&2
    return 1
  fi
  sed -nE 's/^sim: tcp TCP R at \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\) mm$/\1 \2 \3/p' <<<"$out"
}

still=$(tcp "$plain" "$utility" Wait -i durationMs=3000)
held=$(tcp "$pushed" "$utility" Wait -i durationMs=3000)
yielded=$(tcp "$pushed" "$tg" ZeroForce -i holdMs=1500 -i threshold=3 -i gain=10 -i timeoutMs=10000)
free=$(tcp "$plain" "$tg" ZeroForce -i holdMs=1500 -i threshold=3 -i gain=10 -i timeoutMs=10000)
echo "TCP R at the end: no push ($still), pushed and held ($held), pushed under ZeroForce ($yielded), ZeroForce without push ($free)"

python3 - "$still" "$held" "$yielded" "$free" <<'PY'
import math, sys
still, held, yielded, free = ([float(v) for v in a.split()] for a in sys.argv[1:])
push = (0.0, -1.0, 0.0)  # the scene's push direction
fails = 0
def check(ok, what):
    global fails
    print(("ok: " if ok else "FAIL: ") + what)
    fails += not ok
moved = [a - b for a, b in zip(yielded, still)]
along = sum(m * p for m, p in zip(moved, push))
drift = math.dist(free, still)
across = math.sqrt(max(0.0, sum(m * m for m in moved) - along * along))
check(along > 25, f"under ZeroForce the TCP moved {along:.1f} mm along the push (more than 25)")
check(across < 0.3 * along, f"... and {across:.1f} mm across it (less than 30% of that)")
# ZeroForce's own hold is not perfectly still (it reacts to the arm's dynamics): the yield must
# stand out from what it does without a push.
check(along > drift + 5, f"... more than ZeroForce drifts without a push ({drift:.1f} mm) + 5")
check(drift < 5, f"ZeroForce without a push stays within 5 mm ({drift:.1f})")
check(math.dist(held, still) < 3, f"without ZeroForce the pushed TCP ends where it was: {math.dist(held, still):.1f} mm from the unpushed one")
sys.exit(1 if fails else 0)
PY
