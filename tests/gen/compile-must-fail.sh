#!/usr/bin/env bash
# A use of the generated API that the compiler must reject. The test file has a line marked
# SCC_MUST_FAIL: compiled without it the file must compile (so that the failure is not an
# unrelated error), compiled with it the compiler must fail with a message matching EXPECT.
# usage: compile-must-fail.sh SCC CXX "CXXFLAGS" GROUPFILE TESTFILE EXPECT_REGEX
set -uo pipefail
scc=$1 cxx=$2 flags=$3 group=$4 test=$5 expect=$6
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$scc" generate --no-caret -o "$work/gen" "$group" >/dev/null 2>&1 || { echo "scc generate failed"; exit 1; }
gdir=$(find "$work/gen" -mindepth 1 -maxdepth 1 -type d)
if ! $cxx $flags -I"$gdir" -fsyntax-only "$test" 2>"$work/control.log"; then
  echo "the control (without the SCC_MUST_FAIL line) does not compile:"; cat "$work/control.log"; exit 1
fi
if $cxx $flags -I"$gdir" -DSCC_MUST_FAIL -fsyntax-only "$test" 2>"$work/fail.log"; then
  echo "compiled, but must not: $(grep -n SCC_MUST_FAIL "$test" | tail -1)"; exit 1
fi
if ! grep -Eq "$expect" "$work/fail.log"; then
  echo "failed to compile, but not with /$expect/:"; head -20 "$work/fail.log"; exit 1
fi
echo "ok: rejected with /$expect/"
