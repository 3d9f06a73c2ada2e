#!/usr/bin/env bash
# ctest monitor.browser: the page in headless chromium through playwright-core (npm). Skipped
# (77) where chromium, node or npm is missing (under CI=true that fails: scripts/install-deps.sh
# installs them) or npm's registry cannot be reached; playwright-core is installed into the build
# folder once (npm, version pinned in package.json).
# usage: run-browser-test.sh SCC GROUPFILE BUILD_DIR
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
scc=$1 group=$2 build=$3
chromium=${CHROMIUM:-$(command -v chromium || true)}
if [[ -z "$chromium" ]] || ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "run-browser-test.sh: chromium, node or npm is not installed (scripts/install-deps.sh); skipped"
  [[ "${CI:-}" == true ]] && { echo "run-browser-test.sh: CI=true: the browser test must run"; exit 1; }
  exit 77
fi
mkdir -p "$build"
cp "$here/package.json" "$here/monitor-page.mjs" "$build/"
if [[ ! -d "$build/node_modules/playwright-core" ]]; then
  if ! (cd "$build" && npm install --no-audit --no-fund --loglevel=error >npm.log 2>&1); then
    cat "$build/npm.log"
    echo "run-browser-test.sh: npm could not install playwright-core (no registry?); skipped"
    exit 77
  fi
fi
cd "$build" && CHROMIUM=$chromium node monitor-page.mjs "$scc" "$group" "$build"
