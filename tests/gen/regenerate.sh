#!/usr/bin/env bash
# Adding a parameter to one state's XML changes that state's generated header only: the other
# files keep their bytes and their modification time (so builds do not recompile them).
# usage: regenerate.sh SCC GROUPDIR
set -euo pipefail
scc=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$src" "$work/group"
group=$(ls "$work"/group/*.scgxml)
"$scc" generate --no-caret -o "$work/gen" "$group" 2>/dev/null
"$scc" generate --no-caret -o "$work/gen2" "$group" 2>/dev/null
diff -r "$work/gen" "$work/gen2" >/dev/null || { echo "FAIL: two runs differ (not deterministic)"; exit 1; }
sleep 1.1  # file times have a resolution; make a rewrite visible
find "$work/gen" -type f -printf '%P %T@\n' | sort > "$work/before.txt"
( cd "$work/gen" && find . -type f -exec md5sum {} + | sort -k2 ) > "$work/before.md5"
# One more input for Summarize (an optional int), inserted after its first <Parameter>.
python3 - "$work/group/Summarize.xml" <<'PY'
import sys
p = sys.argv[1]
s = open(p).read()
s = s.replace('\t</InputParameters>', '\t\t<Parameter name="window" type="::armarx::IntVariantData" docType="int" optional="yes"/>\n\t</InputParameters>', 1)
open(p, 'w').write(s)
PY
out=$("$scc" generate --no-caret -o "$work/gen" "$group" 2>&1)
find "$work/gen" -type f -printf '%P %T@\n' | sort > "$work/after.txt"
( cd "$work/gen" && find . -type f -exec md5sum {} + | sort -k2 ) > "$work/after.md5"
changed=$(diff "$work/before.md5" "$work/after.md5" | grep '^>' | awk '{print $3}' | sed 's|^\./||' || true)
touched=$(diff "$work/before.txt" "$work/after.txt" | grep '^>' | awk '{print $2}' || true)
echo "scc says: $out"
echo "content changed: $changed"
echo "rewritten: $touched"
[[ "$changed" == "StatisticsGroup/Summarize.generated.h" ]] || { echo "FAIL: expected only Summarize.generated.h to change"; exit 1; }
[[ "$touched" == "StatisticsGroup/Summarize.generated.h" ]] || { echo "FAIL: other files were rewritten"; exit 1; }
grep -q "getwindow()" "$work/gen/StatisticsGroup/Summarize.generated.h" || { echo "FAIL: no accessor for the new input"; exit 1; }
echo ok
