#!/usr/bin/env bash
# Runs one golden CLI test. A .test file is a readable spec of what a user sees:
#
#   # What the test shows, in a sentence or two.
#   # SETUP: shell commands run first (optional, repeatable)
#   # RUN: scc validate broken/Foo
#   # EXIT: 1
#   # FILTER: sed expression applied to the output first (optional; e.g. to mask durations)
#   # OUTPUT:
#   <the exact combined stdout and stderr>
#
# RUN and SETUP lines are shell; they run in the test file's folder with these substitutions:
#   scc -> the built scc (first on PATH)     %samples -> the real ArmarX samples
#   %src -> the source tree      %S -> the test's folder      %t -> an empty temp folder
#   %build -> the build tree (plugins of the examples are in %build/examples/plugins)
# In the output the absolute paths are written back as %samples, %src and %t.
# SCC_UPDATE_GOLDEN=1 rewrites the OUTPUT section from the actual output (review the diff!).
set -uo pipefail
scc=$(realpath "$1") samples=$(realpath "$2") src=$(realpath "$3") test=$4 build=$(realpath "${5:-.}")
dir=$(cd "$(dirname "$test")" && pwd)
test="$dir/$(basename "$test")"
tmp=$(mktemp -d)
bin=$(mktemp -d)
trap 'chmod -R u+rwx "$tmp" 2>/dev/null; rm -rf "$tmp" "$bin"' EXIT
ln -s "$scc" "$bin/scc"
export PATH="$bin:$PATH"

subst() {
  local s=$1
  s=${s//%samples/$samples}
  s=${s//%build/$build}
  s=${s//%src/$src}
  s=${s//%S/$dir}
  s=${s//%t/$tmp}
  printf '%s' "$s"
}

setup=() run="" exit_expected=0 expected="" in_output=0 filter=
while IFS= read -r line || [[ -n "$line" ]]; do
  if (( in_output )); then expected+="$line"$'\n'; continue; fi
  case "$line" in
    "# SETUP: "*) setup+=("${line#\# SETUP: }") ;;
    "# RUN: "*) run="${line#\# RUN: }" ;;
    "# EXIT: "*) exit_expected="${line#\# EXIT: }" ;;
    "# FILTER: "*) filter="${line#\# FILTER: }" ;;
    "# OUTPUT:") in_output=1 ;;
  esac
done < "$test"
[[ -n "$run" ]] || { echo "no '# RUN:' line in $test"; exit 2; }

cd "$dir" || exit 2
export NO_COLOR=1 LC_ALL=C.UTF-8 SCC_PACKAGE_PATH=
for s in "${setup[@]}"; do
  bash -c "$(subst "$s")" || { echo "SETUP failed: $s"; exit 2; }
done
cmd=$(subst "$run")
actual=$(bash -c "$cmd" 2>&1; echo "::exit=$?")
status=${actual##*::exit=}
actual=${actual%::exit=*}
if [[ -n "$filter" ]]; then
  actual=$(printf '%s' "$actual" | sed -E "$filter"; echo x)
  actual=${actual%x}
fi
# Write absolute paths back as placeholders so the golden output is machine-independent.
actual=${actual//$tmp/%t}
actual=${actual//$samples/%samples}
actual=${actual//$build/%build}
actual=${actual//$src/%src}

if [[ "${SCC_UPDATE_GOLDEN:-}" == 1 ]]; then
  { sed '/^# OUTPUT:$/q' "$test"; printf '%s' "$actual"; } > "$test.new" && mv "$test.new" "$test"
  sed -i "s/^# EXIT: .*/# EXIT: $status/" "$test"
  echo "updated $test"
  exit 0
fi

ok=1
if [[ "$status" != "$exit_expected" ]]; then
  echo "exit status: expected $exit_expected, got $status"
  ok=0
fi
if [[ "$actual" != "$expected" ]]; then
  echo "output differs (--- expected, +++ actual):"
  diff -u <(printf '%s' "$expected") <(printf '%s' "$actual") | tail -n +3
  ok=0
fi
(( ok )) && echo "ok: $cmd"
(( ok ))
