#!/usr/bin/env bash
# An offerer inherits nothing of scc run but stdin, stdout and stderr (no trace file, no
# listening socket, no pipe of Ice's), and an SCC_OFFERER wrapper that does not exec leaves no
# offerer behind: scc run stops the offerer's whole process group.
# usage: offerer-hygiene.sh SCC SCC-OFFERER PLUGIN DATA
source "$(dirname "$0")/lib.sh"
plugin=$3 group=$4/IceTests/source/IceTests/statecharts/IceMainGroup/IceMainGroup.scgxml

# A wrapper that runs the offerer as its child instead of exec'ing it (records the child's PID).
printf '#!/bin/bash\n%q "$@" &\necho $! >> %q\nwait $!\n' "$offerer" "$tmp/pids" > "$tmp/wrapper"
chmod +x "$tmp/wrapper"

for wrapper in "$tmp/offerer" "$tmp/wrapper"; do
  name=$(basename "$wrapper")
  : > "$tmp/pids"
  SCC_OFFERER=$wrapper setsid "$scc" run --no-default-package-path --plugin "$plugin" --trace "$tmp/$name.jsonl" \
    "$group" HoldOrRecover -i "marker=\"$tmp/$name\"" > "$tmp/$name.out" 2>&1 &
  run_pid=$!
  pids+=("$run_pid")
  wait_for_file "$tmp/$name.entered" 20 || { fail "$name: Hold was not entered"; cat "$tmp/$name.out"; }
  for p in $(cat "$tmp/pids"); do
    # Every descriptor of the offerer from 3 up that scc run holds too was inherited.
    for fd in /proc/"$p"/fd/*; do
      n=${fd##*/}
      ((n <= 2)) && continue
      target=$(readlink "$fd") || continue
      # Sockets and pipes have unique inode numbers, and the offerer never opens the trace file;
      # other names (an epoll, /dev/urandom) each process may well open for itself.
      [[ $target == socket:* || $target == pipe:* || $target == "$tmp/$name.jsonl" ]] || continue
      for mine in /proc/"$run_pid"/fd/*; do
        if [[ "$(readlink "$mine")" == "$target" ]]; then
          fail "$name: offerer $p inherited fd $n ($target) from scc run"
          break
        fi
      done
    done
  done
  kill -TERM "$run_pid"
  wait "$run_pid"
  status=$?
  [[ $status == 3 ]] || { fail "$name: exit status $status, expected 3"; cat "$tmp/$name.out"; }
  expect_no_offerer_left 3
done

finish
