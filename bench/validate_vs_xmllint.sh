#!/usr/bin/env bash
# Times `scc validate` against `xmllint --noout --schema` on the same generated packages, in one run.
#
#   bench/validate_vs_xmllint.sh [SCC]
#
# SCC is the scc binary (default: build-bench/bin/scc, then build/bin/scc). Environment:
#   RUNS=10 WARMUP=2   hyperfine runs and warm-up runs per command (RUNS >= 5)
#   SEED=1             generator seed
#   SIZES="1000 10000" states per package (the ratios below need exactly two sizes)
#   GROUPS_PER=100     groups per package
#   WORK=DIR           keep the packages and results here (default: a temp dir, removed at the end)
#   NO_HYPERFINE=1     use the /usr/bin/time loop (commands interleaved round by round) even if
#                      hyperfine is installed
# xmllint gets every file scc reads from the package: the state files (state.xsd), the group files
# (group.xsd) and the profiles file (profiles.xsd), each kind in one xmllint process (xargs splits
# the list only if it exceeds the system's command line limit; the count is printed). scc also
# reads its own SccUtility package (7 files) from its default package path.
# Prints a table: medians, scc/xmllint at each size, scc(large)/scc(small), peak RSS.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
scc=${1:-}
if [[ -z $scc ]]; then
  for c in "$root/build-bench/bin/scc" "$root/build/bin/scc"; do
    [[ -x $c ]] && { scc=$c; break; }
  done
fi
[[ -n $scc && -x $scc ]] || { echo "no scc binary; build it or pass its path" >&2; exit 2; }
scc=$(cd "$(dirname "$scc")" && pwd)/$(basename "$scc")
RUNS=${RUNS:-10}
WARMUP=${WARMUP:-2}
SEED=${SEED:-1}
SIZES=${SIZES:-"1000 10000"}
GROUPS_PER=${GROUPS_PER:-100}
(( RUNS >= 5 )) || { echo "RUNS must be at least 5" >&2; exit 2; }
command -v xmllint >/dev/null || { echo "xmllint not found (apt-get install libxml2-utils)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "/usr/bin/time not found (apt-get install time)" >&2; exit 2; }

if [[ -n ${WORK:-} ]]; then
  mkdir -p "$WORK"
  work=$(cd "$WORK" && pwd)
else
  work=$(mktemp -d "${TMPDIR:-/tmp}/scc-bench.XXXXXX")
  trap 'rm -rf "$work"' EXIT
fi
schemas="$root/schemas"
# xargs packs as many files into one xmllint command line as the system allows.
xargs_max=$(xargs --show-limits </dev/null 2>&1 | awk '/actually use/ {print $NF}')
xargs_max=$(( ${xargs_max:-131072} - 4096 ))

use_hyperfine=0
if [[ -z ${NO_HYPERFINE:-} ]] && command -v hyperfine >/dev/null; then use_hyperfine=1; fi

echo "scc:      $scc ($("$scc" --version 2>&1 | head -1))"
echo "xmllint:  $(xmllint --version 2>&1 | head -1)"
echo "machine:  $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(. /etc/os-release && echo "$PRETTY_NAME")"
echo "work dir: $work"
echo "load:     $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at start"
echo

names=()
for n in $SIZES; do
  tag=$(( n / 1000 ))k
  (( n % 1000 == 0 )) || tag=$n
  dir="$work/pkg-$tag"
  rm -rf "$dir"
  echo "== generating $n states in $GROUPS_PER groups (seed $SEED)"
  python3 "$here/gen_package.py" --states "$n" --groups "$GROUPS_PER" --seed "$SEED" "$dir"
  # File lists, relative to $dir so that command lines stay short.
  (cd "$dir" && find . -path '*/statecharts/*' -name '*.xml' -print0 | sort -z > "$work/states-$tag.lst")
  (cd "$dir" && find . -name '*.scgxml' -print0 | sort -z > "$work/groups-$tag.lst")
  (cd "$dir" && find . -name 'StatechartProfiles-*.xml' -print0 | sort -z > "$work/profiles-$tag.lst")
  cat > "$work/xmllint-$tag.sh" <<EOF
#!/bin/sh
# all files of a kind on one xmllint command line (xargs splits only if the list is too long)
cd "$dir" || exit 2
xargs -0 -s $xargs_max xmllint --noout --schema "$schemas/state.xsd" < "$work/states-$tag.lst" || exit 1
xargs -0 -s $xargs_max xmllint --noout --schema "$schemas/group.xsd" < "$work/groups-$tag.lst" || exit 1
xargs -0 -s $xargs_max xmllint --noout --schema "$schemas/profiles.xsd" < "$work/profiles-$tag.lst" || exit 1
EOF
  chmod +x "$work/xmllint-$tag.sh"
  calls=0
  for kind in states groups profiles; do
    c=$(xargs -0 -s "$xargs_max" sh -c 'echo x' _ < "$work/$kind-$tag.lst" | wc -l)
    calls=$(( calls + c ))
  done
  echo "  xmllint: $(tr -cd '\0' < "$work/states-$tag.lst" | wc -c) state files, $(tr -cd '\0' < "$work/groups-$tag.lst" | wc -c) group files, $(tr -cd '\0' < "$work/profiles-$tag.lst" | wc -c) profiles file(s) in $calls xmllint process(es)"
  echo "$calls" > "$work/xmllint-calls-$tag"

  # Both must accept the package before they are timed.
  out=$("$scc" validate "$dir" 2>&1) || { echo "scc validate failed on $dir:"; echo "$out" | head -20; exit 1; }
  [[ -z $out ]] || { echo "scc validate reported diagnostics on $dir:"; echo "$out" | head -20; exit 1; }
  if ! lint=$("$work/xmllint-$tag.sh" 2>&1); then
    echo "xmllint rejected files in $dir:"; echo "$lint" | grep -v ' validates$' | head -20; exit 1
  fi
  names+=("$tag")
done
echo

results="$work/results.tsv"
: > "$results"
if (( use_hyperfine )); then
  args=()
  for tag in "${names[@]}"; do
    args+=(-n "scc $tag" "$scc validate $work/pkg-$tag" -n "xmllint $tag" "$work/xmllint-$tag.sh")
  done
  echo "== hyperfine: $WARMUP warm-up + $RUNS runs per command"
  hyperfine --style basic --warmup "$WARMUP" --runs "$RUNS" --export-json "$work/hyperfine.json" "${args[@]}"
  python3 - "$work/hyperfine.json" >> "$results" <<'EOF'
import json, sys
for r in json.load(open(sys.argv[1]))["results"]:
    print(f"{r['command']}\t{r['median']}\t{min(r['times'])}\t{max(r['times'])}\t{len(r['times'])}\t"
          f"{r['user'] + r['system']}")
EOF
else
  # Round robin: every round runs each command once, so that a change in the machine's load
  # affects all commands alike.
  echo "== /usr/bin/time loop: $WARMUP warm-up + $RUNS rounds, the commands interleaved"
  : > "$work/times.txt"
  for (( i = 0; i < WARMUP + RUNS; i++ )); do
    for tag in "${names[@]}"; do
      for which in scc xmllint; do
        if [[ $which == scc ]]; then cmd=("$scc" validate "$work/pkg-$tag"); else cmd=("$work/xmllint-$tag.sh"); fi
        /usr/bin/time -f '%e %U %S' -o "$work/t.out" "${cmd[@]}" >/dev/null 2>&1
        (( i < WARMUP )) || echo "$which $tag $(cat "$work/t.out")" >> "$work/times.txt"
      done
    done
  done
  python3 - "$work/times.txt" >> "$results" <<'EOF'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    which, tag, wall, user, system = line.split()
    runs.setdefault(f"{which} {tag}", []).append((float(wall), float(user) + float(system)))
for name, r in runs.items():
    t = [w for w, _ in r]
    print(f"{name}\t{statistics.median(t)}\t{min(t)}\t{max(t)}\t{len(t)}\t{statistics.mean(c for _, c in r)}")
EOF
fi

# Peak memory: one more run of each under /usr/bin/time -v.
for tag in "${names[@]}"; do
  /usr/bin/time -v "$scc" validate "$work/pkg-$tag" 2> "$work/time-scc-$tag.txt" >/dev/null
  /usr/bin/time -v "$work/xmllint-$tag.sh" 2> "$work/time-xmllint-$tag.txt" >/dev/null
  for which in scc xmllint; do
    rss=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2}' "$work/time-$which-$tag.txt")
    printf 'rss %s %s\t%s\n' "$which" "$tag" "$rss" >> "$results"
  done
done
for tag in "${names[@]}"; do
  printf 'bytes %s\t%s\n' "$tag" "$(du -sb "$work/pkg-$tag" | cut -f1)" >> "$results"
  printf 'calls %s\t%s\n' "$tag" "$(cat "$work/xmllint-calls-$tag")" >> "$results"
done

echo
echo "load:     $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min) at the end; date: $(date -u +%Y-%m-%dT%H:%MZ)"
python3 - "$results" "${names[@]}" <<'EOF'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
tags = sys.argv[2:]
t = {r[0]: [float(x) for x in r[1:]] for r in rows if not r[0].startswith(("rss ", "bytes ", "calls "))}
rss = {r[0][4:]: int(r[1]) for r in rows if r[0].startswith("rss ")}
size = {r[0][6:]: int(r[1]) for r in rows if r[0].startswith("bytes ")}
calls = {r[0][6:]: int(r[1]) for r in rows if r[0].startswith("calls ")}
print(f"{'package':<8} {'MB':>6} {'scc median':>11} {'xmllint median':>15} {'scc/xmllint':>12} "
      f"{'CPU scc/xmllint':>16} {'scc peak RSS':>13} {'xmllint RSS':>12}")
for tag in tags:
    s, x = t[f"scc {tag}"], t[f"xmllint {tag}"]
    print(f"{tag:<8} {size[tag] / 1e6:>6.1f} {s[0]:>10.3f}s {x[0]:>14.3f}s {s[0] / x[0]:>11.2f}x "
          f"{s[4]:>6.3f}/{x[4]:.3f}s {rss[f'scc {tag}'] / 1024:>10.1f} MB {rss[f'xmllint {tag}'] / 1024:>9.1f} MB")
if len(tags) == 2:
    a, b = tags
    s_ratio = t[f"scc {b}"][0] / t[f"scc {a}"][0]
    x_ratio = t[f"xmllint {b}"][0] / t[f"xmllint {a}"][0]
    print(f"scc({b})/scc({a}) = {s_ratio:.2f}x   xmllint({b})/xmllint({a}) = {x_ratio:.2f}x")
    ok = lambda c: "met" if c else "MISSED"
    print(f"goals: scc within 2x of xmllint at {b}: {ok(t[f'scc {b}'][0] / t[f'xmllint {b}'][0] <= 2)}; "
          f"scc({b}) <= 11 x scc({a}): {ok(s_ratio <= 11)}")
print("(CPU = mean user+system time per run; min/max wall per command: " + ", ".join(f"{k} {v[1]:.3f}-{v[2]:.3f}s n={int(v[3])}" for k, v in t.items()) + ")")
print("(xmllint processes per run: " + ", ".join(f"{k} {v}" for k, v in calls.items()) + ")")
EOF
