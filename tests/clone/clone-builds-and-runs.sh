#!/usr/bin/env bash
# Clones a group with C++ user code (examples/Statistics), builds the original and the clone
# with scc_add_statechart_group, runs the same state of both and requires the same result.
# usage: clone-builds-and-runs.sh SCC RUNTIME_LIBRARY SOURCE_DIR
set -euo pipefail
scc=$1 runtime=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SCC_PACKAGE_PATH=
original=$src/examples/Statistics/source/Statistics/statecharts/StatisticsGroup/StatisticsGroup.scgxml
"$scc" clone --prefix ICub --into "$work/ICubStatistics" "$original"
clone=$work/ICubStatistics/source/ICubStatistics/statecharts/ICubStatisticsGroup/ICubStatisticsGroup.scgxml
cmake -S "$src/tests/clone/project" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DSCC_EXECUTABLE="$scc" -DSCC_RUNTIME_LIBRARY="$runtime" -DSCC_SOURCE_DIR="$src" \
  -DORIGINAL_GROUP="$original" -DCLONE_GROUP="$clone" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
mask() { sed -E 's/^duration: .*/duration: (masked)/'; }
a=$("$scc" run --plugin-path "$work/build/original" "$original" Describe -i 'values=[2.5, 4, -1]' | mask)
b=$("$scc" run --plugin-path "$work/build/clone" "$clone" Describe -i 'values=[2.5, 4, -1]' | mask)
echo "original: $a"
echo "clone:    $b"
grep -qx 'output summary = "3 values, mean 1.83333, maximum 4"' <<<"$b" || { echo "FAIL: the clone's user code did not run"; exit 1; }
[[ "$a" == "$b" ]] || { echo "FAIL: the clone ran with another result"; exit 1; }
echo ok
