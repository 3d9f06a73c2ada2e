#!/usr/bin/env bash
# The waving chart of examples/Waving (paper figures 12/13) runs unchanged on the YouBot-like and
# on the ARMAR-like robot, only the profile differing (YouBotSimulation / ArmarSimulation: which
# joints, which angles). Each run must end in Success with output waved = N, and the waving
# joint's trajectory (scc run --sim-record) must show N waves: N excursions to the "out" angle
# and N-1 back to the "in" angle between them, each reaching its target, and the arm at the
# final pose at the end. Usage: waving.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
group=$src/examples/Waving/source/Waving/statecharts/WavingGroup/WavingGroup.scgxml
fails=0

# wave NAME URDF PROFILE WAVES JOINT OUT IN FINAL
wave() {
  local name=$1 urdf=$2 profile=$3 waves=$4 joint=$5 out=$6 in=$7 final=$8 rc=0
  "$scc" run --robot "$src/examples/robots/$urdf" --sim-speed max --plugin-path "$plugins" \
    --package-path "$src/examples/RobotSkills" --profile "$profile" --timeout-ms 120000 \
    --sim-record "$tmp/$name.csv" --result "$tmp/$name.json" \
    "$group" Waving -i "waves=$waves" >"$tmp/$name.out" 2>&1 || rc=$?
  if [[ $rc -ne 0 ]]; then
    echo "FAIL: $name: scc run exited $rc" >&2
    cat "$tmp/$name.out" >&2
    fails=$((fails + 1))
    return
  fi
  if python3 - "$tmp/$name.json" "$tmp/$name.csv" "$waves" "$joint" "$out" "$in" "$final" <<'PY'; then
import csv, json, sys
result, record, waves, joint = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
out, inn, final = map(float, sys.argv[5:8])
r = json.load(open(result))
def check(ok, what):
    if not ok:
        print("FAIL:", what, file=sys.stderr)
        sys.exit(1)
check(r["outcome"] == "finished" and r["endState"] == "Success", "ends in Success: %s" % r)
check(r["outputs"].get("waved") == waves, "output waved = %d: %s" % (waves, r["outputs"]))
rows = list(csv.DictReader(open(record)))
check(len(rows) > 100, "the record has rows (%d)" % len(rows))
ts = [float(row["t"]) for row in rows]
check(all(b - a > 0.0099 and b - a < 0.0101 for a, b in zip(ts, ts[1:])), "one row per 10 ms")
x = [float(row[joint]) for row in rows]
# Hysteresis around the middle of the swing: count the excursions to either side and keep the
# extreme of each, so that noise at a turning point is not a second wave.
mid, band = (out + inn) / 2, abs(out - inn) / 4
sign = 1 if out > inn else -1
side, excursions, started = 0, [], False
for v in x:
    d = (v - mid) * sign
    if not started:  # from the first time the joint is in the middle (the start pose)
        started = abs(d) <= band
        continue
    now = 1 if d > band else (-1 if d < -band else side)
    if now != side and now != 0:
        excursions.append([now, v])
    elif now != 0 and excursions:
        e = excursions[-1]
        e[1] = max(e[1], v) if (now == 1) == (sign == 1) else min(e[1], v)
    side = now
outs = [v for s, v in excursions if s == 1]
ins = [v for s, v in excursions if s == -1]
print("%s: %d rows, %d waves out %s, %d back in %s, end %.3f" % (
    joint, len(x), len(outs), ["%.3f" % v for v in outs], len(ins), ["%.3f" % v for v in ins], x[-1]))
check(len(outs) == waves, "%d excursions to the out angle %.2f, expected %d" % (len(outs), out, waves))
check(len(ins) == waves - 1, "%d back to the in angle %.2f, expected %d" % (len(ins), inn, waves - 1))
check(all(abs(v - out) < 0.03 for v in outs), "every wave reaches %.2f" % out)
check(all(abs(v - inn) < 0.03 for v in ins), "every return reaches %.2f" % inn)
check(excursions[0][0] == 1 and excursions[-1][0] == 1, "starts and ends with a wave out")
check(abs(x[-1] - final) < 0.03, "ends at the final pose %.2f (%.3f)" % (final, x[-1]))
PY
    echo "ok: $name waves $waves times"
  else
    cat "$tmp/$name.out" >&2
    fails=$((fails + 1))
  fi
}

wave youbot youbot.urdf YouBotSimulation 3 arm_joint_4 0.8 -0.8 0.0
wave armar armar.urdf ArmarSimulation 3 "Elbow L" -0.3 -1.5 -0.9
wave armar-5 armar.urdf ArmarSimulation 5 "Elbow L" -0.3 -1.5 -0.9
[[ $fails -eq 0 ]]
