#!/usr/bin/env bash
# scc clone of the whole synthetic package with its C++ user code (one <State>.h/.cpp per state,
# gen_package.py --user-code): every group is cloned under a prefix into a new package, the XML
# rewritten and every C++ file rewritten with Clang (goal: < 30 s at 10k states). Also
# the same clone without user code, to separate the XML part from the Clang part.
#
#   bench/clone/clone_bench.sh [SCC] [STATES] [GROUPS]     (RUNS=3: runs per case, median)
#
# KEEP=DIR keeps the last clone with C++ of the run in DIR/into (the UUIDs are seeded, so two
# scc binaries' clones can be compared with diff -r).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
scc=${1:-$src/build/bin/scc}
states=${2:-10000}
groups=${3:-100}
runs=${RUNS:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 "$src/bench/gen_package.py" --states "$states" --groups "$groups" --seed 1 --quiet "$work/xml"
python3 "$src/bench/gen_package.py" --states "$states" --groups "$groups" --seed 1 --quiet --user-code "$work/code"
echo "package: $states states in $groups groups ($(find "$work/code" -name '*.cpp' | wc -l) .cpp files)"

# One clone: all groups of the package (the closure of every group is the package itself).
clone_once() {  # PACKAGE_DIR -> seconds
  local pkg=$1 into=$work/into
  rm -rf "$into"
  mapfile -t files < <(find "$pkg" -name '*.scgxml' | sort)
  local start end
  start=$(date +%s.%N)
  "$scc" clone --prefix Bench --no-caret --uuid-seed 1 --into "$into" "${files[@]}" >"$work/clone.log" 2>&1 ||
    { tail -20 "$work/clone.log"; exit 1; }
  end=$(date +%s.%N)
  python3 -c "print(f'{$end - $start:.3f}')"
}

median() { python3 -c "import statistics,sys;print(f'{statistics.median(map(float,sys.argv[1:])):.3f}')" "$@"; }

for kind in xml code; do
  times=()
  for ((i = 0; i < runs; ++i)); do times+=("$(clone_once "$work/$kind")"); done
  echo "clone ($kind): median $(median "${times[@]}") s of ${times[*]} s; $(tail -1 "$work/clone.log")"
done
if [[ -n ${KEEP:-} ]]; then
  rm -rf "$KEEP/into" && mkdir -p "$KEEP" && cp -r "$work/into" "$KEEP/into"
fi
