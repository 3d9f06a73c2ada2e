#!/usr/bin/env bash
# scc run stops every offerer it started, whatever ends the run: Ctrl-C (SIGINT), SIGTERM,
# SIGHUP (the terminal or ssh session closed), SIGQUIT, --timeout-ms, and even a kill -9 of scc
# run itself (the offerers die with their parent). The remote state Hold of the offerer is broken
# first in all but the last (its onBreak runs).
# usage: run-leaves-no-offerer.sh SCC SCC-OFFERER PLUGIN DATA
source "$(dirname "$0")/lib.sh"
plugin=$3 group=$4/IceTests/source/IceTests/statecharts/IceMainGroup/IceMainGroup.scgxml

# Starts scc run on HoldOrRecover in the background (as its own process group, like a shell
# with job control would) and waits until Hold runs in the offerer.
start_run() {  # name [extra args]
  local name=$1
  shift
  setsid "$scc" run --no-default-package-path --plugin "$plugin" "$@" "$group" HoldOrRecover \
    -i "marker=\"$tmp/$name\"" > "$tmp/$name.out" 2>&1 &
  run_pid=$!
  pids+=("$run_pid")
  wait_for_file "$tmp/$name.entered" 20 || { fail "$name: Hold was not entered"; cat "$tmp/$name.out"; }
  grep -q . "$tmp/pids" || fail "$name: no offerer was started"
}

check_end() {  # name expected-exit status expected-message
  local name=$1 want=$2 status=$3 message=$4
  [[ "$status" == "$want" ]] || fail "$name: exit status $status, expected $want"
  grep -qF "$message" "$tmp/$name.out" || { fail "$name: no '$message' in:"; cat "$tmp/$name.out"; }
  wait_for_file "$tmp/$name.broken" 2 || fail "$name: Hold's onBreak did not run in the offerer"
  expect_no_offerer_left 2
}

for sig in INT TERM HUP QUIT; do
  : > "$tmp/pids"
  start_run "$sig"
  kill -"$sig" "$run_pid"
  wait "$run_pid"
  check_end "$sig" 3 $? "HoldOrRecover was stopped (its states were broken: onBreak ran)"
done

: > "$tmp/pids"
start_run timeout --timeout-ms 1500
wait "$run_pid"
check_end timeout 3 $? "HoldOrRecover timed out (its states were broken: onBreak ran)"

: > "$tmp/pids"
start_run kill9
kill -9 "$run_pid"
{ wait "$run_pid"; } 2>/dev/null  # "Killed" is what the test does
expect_no_offerer_left 3

finish
