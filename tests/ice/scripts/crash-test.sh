#!/usr/bin/env bash
# The CrashTest example (paper, Figure 11) crashes 200 times: CrashTestMain enters
# CrashingRemoteState (group CrashTestRemoteGroup, its own offerer), whose substate Crash (group
# SccUtility, its own offerer) ends that process: with SIGSEGV, abort() and _exit(3), in three
# runs. Every crash must arrive as a Failure in CrashTestMain (the transition to Recover, in the
# trace), the launcher must restart the offerer each time, each run must end in Recovered with
# failures = its rounds, and no offerer may be left afterwards.
# usage: crash-test.sh SCC SCC-OFFERER EXAMPLES-DIR
source "$(dirname "$0")/lib.sh"
group=$3/CrashTest/source/CrashTest/statecharts/CrashTestGroup/CrashTestGroup.scgxml
total=0
for spec in segfault:100 abort:50 exit:50; do
  mode=${spec%%:*} rounds=${spec##*:}
  : > "$tmp/pids"
  out=$tmp/$mode.out trace=$tmp/$mode.jsonl
  "$scc" run --trace "$trace" "$group" CrashTestMain -i "mode=\"$mode\"" -i afterMs=5 -i rounds="$rounds" > "$out" 2>&1
  status=$?
  [[ $status == 0 ]] || fail "$mode: exit status $status, expected 0"
  grep -qx "end state: Recovered" "$out" || fail "$mode: did not end in Recovered"
  grep -qx "output failures = $rounds" "$out" || fail "$mode: not 'output failures = $rounds'"
  n=$(grep -c '"event":"Failure","from":"CrashingRemoteState","kind":"transition","state":"CrashTestMain"' "$trace")
  [[ $n == "$rounds" ]] || fail "$mode: $n Failure transitions in CrashTestMain, expected $rounds"
  n=$(grep -c "scc run: the offerer of group 'SccUtility' .* restarted it" "$out")
  [[ $n == "$rounds" ]] || fail "$mode: $n restarts reported, expected $rounds"
  # Two offerers at the start (CrashTestRemoteGroup, SccUtility), then one per restart.
  n=$(wc -l < "$tmp/pids")
  [[ $n == $((rounds + 2)) ]] || fail "$mode: $n offerer processes started, expected $((rounds + 2))"
  expect_no_offerer_left 2
  ((failures == 0)) || { echo "--- output of the $mode run:"; head -40 "$out"; }
  total=$((total + rounds))
done
echo "$total crashes, each a Failure in the parent"
finish
