#!/usr/bin/env bash
# Whole-process wall time of `scc run` on the counter loop of examples/CounterLoop:
# the default distributed run (Counter is a RemoteState of SccUtility, in an offerer process)
# for max=1, 10, 60 and 100, and --single-process for the same. The goal: max=100 at most
# 0.3 s more than max=1 over processes. Medians of hyperfine runs; the chart's own duration
# (what `scc run` prints) beside them.
#
#   bench/run/run_tail.sh [SCC]            (RUNS=10: runs per case)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
scc=${1:-$src/build/bin/scc}
runs=${RUNS:-10}
group=$src/examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

printf '%-16s %6s %12s %12s\n' mode max "wall (ms)" "chart (ms)"
for mode in distributed single-process; do
  flag=""
  [[ $mode == single-process ]] && flag="--single-process"
  for max in 1 10 60 100; do
    cmd="$scc run $flag $group CountTo -i max=$max"
    hyperfine -N -w 1 -r "$runs" --export-json "$work/h.json" "$cmd" >/dev/null 2>&1
    wall=$(python3 -c "import json;print(f\"{json.load(open('$work/h.json'))['results'][0]['median']*1000:.1f}\")")
    chart=$($cmd | sed -n 's/^duration: \([0-9.]*\) ms$/\1/p')
    printf '%-16s %6s %12s %12.1f\n' "$mode" "$max" "$wall" "$chart"
  done
done
