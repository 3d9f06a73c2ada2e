#!/usr/bin/env bash
# What scc run --monitor costs a fast chart: the XML-only counter loop of examples/CounterLoop
# (CountTo, N loops, one process), its own "duration:" line divided by N, median of R runs, in
# three ways side by side in the same minute: no monitor; --monitor with no page; --monitor
# with a page connected (curl reading the server-sent events from the start, --monitor-wait).
# Also the RSS of each (/usr/bin/time). Run by hand, not in CI.
#
# usage: bench/monitor/monitor-cost.sh [SCC] [N] [R]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
scc=${1:-$src/build/bin/scc}
n=${2:-1000000}
r=${3:-5}
group=$src/examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# One run: prints "ns_per_loop rss_kb".
one() {
  local mode=$1 out=$tmp/out err=$tmp/err
  case $mode in
    plain)
      /usr/bin/time -f "%M" -o "$tmp/rss" "$scc" run --single-process "$group" CountTo -i max=$n >"$out" 2>"$err" ;;
    monitor)
      /usr/bin/time -f "%M" -o "$tmp/rss" "$scc" run --single-process "$group" CountTo -i max=$n --monitor 0 >"$out" 2>"$err" ;;
    page)
      /usr/bin/time -f "%M" -o "$tmp/rss" "$scc" run --single-process "$group" CountTo -i max=$n --monitor 0 \
        --monitor-wait >"$out" 2>"$err" &
      local pid=$! url=""
      for _ in $(seq 100); do
        url=$(grep -o 'http://127.0.0.1:[0-9]*/' "$err" 2>/dev/null || true)
        [[ -n $url ]] && break
        sleep 0.05
      done
      curl -sN "${url}events" >"$tmp/events" 2>/dev/null &
      local curl=$!
      wait $pid
      kill $curl 2>/dev/null || true
      wait $curl 2>/dev/null || true ;;
  esac
  local ms
  ms=$(sed -n 's/^duration: \([0-9.]*\) ms$/\1/p' "$out")
  [[ -n $ms ]] || { cat "$out" "$err" >&2; exit 1; }
  echo "$(awk -v ms="$ms" -v n="$n" 'BEGIN { printf "%.1f", ms * 1e6 / n }') $(cat "$tmp/rss")"
}

median() { sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }

declare -A ns rss
for mode in plain monitor page; do ns[$mode]=""; rss[$mode]=""; done
for ((k = 0; k < r; k++)); do
  for mode in plain monitor page; do
    read -r t m < <(one $mode)
    ns[$mode]+="$t"$'\n'
    rss[$mode]+="$m"$'\n'
  done
done
base=$(printf '%s' "${ns[plain]}" | median)
echo "counter loop, N=$n, median of $r, $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg)"
echo
echo "| | ns/loop | vs no monitor | peak RSS |"
echo "|---|---:|---:|---:|"
for mode in plain monitor page; do
  t=$(printf '%s' "${ns[$mode]}" | median)
  m=$(printf '%s' "${rss[$mode]}" | median)
  label=$([[ $mode == plain ]] && echo "no monitor" || ([[ $mode == monitor ]] && echo "--monitor, no page" || echo "--monitor, a page connected"))
  echo "| $label | $t | $(awk -v a="$t" -v b="$base" 'BEGIN { printf "%.2fx", a / b }') | $((m / 1024)) MB |"
done
