#!/usr/bin/env bash
# Installs scc to a temporary prefix, builds a small project outside the source tree against
# it with find_package(scc) + scc_add_statechart_group, and runs its group with the installed
# scc: the plugin's output must reach the parent state.
# usage: install-and-build.sh BUILD_DIR PROJECT_DIR
set -euo pipefail
build=$1 project=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cp -r "$project" "$work/project"
cmake -S "$work/project" -B "$work/project-build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/project-build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
group="$work/project/Greeter/source/Greeter/statecharts/GreeterGroup/GreeterGroup.scgxml"
out=$("$work/prefix/bin/scc" run --plugin-path "$work/project-build" "$group" Welcome -i 'name="robot"')
echo "$out"
grep -qx 'output greeting = "Hello, robot!"' <<<"$out" || { echo "FAIL: the plugin's output did not reach Welcome"; exit 1; }
grep -qx 'end state: Success' <<<"$out" || { echo "FAIL: wrong end state"; exit 1; }
echo ok
