#!/usr/bin/env bash
# The C++ of the repository is formatted with its .clang-format (clang-format 19): prints every
# file that is not, with the command that formats it, and fails. Fixtures that keep their own
# layout say so in a .clang-format of their folder (DisableFormat).
#   usage: check-format.sh [SOURCE_DIR]      (ctest format.check runs it)
set -uo pipefail
cd "${1:-$(dirname "$0")/..}"
clang_format=${CLANG_FORMAT:-clang-format-19}
command -v "$clang_format" >/dev/null || { echo "check-format.sh: $clang_format not found" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.h' 2>/dev/null || find . -name '*.cpp' -o -name '*.h')
bad=()
for f in "${files[@]}"; do
  "$clang_format" --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
for f in "${bad[@]}"; do echo "not formatted: $f"; done
echo "${#files[@]} files checked, ${#bad[@]} not formatted"
if (( ${#bad[@]} )); then
  echo "format them with: $clang_format -i ${bad[*]}"
  exit 1
fi
