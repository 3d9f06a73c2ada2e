#!/usr/bin/env bash
# `scc validate DIR` with a subfolder it cannot read: an error naming the folder, exit 1, and
# the readable group beside it still checked (before, the folder was skipped without a word).
# Root reads every folder, so as root the check runs as `nobody` (setpriv); where nobody cannot
# reach the scc binary (a build in a private folder), the test is skipped (exit 77).
#   usage: unreadable-folder.sh SCC BADINPUT_DATA_DIR
set -uo pipefail
scc=$(realpath "$1") data=$(realpath "$2")
tmp=$(mktemp -d)
trap 'chmod -R u+rwx "$tmp"; rm -rf "$tmp"' EXIT
chmod 755 "$tmp"
mkdir -p "$tmp/pkg/ok" "$tmp/pkg/locked"
cp -r "$data/BadInput" "$tmp/pkg/ok/G"
cp -r "$data/BadInput" "$tmp/pkg/locked/H"
chmod -R a+rX "$tmp/pkg"
chmod 000 "$tmp/pkg/locked"
as_user=()
if [[ $(id -u) == 0 ]]; then
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  if ! "${as_user[@]}" "$scc" --version >/dev/null 2>&1; then
    echo "SKIP: the user nobody cannot run $scc"
    exit 77
  fi
fi
out=$(cd "$tmp" && NO_COLOR=1 "${as_user[@]}" "$scc" validate --no-default-package-path "$tmp/pkg" 2>&1)
status=$?
echo "$out"
fail=0
[[ $status == 1 ]] || { echo "FAIL: exit $status, expected 1"; fail=1; }
grep -q "^$tmp/pkg/locked: error: cannot read folder '$tmp/pkg/locked': Permission denied; the groups in it are not checked \[SCC0001\]" <<<"$out" ||
  { echo "FAIL: no error naming the unreadable folder"; fail=1; }
grep -q "scc: 1 error" <<<"$out" || { echo "FAIL: expected exactly one error (the readable group is clean)"; fail=1; }
exit $fail
