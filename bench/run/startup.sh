#!/usr/bin/env bash
# Whole-process start-up of `scc run --single-process` on a chart of 10, 100 and 1000 states
# (goal: under 50 ms for 1000 states): bench/gen_package.py writes one group of N states; the
# run starts the group's largest composite state, whose first entry ends the run at once (a
# required input is not given), so the wall time is the start-up up to the first onEnter plus
# the process's exit.
# Beside it, the same process doing less: `scc --version` (loading the executable) and
# `scc validate GROUP` (reading and checking the group, which scc run does first).
#
#   bench/run/startup.sh [SCC]            (RUNS=10: runs per case; needs hyperfine)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
scc=${1:-$src/build-release/bin/scc}
runs=${RUNS:-10}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median_ms() {  # hyperfine's median of a command, in ms
  hyperfine -N -i -w 1 -r "$runs" --export-json "$work/h.json" "$1" >/dev/null 2>&1
  python3 -c "import json;print(f\"{json.load(open('$work/h.json'))['results'][0]['median']*1000:.1f}\")"
}

printf '%-8s %10s %14s %16s %16s\n' states "XML (MB)" "--version (ms)" "validate (ms)" "run (ms)"
for n in 10 100 1000; do
  python3 "$src/bench/gen_package.py" --states "$n" --groups 1 --seed 1 --quiet "$work/p$n"
  group=$(find "$work/p$n" -name '*.scgxml' | head -1)
  dir=$(dirname "$group")
  # The composite state with the most substates: the chart that reaches furthest.
  top=$(for f in "$dir"/*.xml; do
          echo "$(grep -c '<LocalState\|<RemoteState' "$f") $(basename "$f" .xml)"
        done | sort -rn | head -1 | cut -d' ' -f2)
  mb=$(du -sm "$dir" | cut -f1)
  printf '%-8s %10s %14s %16s %16s\n' "$n" "$mb" "$(median_ms "$scc --version")" \
    "$(median_ms "$scc validate $group")" "$(median_ms "$scc run --single-process $group $top")"
done
