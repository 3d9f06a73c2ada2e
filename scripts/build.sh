#!/usr/bin/env bash
# Configures and builds scc (Ninja, ccache when present), warnings as errors (SCC_WERROR): the
# developer's and CI's build. Shared by demo.sh and test.sh.
#   build.sh [--dir DIR] [cmake configure arguments...]     DIR defaults to ./build
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build
if [[ "${1:-}" == --dir ]]; then dir=$2; shift 2; fi
jobs=$(nproc 2>/dev/null || echo 2)
# ccache: paths under the source tree are hashed relative to it and the build folder is not
# hashed, so another clone (CI's) hits too; its debug info may then name the first clone's folder.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
mkdir -p "$dir"
if ! cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCC_WERROR=ON "$@" >"$dir/configure.log" 2>&1; then
  cat "$dir/configure.log" >&2
  exit 1
fi
# Configure's own notes (tests left out, options chosen) are worth a line each.
grep -E '^-- (ArmarX samples|scc:)' "$dir/configure.log" || true
cmake --build "$dir" -j "$jobs"
