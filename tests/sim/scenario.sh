#!/usr/bin/env bash
# ArmarX scenario files (scc run --scenario FILE.scx): the shipped WavingSim scenario starts the
# ARMAR-like robot named in its KinematicUnitSimulation config and the waving chart ends in
# Success; --robot overrides the scenario's robot; a scenario without KinematicUnitObserver makes
# the state that needs it fail naming the proxy; an unknown application, a broken file and a
# scenario without a robot are errors naming the file (and line).
# Usage: scenario.sh SCC SOURCE_DIR PLUGIN_DIR
set -euo pipefail
scc=$1 src=$2 plugins=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
group=$src/examples/Waving/source/Waving/statecharts/WavingGroup/WavingGroup.scgxml
scenario=$src/examples/Waving/scenarios/WavingSim/WavingSim.scx
run=(--sim-speed max --plugin-path "$plugins" --package-path "$src/examples/RobotSkills" --timeout-ms 120000)
fails=0
fail() { echo "FAIL: $*" >&2; fails=$((fails + 1)); }
# expect NAME STATUS PATTERN... -- scc run arguments: the exit status and lines of the output.
expect() {
  local name=$1 status=$2 patterns=() out rc=0
  shift 2
  while [[ $1 != -- ]]; do patterns+=("$1"); shift; done
  shift
  out=$("$scc" run "${run[@]}" "$@" 2>&1) || rc=$?
  if [[ $rc -ne $status ]]; then fail "$name: exit status $rc, expected $status"$'\n'"$out"; return; fi
  for pattern in "${patterns[@]}"; do
    if ! grep -qE -- "$pattern" <<<"$out"; then fail "$name: no line matching '$pattern' in"$'\n'"$out"; return; fi
  done
  echo "ok: $name"
}

expect "the scenario's robot and components" 0 \
  '^sim: robot armar ' \
  '^sim: scenario WavingSim: XMLRemoteStateOfferer, ConditionHandler, SystemObserver, KinematicUnitSimulation, KinematicUnitObserver$' \
  '^end state: Success$' '^output waved = 3$' -- \
  --scenario "$scenario" --profile ArmarSimulation "$group" Waving
expect "--robot overrides the scenario's robot" 0 '^sim: robot youbot ' -- \
  --scenario "$scenario" --robot "$src/examples/robots/youbot.urdf" --profile YouBotSimulation "$group" Waving

mkdir -p "$tmp/s/config"
cp "$src/examples/Waving/scenarios/WavingSim/config/KinematicUnitSimulation.cfg" "$tmp/s/config/"
sed -i "s|= .*|= $src/examples/robots/armar.urdf|" "$tmp/s/config/KinematicUnitSimulation.cfg"
grep -v 'KinematicUnitObserver' "$scenario" >"$tmp/s/NoObserver.scx"
expect "a component the scenario does not start" 3 "kinematicUnitObserver" -- \
  --scenario "$tmp/s/NoObserver.scx" --profile ArmarSimulation "$group" Waving
sed 's/name="KinematicUnitObserver"/name="KinematicUnitObservr"/' "$scenario" >"$tmp/s/Typo.scx"
expect "an unknown application" 2 "Typo\.scx:7: application 'KinematicUnitObservr' has no simulated counterpart.*KinematicUnitObserver" -- \
  --scenario "$tmp/s/Typo.scx" --profile ArmarSimulation "$group" Waving
printf '<?xml version="1.0"?>\n<scenario name="Broken">\n<application name="KinematicUnitSimulation"\n</scenario>\n' >"$tmp/s/Broken.scx"
expect "a broken file" 2 "Broken\.scx:[0-9]+: " -- \
  --scenario "$tmp/s/Broken.scx" --profile ArmarSimulation "$group" Waving
mkdir -p "$tmp/norobot"
cp "$scenario" "$tmp/norobot/"
expect "a scenario without a robot" 2 "WavingSim\.scx: names no robot: give --scene or --robot" -- \
  --scenario "$tmp/norobot/WavingSim.scx" --profile ArmarSimulation "$group" Waving
[[ $fails -eq 0 ]]
