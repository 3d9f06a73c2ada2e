#!/usr/bin/env bash
# The rule catalogue stays whole: every rule of scc/support/Rules.def has an entry in a man page
# ("SCCnnnn  name  (severity)", as scc-validate(1), scc-clone(1) and scc-lint(1) list them) and
# at least one golden test in tests/cli whose output shows it ("[SCCnnnn]"). A rule added
# without either fails here, naming it.
#   usage: rule-catalogue.sh SOURCE_DIR
set -uo pipefail
src=$1
status=0
rules=0
while IFS= read -r line; do
  [[ $line =~ ^SCC_RULE\([A-Za-z0-9]+,\ +\"(SCC[0-9]+)\",\ +\"([a-z0-9-]+)\",\ +(Error|Warning|Note) ]] || continue
  id=${BASH_REMATCH[1]} name=${BASH_REMATCH[2]} severity=${BASH_REMATCH[3],,}
  rules=$((rules + 1))
  roff_name=${name//-/\\-}
  if ! grep -qF "\\fB$id\\fR  $roff_name  ($severity)" "$src"/man/*.1; then
    echo "FAIL: $id ($name, $severity) has no entry in man/*.1 (\\fB$id\\fR  $roff_name  ($severity))"
    status=1
  fi
  if ! grep -rqF "[$id]" "$src/tests/cli" --include='*.test'; then
    echo "FAIL: $id ($name) has no golden test in tests/cli (no output with [$id])"
    status=1
  fi
done < "$src/scc/support/Rules.def"
echo "$rules rules checked"
(( rules > 0 )) || { echo "FAIL: no rule read from Rules.def"; status=1; }
exit $status
