#!/usr/bin/env bash
# Generates the code of each group (with skeletons for every state, written into a temporary
# user-code folder) and compiles it against the runtime: the generated headers, the skeletons,
# an explicit instantiation of every generated base (so that every accessor body compiles) and
# the plugin entry point.
# usage: compile-generated.sh SCC CXX "CXXFLAGS" PACKAGE_PATH GROUPFILE...
set -euo pipefail
scc=$1 cxx=$2 flags=$3 packages=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for group in "$@"; do
  name=$(basename "$group" .scgxml)
  user="$work/$name/user" gen="$work/$name/gen"
  mkdir -p "$user"
  "$scc" generate --no-caret -P "$packages" -o "$gen" --skeletons "$user" "$group" 2>"$work/$name.log" || {
    echo "FAIL scc generate $group"; cat "$work/$name.log"; status=1; continue; }
  gdir=$(find "$gen" -mindepth 1 -maxdepth 1 -type d)
  gname=$(basename "$gdir")
  tu="$work/$name/all.cpp"
  {
    for h in "$user"/*.h; do
      state=$(basename "$h" .h)
      echo "#include \"$state.cpp\""
      echo "template class $gname::${state}GeneratedBase<$gname::$state>;"
    done
    echo "#include \"$gdir/${gname}Plugin.generated.cpp\""
  } > "$tu"
  if ! $cxx $flags -I"$gdir" -I"$user" -c "$tu" -o "$work/$name/all.o" 2>"$work/$name.cc.log"; then
    echo "FAIL compiling the generated code of $group"; head -40 "$work/$name.cc.log"; status=1; continue
  fi
  echo "ok: $group ($(ls "$user"/*.h | wc -l) states)"
done
exit $status
