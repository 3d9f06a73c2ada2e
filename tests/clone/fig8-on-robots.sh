#!/usr/bin/env bash
# Figure 8 on the simulated robots. PlaceObject (tests/clone/data/fig8-sim, package Armar3Skills)
# is built from RemoteStates into the skill library's MotionControlGroup (a ready pose),
# HandGroup (open, close) and VisualServoGroup (to the cube, then onto the mat). It runs on the
# ARMAR-like robot; scc clone --prefix ICub --into a fresh package then clones it for the
# iCub-like robot, whose package ICub has an ICubHandGroup already (reused). The clones must
# differ from their originals only in names, uuids and references, validate with no diagnostic,
# generate and build with scc_add_statechart_group, and run the same test case on the iCub
# (profile ICubSimulation). Both runs must end in Success with the cube on the mat: its final
# position from the simulator's own report ("sim: object cube at ..."), within 15 mm. Failures:
# without the package ICub the clones do not validate (SCC1102); with the cube out of the iCub's
# reach the clone ends in Failure (exit 3) on the approach, the cube unmoved.
# usage: fig8-on-robots.sh SCC RUNTIME_LIBRARY SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 runtime=$2 src=$3 plugins=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SCC_PACKAGE_PATH=
fixture=$src/tests/clone/data/fig8-sim skills=$src/examples/RobotSkills
original=$fixture/Armar3Skills/source/Armar3Skills/statecharts/PlaceObjectGroup/PlaceObjectGroup.scgxml
into=$work/ICubSkills
clones=$into/source/ICubSkills/statecharts
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }

# placed NAME X Y Z: NAME.out shows a run that ended in Success with the cube grasped, released
# and at (X, Y, Z) mm within 15 mm.
placed() {
  python3 "$src/tests/sim/object-placed.py" "$work/$1.out" "$2" "$3" "$4" "its place on the mat"
}
# run NAME SCENE PROFILE GROUP [scc run arguments]: PlaceObject of GROUP on SCENE.
run() {
  local name=$1 scene=$2 profile=$3 group=$4 rc=0
  shift 4
  "$scc" run --scene "$scene" --sim-speed max --profile "$profile" --timeout-ms 120000 \
    --trace "$work/$name.jsonl" "$@" "$group" PlaceObject >"$work/$name.out" 2>&1 || rc=$?
  echo "$rc" >"$work/$name.rc"
}

# 1. The original on the ARMAR-like robot, with the skill library's plugins.
run armar "$fixture/armar-place.scene.json" ArmarSimulation "$original" \
  --plugin-path "$plugins" --package-path "$skills"
if [[ $(cat "$work/armar.rc") -ne 0 ]]; then fail "the original on ARMAR exited $(cat "$work/armar.rc")"$'\n'"$(cat "$work/armar.out")"
elif placed armar 600 150 930; then echo "ok: the original puts the cube on the mat on ARMAR"
else cat "$work/armar.out" >&2; fails=$((fails + 1)); fi

# 2. The clone: the plan of figure 8 (three clones, HandGroup reused as ICubHandGroup).
"$scc" clone --prefix ICub --package-path "$fixture/Armar3Skills" --package-path "$fixture/ICub" \
  --package-path "$skills" --into "$into" PlaceObjectGroup >"$work/clone.out" 2>&1 || { cat "$work/clone.out"; exit 1; }
for line in '^scc clone --prefix ICub: 3 to clone, 1 to reuse, 0 left as they are$' \
            '^  clone PlaceObjectGroup -> ICubPlaceObjectGroup \(given\)$' \
            '^  reuse HandGroup -> ICubHandGroup \(used by PlaceObjectGroup; exists: .*/fig8-sim/ICub/' \
            '^  clone MotionControlGroup -> ICubMotionControlGroup \(used by PlaceObjectGroup\)$' \
            '^  clone VisualServoGroup -> ICubVisualServoGroup \(used by PlaceObjectGroup\)$'; do
  grep -qE -- "$line" "$work/clone.out" || fail "the plan has no line matching '$line' in"$'\n'"$(cat "$work/clone.out")"
done
# The clones' files against their originals: every uuid new (and used consistently), every
# reference to a cloned or reused group rewritten, nothing else changed (checked by mapping the
# new names and uuids back and comparing the text).
python3 - "$fixture" "$skills" "$clones" <<'PY' || fails=$((fails + 1))
import os, re, sys
fixture, skills, clones = sys.argv[1:4]
lib = f"{skills}/source/RobotSkills/statecharts"
originals = {"PlaceObjectGroup": f"{fixture}/Armar3Skills/source/Armar3Skills/statecharts/PlaceObjectGroup",
             "MotionControlGroup": f"{lib}/MotionControlGroup", "VisualServoGroup": f"{lib}/VisualServoGroup"}
reused = {"HandGroup": (f"{lib}/HandGroup", f"{fixture}/ICub/source/ICub/statecharts/ICubHandGroup")}
fails = 0
def check(ok, what):
    global fails
    if not ok:
        print("FAIL:", what, file=sys.stderr)
        fails += 1
def uuids(folder):
    out = {}
    for f in sorted(os.listdir(folder)):
        if f.endswith(".xml"):
            m = re.search(r'<State [^>]*name="([^"]+)" uuid="([0-9A-F-]+)"', open(f"{folder}/{f}").read())
            out[m.group(1)] = m.group(2)
    return out
back, new, old, count = {}, set(), set(), 0
for g, o in originals.items():
    a, b = uuids(o), uuids(f"{clones}/ICub{g}")
    check(sorted(a) == sorted(b), f"ICub{g} has the states of {g}")
    for state in a:
        back[b.get(state, "")] = a[state]
        new.add(b.get(state, ""))
    old |= set(a.values())
    count += len(b)
for g, (o, c) in reused.items():
    a, b = uuids(o), uuids(c)
    for state, u in b.items():
        if state in a:
            back[u] = a[state]
check(len(new) == count and not (new & old), "every cloned state has a new uuid of its own")
offerers = {}
for g in list(originals) + list(reused):
    folder = f"{clones}/ICub{g}" if g in originals else reused[g][1]
    offerers[f"ICub{g}RemoteStateOfferer"] = set(uuids(folder).values())
for g in originals:
    for f in os.listdir(f"{clones}/ICub{g}"):
        if not f.endswith(".xml"):
            continue
        for name, ref, proxy in re.findall(r'<RemoteState name="([^"]+)" refuuid="([^"]+)" proxyName="([^"]+)"', open(f"{clones}/ICub{g}/{f}").read()):
            check(proxy in offerers and ref in offerers[proxy], f"ICub{g}/{f}: RemoteState {name} refers to a state of {proxy}")
names = sorted(list(originals) + list(reused), key=len, reverse=True)
for g, o in originals.items():
    package = re.search(r'package="([^"]+)"', open(f"{o}/{g}.scgxml").read()).group(1)
    clone_files = sorted(f.replace(f"ICub{g}.scgxml", f"{g}.scgxml") for f in os.listdir(f"{clones}/ICub{g}"))
    check(clone_files == sorted(os.listdir(o)), f"ICub{g} has the files of {g}: {clone_files}")
    for f in sorted(os.listdir(o)):
        cf = f"{clones}/ICub{g}/" + (f"ICub{g}.scgxml" if f == f"{g}.scgxml" else f)
        if not os.path.exists(cf):
            continue
        text = open(cf).read().replace('package="ICubSkills"', f'package="{package}"')
        for u, b in back.items():
            text = text.replace(u, b)
        for n in names:
            text = re.sub(rf"\bICub{n}", n, text)
        check(text == open(f"{o}/{f}").read(), f"ICub{g}/{f} differs from {g}/{f} in more than names, uuids and references")
if not fails:
    print(f"ok: the clones of {', '.join(originals)}: {len(new)} new uuids, references rewritten, nothing else changed")
sys.exit(1 if fails else 0)
PY

# 3. The clones validate with no diagnostic at all (next to ICubHandGroup and the skill library),
# in canonical form.
out=$("$scc" validate -Werror --package-path "$fixture/ICub" --package-path "$skills" "$into" 2>&1) || fail "the clones do not validate: $out"
[[ -z "$out" ]] || fail "scc validate printed diagnostics: $out"
"$scc" format --check "$clones"/*/*.xml "$clones"/*/*.scgxml >/dev/null 2>&1 || fail "the clones are not in canonical form"
# They use the iCub's hand group: without the package ICub they do not validate.
rc=0
out=$("$scc" validate --no-caret --package-path "$skills" "$into" 2>&1) || rc=$?
[[ $rc -eq 1 && $out == *"RemoteState 'Close' refers to group 'ICubHandGroup', which is not on the package path [SCC1102]"* ]] ||
  fail "without ICubHandGroup: exit status $rc and"$'\n'"$out"

# 4. Generated and built with scc_add_statechart_group, one plugin per clone.
groups="$clones/ICubPlaceObjectGroup/ICubPlaceObjectGroup.scgxml;$clones/ICubVisualServoGroup/ICubVisualServoGroup.scgxml;$clones/ICubMotionControlGroup/ICubMotionControlGroup.scgxml"
cmake -S "$src/tests/clone/project" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DSCC_EXECUTABLE="$scc" -DSCC_RUNTIME_LIBRARY="$runtime" -DSCC_SOURCE_DIR="$src" \
  "-DGROUPS=$groups" "-DPACKAGE_PATH=$fixture/ICub;$skills" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
for g in ICubPlaceObjectGroup ICubVisualServoGroup ICubMotionControlGroup; do
  [[ -f $work/build/plugins/lib${g}Plugin.so ]] || fail "no plugin lib${g}Plugin.so was built"
done

# 5. The same test case on the iCub-like robot: the clones' plugins (the skill library's plugin
# folder has none of the ICub groups, and a state without its code would never end), ICubHandGroup
# (which runs the skill library's HandGroup, hence that folder too), the iCub's profile.
clone=$clones/ICubPlaceObjectGroup/ICubPlaceObjectGroup.scgxml
icub=(--plugin-path "$work/build/plugins" --plugin-path "$plugins" --package-path "$fixture/ICub" --package-path "$skills")
run icub "$fixture/icub-place.scene.json" ICubSimulation "$clone" "${icub[@]}"
if [[ $(cat "$work/icub.rc") -ne 0 ]]; then fail "the clone on the iCub exited $(cat "$work/icub.rc")"$'\n'"$(cat "$work/icub.out")"
elif placed icub 280 -190 630; then echo "ok: the clone puts the cube on the mat on the iCub"
else cat "$work/icub.out" >&2; fails=$((fails + 1)); fi
! grep -q "no plugin" "$work/icub.out" || fail "the clone ran without its plugins: $(grep "no plugin" "$work/icub.out")"

# 6. Out of reach: the cube 200 mm further away; the clone fails (exit 3) on the approach and the
# cube does not move.
python3 - "$fixture/icub-place.scene.json" "$work/far.scene.json" <<'PY'
import json, os, sys
scene = json.load(open(sys.argv[1]))
scene["robot"] = os.path.join(os.path.dirname(sys.argv[1]), scene["robot"])
scene["boxes"][0]["pose"]["xyz"][0] += 200
json.dump(scene, open(sys.argv[2], "w"))
PY
run far "$work/far.scene.json" ICubSimulation "$clone" "${icub[@]}" -i timeoutMs=3000
if [[ $(cat "$work/far.rc") -ne 3 ]]; then fail "out of reach: exit status $(cat "$work/far.rc"), expected 3"$'\n'"$(cat "$work/far.out")"
elif ! grep -q "reached its end state 'Failure'" "$work/far.out"; then fail "out of reach: no Failure in"$'\n'"$(cat "$work/far.out")"
elif ! grep -qE '^sim: object cube at \(480\.0, -110\.0, 620\.0\) mm, moved 0\.0 mm' "$work/far.out"; then fail "out of reach: the cube moved"$'\n'"$(cat "$work/far.out")"
elif ! grep -q '"from":"PlaceObject/Approach".*VisualServo: TCP of .RightArm. is' "$work/far.jsonl"; then fail "out of reach: the approach did not fail"
else echo "ok: out of the iCub's reach the clone fails on the approach"; fi
[[ $fails -eq 0 ]]
