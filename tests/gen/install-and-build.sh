#!/usr/bin/env bash
# Installs scc to a temporary prefix, builds a small project outside the source tree against
# it with find_package(scc) + scc_add_statechart_group, and runs its group with the installed
# scc: the plugin's output must reach the parent state. Then the installed scc clone and scc
# lint must find the installed Clang library.
# usage: install-and-build.sh BUILD_DIR PROJECT_DIR
set -euo pipefail
build=$1 project=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cp -r "$project" "$work/project"
# The project sets no C++ standard and no include path: the installed targets must carry them.
cmake -S "$work/project" -B "$work/project-build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCHECK_INSTALLED_HEADERS=ON >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; exit 1; }
# Only the user's API is installed: no Clang, CLI or Slice headers.
for forbidden in tooling cli clone check gen ice; do
  if find "$work/prefix/include" -path "*/$forbidden/*" | grep -q .; then
    echo "FAIL: headers of scc/$forbidden are installed:"; find "$work/prefix/include" -path "*/$forbidden/*"; exit 1
  fi
done
cmake --build "$work/project-build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
group="$work/project/Greeter/source/Greeter/statecharts/GreeterGroup/GreeterGroup.scgxml"
out=$("$work/prefix/bin/scc" run --plugin-path "$work/project-build" "$group" Welcome -i 'name="robot"')
echo "$out"
grep -qx 'output greeting = "Hello, robot!"' <<<"$out" || { echo "FAIL: the plugin's output did not reach Welcome"; exit 1; }
grep -qx 'end state: Success' <<<"$out" || { echo "FAIL: wrong end state"; exit 1; }

# With the Clang library built: the installed scc's clone and lint load the installed
# lib*/scc/libscc_tooling.so (not the build tree's), and the clone's user code is rewritten.
if grep -q '^SCC_WITH_TOOLING:BOOL=ON' "$build/CMakeCache.txt"; then
  export SCC_PACKAGE_PATH=
  unset SCC_TOOLING_LIBRARY
  loaded() { grep -Eo 'calling init: .*/libscc_tooling\.so' "$1" | sed 's/^calling init: //' | sort -u; }
  LD_DEBUG=libs "$work/prefix/bin/scc" clone --prefix ICub --into "$work/ICubGreeter" "$group" \
    >"$work/clone.log" 2>"$work/clone.err" || { cat "$work/clone.log" "$work/clone.err"; exit 1; }
  lib=$(loaded "$work/clone.err")
  echo "scc clone loaded: $lib"
  [[ -n $lib && $(realpath "$lib") == "$(realpath "$work/prefix")"/* ]] ||
    { echo "FAIL: scc clone did not load the installed libscc_tooling.so"; exit 1; }
  cloned="$work/ICubGreeter/source/ICubGreeter/statecharts/ICubGreeterGroup/Greet.cpp"
  grep -q '^namespace ICubGreeterGroup {' "$cloned" ||
    { echo "FAIL: the clone's user code was not rewritten"; cat "$cloned"; exit 1; }
  LD_DEBUG=libs "$work/prefix/bin/scc" lint "$group" >"$work/lint.log" 2>"$work/lint.err" ||
    { cat "$work/lint.log" "$work/lint.err"; exit 1; }
  lib=$(loaded "$work/lint.err")
  echo "scc lint loaded: $lib"
  [[ -n $lib && $(realpath "$lib") == "$(realpath "$work/prefix")"/* ]] ||
    { echo "FAIL: scc lint did not load the installed libscc_tooling.so"; exit 1; }
fi
echo ok
