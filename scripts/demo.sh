#!/usr/bin/env bash
# The demo on a fresh Debian 12 machine: installs the packages, builds scc, and shows it at work
# on the shipped examples.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
bash scripts/install-deps.sh --demo
# Only what the demo runs, in Release: scc, its offerer, the simulation and the example plugins
# (no tests, benchmarks or Clang tooling). scripts/test.sh builds the same tree, and the rest
# into ./build.
bash scripts/build.sh --dir build-release -DCMAKE_BUILD_TYPE=Release -DSCC_BUILD_TESTS=OFF -DSCC_BUILD_BENCH=OFF \
  -DSCC_WITH_TOOLING=OFF
scc=build-release/bin/scc
ex=examples
say() { printf '\n\033[1m== %s\033[0m\n' "$*"; }

say "scc validate: the shipped example packages are clean"
# Waving and Planning use the skills of RobotSkills through RemoteStates: it is on their package path.
for d in $ex/*/; do
  [[ "$d" == */broken/ || ! -d "$d/source" ]] && continue
  $scc validate -P $ex/RobotSkills "$d"
  echo "$d: no diagnostics"
done

say "scc validate on a broken example: compiler-style diagnostics"
$scc validate $ex/broken || true

say "scc run: the paper's counter loop, no C++ (a Counter substate looping on itself)"
$scc run $ex/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml CountTo -i max=5

say "scc run: one chart, two profiles (TableHeight 900 mm in simulation, 800 mm on the real robot)"
for p in TableHeightSimulation TableHeightReal; do
  $scc run --profile $p $ex/TableHeight/source/TableHeight/statecharts/TableHeightGroup/TableHeightGroup.scgxml ApproachTable
done

say "scc run: a state with C++ user code, built with scc_add_statechart_group"
$scc run --plugin-path build-release/examples/plugins \
  $ex/Statistics/source/Statistics/statecharts/StatisticsGroup/StatisticsGroup.scgxml Describe -i 'values=[3, 1, 4, 1, 5]'

say "scc run on a simulated robot: the YouBot picks the cube from the table and places it elsewhere"
# ODE at 1 kHz, as fast as the machine allows; the chart (examples/RobotSkills) is made of skill
# states (MoveJoints, OpenHand, CloseHand) whose user code talks to the simulated units.
$scc run --scene $ex/robots/youbot-table.scene.json --sim-speed max --plugin-path build-release/examples/plugins \
  $ex/RobotSkills/source/RobotSkills/statecharts/PickAndPlaceGroup/PickAndPlaceGroup.scgxml PickAndPlace

say "done in $((SECONDS - start)) s (packages, build and demo)"
