# Sourced by the scripts of tests/ice: a temp folder, scc-offerer behind a wrapper that
# records the PID of every offerer scc run starts (restarts included; exec keeps the PID), and
# the check that none of them is left.
set -uo pipefail
scc=$(realpath "$1") offerer=$(realpath "$2")
tmp=$(mktemp -d)
pids=()
cleanup() {
  # Only processes this test started, by PID.
  for p in $(cat "$tmp/pids" 2>/dev/null) "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
ulimit -c 0  # the crashes are on purpose: no core files
printf '#!/bin/sh\necho $$ >> %q\nexec %q "$@"\n' "$tmp/pids" "$offerer" > "$tmp/offerer"
chmod +x "$tmp/offerer"
export SCC_OFFERER="$tmp/offerer" NO_COLOR=1 SCC_PACKAGE_PATH=
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Whether PID is an scc-offerer that still runs (not a reused PID of something else).
offerer_alive() { kill -0 "$1" 2>/dev/null && tr '\0' ' ' < "/proc/$1/cmdline" 2>/dev/null | grep -q scc-offerer; }

# Fails for every recorded offerer that still runs (after waiting up to $1 seconds).
expect_no_offerer_left() {
  local deadline=$((SECONDS + ${1:-2})) p left
  while :; do
    left=()
    for p in $(cat "$tmp/pids" 2>/dev/null); do offerer_alive "$p" && left+=("$p"); done
    ((${#left[@]} == 0)) && return 0
    ((SECONDS >= deadline)) && break
    sleep 0.05
  done
  fail "offerers left behind: ${left[*]}"
}

# Waits up to $2 seconds for file $1.
wait_for_file() {
  local deadline=$((SECONDS + $2))
  until [[ -e "$1" ]]; do
    ((SECONDS >= deadline)) && return 1
    sleep 0.02
  done
}

finish() {
  if ((failures == 0)); then echo "ok"; exit 0; fi
  echo "$failures failure(s)"
  exit 1
}
