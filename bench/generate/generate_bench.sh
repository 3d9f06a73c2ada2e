#!/usr/bin/env bash
# scc generate on the 10k-state synthetic package: the time to generate (goal < 2 s), and the
# compile time a generated header adds per state with g++ -O2 (goal < 50 ms).
#
#   bench/generate/generate_bench.sh [SCC] [STATES]      (RUNS=7: hyperfine runs)
#
# The compile cost is measured as a difference in one run: a translation unit with the
# runtime's generated-code header only, against one that also includes K generated headers
# (with a user class and an explicit instantiation of every accessor for each), divided by K.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
scc=${1:-$src/build/bin/scc}
states=${2:-10000}
K=${K:-50}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

python3 "$src/bench/gen_package.py" --states "$states" --groups 100 --seed 1 "$work/pkg" >/dev/null
mapfile -t groups < <(find "$work/pkg" -name '*.scgxml' | sort)
echo "package: $states states in ${#groups[@]} groups"

command -v hyperfine >/dev/null || { echo "generate_bench: needs hyperfine (apt-get install hyperfine)"; exit 1; }
# A fresh generation each run: the output folder is removed before it (--prepare, not timed).
# BASELINE=/path/to/older/scc times that binary too, right after this one in the same hyperfine
# call, for a ratio measured under the same conditions (run it on a quiet machine).
commands=("$scc generate --no-caret -o $work/gen ${groups[*]} 2>/dev/null")
[[ -n "${BASELINE:-}" ]] && commands+=("$BASELINE generate --no-caret -o $work/gen ${groups[*]} 2>/dev/null")
hyperfine --warmup 1 --runs "${RUNS:-7}" --export-json "$work/gen.json" --prepare "rm -rf $work/gen" \
  "${commands[@]}" >/dev/null
read -r median base < <(python3 -c "
import json, statistics
r = json.load(open('$work/gen.json'))['results']
m = [statistics.median(x['times']) for x in r]
print(f'{m[0]:.3f}', f'{m[1]:.3f}' if len(m) > 1 else '-')")
if [[ "$base" != "-" ]]; then
  python3 -c "print(f'baseline $BASELINE: median $base s; this scc is {$base / $median:.2f}x faster')"
fi
rm -rf "$work/gen"
"$scc" generate --no-caret -o "$work/gen" "${groups[@]}" 2>/dev/null
files=$(find "$work/gen" -name '*.generated.h' | wc -l)
echo "scc generate: median ${median} s for $files state headers (goal < 2 s)"
/usr/bin/time -f "peak RSS %M kB" "$scc" generate --no-caret -o "$work/gen3" "${groups[@]}" 2>&1 >/dev/null | tail -1

# Compile cost per generated header.
eigen=$(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)
flags="-std=c++20 -O2 -I$src $eigen"
mapfile -t headers < <(find "$work/gen" -name '*.generated.h' ! -name '*StatechartContext*' | sort | head -n "$K")
{
  echo '#include <scc/runtime/GeneratedState.h>'
} > "$work/base.cpp"
{
  echo '#include <scc/runtime/GeneratedState.h>'
  for h in "${headers[@]}"; do
    group=$(basename "$(dirname "$h")"); state=$(basename "$h" .generated.h)
    echo "#include \"$h\""
    echo "namespace $group { struct ${state}Impl final : ${state}GeneratedBase<${state}Impl> {}; }"
    echo "template class $group::${state}GeneratedBase<$group::${state}Impl>;"
  done
} > "$work/many.cpp"
# The same, with every accessor of every header called once (the cost when user code uses
# all of them; unused inline accessors cost nothing).
{
  echo '#include <scc/runtime/GeneratedState.h>'
  for h in "${headers[@]}"; do
    group=$(basename "$(dirname "$h")"); state=$(basename "$h" .generated.h)
    echo "#include \"$h\""
    echo "namespace $group { struct ${state}Impl final : ${state}GeneratedBase<${state}Impl> { void onEnter() override {"
    python3 - "$h" <<'PY'
import re, sys
table = None
for line in open(sys.argv[1]):
    for pattern, name in ((r'^class \w+Inputs \{', 'in'), (r'^class \w+Locals \{', 'local'), (r'^class \w+Outputs \{', 'out')):
        if re.match(pattern, line):
            table = name
    m = re.search(r'\[\[nodiscard\]\] .* (get\w+)\(\) const', line)
    if m and table:
        print(f"  (void){table}.{m.group(1)}();")
PY
    echo "} }; }"
  done
} > "$work/used.cpp"
incs=$(for d in $(find "$work/gen" -mindepth 1 -maxdepth 1 -type d); do echo -n " -I$d"; done)
measure() {  # median of 5 compiles, in ms
  for i in 1 2 3 4 5; do
    s=$(date +%s%N); g++ $flags $incs -c "$1" -o /dev/null; e=$(date +%s%N)
    echo $(( (e - s) / 1000000 ))
  done | sort -n | sed -n 3p
}
base=$(measure "$work/base.cpp")
many=$(measure "$work/many.cpp")
used=$(measure "$work/used.cpp")
echo "g++ -O2: runtime header alone ${base} ms, with $K generated headers ${many} ms, with every getter used ${used} ms"
python3 -c "print(f'compile cost per generated header: {($many - $base) / $K:.1f} ms, {($used - $base) / $K:.1f} ms with every getter used (goal < 50 ms)')"
