#!/usr/bin/env bash
# A short run of every fuzz target, for the test command: builds them in BUILD_DIR with clang 19
# (configuring it first if it is not configured yet), then runs each over its corpus in
# tests/fuzz/corpus/<target> and ~2,000 inputs mutated from it (a fixed seed, so a failure
# repeats). Fails on any crash, sanitizer report or violated property; exit 77 (skipped) where
# clang 19 is missing. See README.md.
#
#   tests/fuzz/smoke.sh BUILD_DIR [RUNS]
#
# SCC_FUZZ_JOBS: build jobs (default 1). Uses ccache when it is installed.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build=${1:?usage: smoke.sh BUILD_DIR [RUNS]}
runs=${2:-2000}
targets=(fuzz_read_validate fuzz_values fuzz_conditions fuzz_profiles fuzz_ice_params fuzz_offerer)

if ! command -v clang++-19 >/dev/null || ! command -v clang-19 >/dev/null; then
  echo "smoke.sh: clang 19 is not installed; skipped" >&2
  exit 77
fi
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  args=(-S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCC_BUILD_FUZZ=ON
        -DSCC_BUILD_TESTS=OFF -DSCC_BUILD_BENCH=OFF -DSCC_WITH_SIM=OFF -DSCC_WITH_TOOLING=OFF
        -DSCC_WITH_MIMALLOC=OFF -DCMAKE_CXX_COMPILER=clang++-19 -DCMAKE_C_COMPILER=clang-19)
  command -v ninja >/dev/null && args+=(-G Ninja)
  command -v ccache >/dev/null && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake "${args[@]}" >"$build.configure.log" 2>&1 || { cat "$build.configure.log" >&2; exit 1; }
  mv "$build.configure.log" "$build/fuzz-configure.log"
elif ! grep -q '^SCC_BUILD_FUZZ:BOOL=ON' "$build/CMakeCache.txt"; then
  echo "smoke.sh: $build is a build without -DSCC_BUILD_FUZZ=ON; give a folder of its own" >&2
  exit 2
fi
# ccache hashes the objects' paths relative to the checkout (as scripts/build.sh does), so a new
# clone in another folder reuses what an earlier one compiled.
export CCACHE_BASEDIR=$src CCACHE_NOHASHDIR=1
cmake --build "$build" -j "${SCC_FUZZ_JOBS:-1}" --target "${targets[@]}"

# New inputs go to a scratch folder, never into the corpus in the repository.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
status=0
for t in "${targets[@]}"; do
  corpus=$here/corpus/${t#fuzz_}
  seeds=$(find "$corpus" -type f | wc -l)
  mkdir -p "$scratch/$t"
  start=$(date +%s%N)
  if "$build/tests/fuzz/$t" -seed=1 -runs=$((seeds + runs)) -max_total_time=300 -timeout=25 \
      -dict="$here/statechart.dict" -artifact_prefix="$scratch/$t/" \
      "$scratch/$t" "$corpus" >"$scratch/$t.log" 2>&1; then
    ms=$((($(date +%s%N) - start) / 1000000))
    printf 'smoke.sh: %-20s ok  %4d seeds + %d runs in %d.%01d s\n' "$t" "$seeds" "$runs" \
      $((ms / 1000)) $((ms % 1000 / 100))
  else
    status=1
    echo "smoke.sh: $t FAILED; its output:" >&2
    tail -n 60 "$scratch/$t.log" >&2
    for crash in "$scratch/$t"/crash-* "$scratch/$t"/leak-* "$scratch/$t"/timeout-* "$scratch/$t"/oom-*; do
      [[ -f "$crash" ]] || continue
      mkdir -p "$build/fuzz-smoke-crashes"
      cp "$crash" "$build/fuzz-smoke-crashes/"
      echo "smoke.sh: the input is kept as $build/fuzz-smoke-crashes/$(basename "$crash")" >&2
    done
  fi
  # What the fuzzers found once stays found: each reproducer of crashes/ must now pass.
  repro=$here/crashes/${t#fuzz_}
  if [[ -d "$repro" ]] && ! "$build/tests/fuzz/$t" "$repro"/* >"$scratch/$t.repro.log" 2>&1; then
    status=1
    echo "smoke.sh: $t fails on a reproducer of $repro; its output:" >&2
    tail -n 60 "$scratch/$t.repro.log" >&2
  fi
done
exit $status
