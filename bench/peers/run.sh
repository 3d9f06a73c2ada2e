#!/usr/bin/env bash
# scc against peer statechart libraries on the same three charts (bench/HISTORY.md, "Peers"):
#   1 counter loop    scc: examples/CounterLoop CountTo
#   2 flat 5 states   scc: bench/peers/charts PeersGroup Flat5
#   3 three levels    scc: bench/peers/charts PeersGroup Deep3
# Builds the peers (bench/peers/CMakeLists.txt) into bench/peers/build, runs scc and every peer
# R times, round by round (so that a change of load hits all of them alike), and prints one
# Markdown table per chart: median ns per loop, the ratio to scc, median peak RSS.
#
#   bash bench/peers/run.sh [--scc PATH_TO_SCC] [--loops N] [--repeat R] [--slow-loops M]
#
# --loops N       loops (charts 1 and 3) or events (chart 2) per run, default 1000000
# --repeat R      runs of each implementation, default 5
# --slow-loops M  loops for Qt's ecmascript datamodel, whose time per loop is ~20-80 us and does
#                 not depend on N; default min(N, 100000)
# Needs cmake, a C++ compiler, Boost headers, /usr/bin/time (package time); Qt 6 SCXML
# (qt6-scxml-dev) for the Qt rows, which are left out without it.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
scc="$root/build-release/bin/scc"
loops=1000000
repeat=5
slow=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --scc) scc=$2; shift 2 ;;
    --loops) loops=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --slow-loops) slow=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -n "$slow" ]] || slow=$(( loops < 100000 ? loops : 100000 ))
for v in "$loops" "$repeat" "$slow"; do
  [[ "$v" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: counts must be positive integers" >&2; exit 2; }
done
# What the peers need, installed as scripts/install-deps.sh installs scc's own (Debian 12, root);
# not part of install-deps.sh: scc's build and tests need none of it.
need=()
for p in libboost-dev qt6-scxml-dev time; do
  dpkg -s "$p" > /dev/null 2>&1 || need+=("$p")
done
if [[ ${#need[@]} -gt 0 && $(id -u) == 0 ]] && command -v apt-get > /dev/null; then
  echo "run.sh: installing ${need[*]}" >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${need[@]}" > /dev/null
fi
[[ -x "$scc" ]] || { echo "run.sh: no scc at $scc (--scc PATH)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "run.sh: /usr/bin/time is missing (apt-get install time)" >&2; exit 2; }

# ---- build the peers (Release; two jobs at most: the machine may be shared) -------------------
build="$here/build"
generator=()
if command -v ninja > /dev/null; then generator=(-G Ninja); fi
mkdir -p "$build"
log="$build/build.log"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release > "$log" 2>&1 ||
    { cat "$log" >&2; exit 1; }
fi
cmake --build "$build" -j 2 > "$log" 2>&1 || { cat "$log" >&2; exit 1; }

# ---- what runs --------------------------------------------------------------------------------
groups_counter="$root/examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml"
groups_peers="$here/charts/PeersBench/source/PeersBench/statecharts/PeersGroup/PeersGroup.scgxml"
declare -A scc_group=([counter]=$groups_counter [flat]=$groups_peers [deep]=$groups_peers)
declare -A scc_state=([counter]=CountTo [flat]=Flat5 [deep]=Deep3)
declare -A title=(
  [counter]="Chart 1: counter loop (N loops of a state re-entering itself)"
  [flat]="Chart 2: flat, 5 states / 12 transitions (N events)"
  [deep]="Chart 3: three levels, an int mapped down and up on every loop (N loops)")
# label|program|mode|loops
peers=(
  "Boost.Statechart, queued (post_event)|statechart|queued|$loops"
  "Boost.Statechart, direct (process_event)|statechart|direct|$loops"
  "Boost.MSM, queued (enqueue_event)|msm|queued|$loops"
  "Boost.MSM, direct (process_event)|msm|direct|$loops"
  "Qt SCXML, C++ datamodel (internal queue)|qt|cpp|$loops"
  "Qt SCXML, null datamodel (slots, submitEvent)|qt|null|$loops"
  "Qt SCXML, ecmascript datamodel (internal queue)|qt|ecma|$slow")

results=$(mktemp)
tmp=$(mktemp -d)
trap 'rm -rf "$results" "$tmp"' EXIT

fail() {
  echo "run.sh: $1 failed:" >&2
  cat "$tmp/out" "$tmp/err" >&2
  exit 1
}

# One run: appends "chart<TAB>label<TAB>ns<TAB>rssKB<TAB>loops" to $results.
run_scc() {
  local chart=$1
  /usr/bin/time -o "$tmp/rss" -f %M "$scc" run --single-process "${scc_group[$chart]}" \
    "${scc_state[$chart]}" -i "max=$loops" > "$tmp/out" 2> "$tmp/err" || fail "scc $chart"
  # The chart must have counted to N, as the peers must.
  grep -qx "output count = $loops" "$tmp/out" || fail "scc $chart (count)"
  local ms
  ms=$(sed -n 's/^duration: \([0-9.e+-]*\) ms$/\1/p' "$tmp/out")
  [[ -n "$ms" ]] || fail "scc $chart (no duration)"
  printf '%s\tscc (run --single-process)\t%s\t%s\t%s\n' "$chart" \
    "$(awk -v ms="$ms" -v n="$loops" 'BEGIN { printf "%.3f", ms * 1e6 / n }')" \
    "$(tail -n 1 "$tmp/rss")" "$loops" >> "$results"
}

run_peer() {
  local chart=$1 label=$2 program=$3 mode=$4 n=$5
  local bin="$build/peers_${program}_${chart}"
  /usr/bin/time -o "$tmp/rss" -f %M "$bin" "$mode" "$n" > "$tmp/out" 2> "$tmp/err" ||
    fail "$label, chart $chart"
  local ns
  ns=$(sed -n 's/^ns_per_loop=//p' "$tmp/out")
  [[ -n "$ns" ]] || fail "$label, chart $chart (no ns_per_loop)"
  printf '%s\t%s\t%s\t%s\t%s\n' "$chart" "$label" "$ns" "$(tail -n 1 "$tmp/rss")" "$n" >> "$results"
}

have() { [[ -x "$build/peers_${1}_counter" ]]; }
have qt || echo "run.sh: the Qt peers were not built (no Qt 6 SCXML): their rows are left out" >&2

# The scc binary and its runtime, to notice a rebuild during the run (the tree may be shared).
stamp() {
  { stat -c '%Y' "$scc" "$(dirname "$scc")/../runtime/libscc_runtime.so" 2> /dev/null || true; } |
    tr '\n' ' '
}
stamp_before=$(stamp)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u '+%Y-%m-%d %H:%M UTC')
for ((r = 1; r <= repeat; r++)); do
  echo "run.sh: round $r of $repeat" >&2
  for chart in counter flat deep; do
    run_scc "$chart"
    for p in "${peers[@]}"; do
      IFS='|' read -r label program mode n <<< "$p"
      have "$program" || continue
      run_peer "$chart" "$label" "$program" "$mode" "$n"
    done
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
if [[ "$(stamp)" != "$stamp_before" ]]; then
  echo "run.sh: WARNING: scc was rebuilt during the run; the scc rows mix two binaries" >&2
fi

# ---- tables -----------------------------------------------------------------------------------
commit=$(git -C "$root" rev-parse --short HEAD 2> /dev/null || echo unknown)
dirty=""
if [[ -n "$(git -C "$root" status --porcelain -- scc 2> /dev/null)" ]]; then
  dirty=" + uncommitted changes in scc/"
fi
built=$(date -u -r "$scc" '+%Y-%m-%d %H:%M UTC')
echo "$started, scc: HEAD $commit$dirty, binary built $built; N=$loops, $repeat runs each," \
  "medians; load average before $load_before, after $load_after; $(nproc) cores"
for chart in counter flat deep; do
  echo
  echo "**${title[$chart]}**"
  echo
  echo "| implementation | ns/loop | vs scc | peak RSS MB |"
  echo "|---|---:|---|---:|"
  # Medians per implementation, in the order of first appearance; ratios against scc's median.
  awk -F'\t' -v chart="$chart" -v N="$loops" '
    function median(list,   a, k, i, j, t) {
      k = split(list, a, " ")
      for (i = 2; i <= k; i++) {  # insertion sort: a handful of values
        t = a[i] + 0
        for (j = i - 1; j >= 1 && a[j] + 0 > t; j--) a[j + 1] = a[j]
        a[j + 1] = t
      }
      return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2
    }
    $1 == chart {
      if (!($2 in ns)) order[++count] = $2
      ns[$2] = ns[$2] " " $3
      rss[$2] = rss[$2] " " $4
      loops[$2] = $5
    }
    END {
      base = median(ns[order[1]])
      for (i = 1; i <= count; i++) {
        name = order[i]
        m = median(ns[name])
        mb = median(rss[name]) / 1024
        if (i == 1) ratio = "(baseline)"
        else if (m <= base) ratio = sprintf("%.1fx faster", base / m)
        else ratio = sprintf("%.1fx slower", m / base)
        if (loops[name] != N) name = name sprintf(", N=%d", loops[name])
        printf "| %s | %.1f | %s | %.1f |\n", name, m, ratio, mb
      }
    }' "$results"
done
