#!/usr/bin/env bash
# The examples' own statechart tests (examples/*/*.sctest.xml), run the way a CI job runs them:
# scc test over the examples folder with the examples' plugins, two tests at a time, and a JUnit
# report that must validate against junit.xsd, with every test of the files in it and none
# skipped. Without the simulation (SCC_WITH_SIM=OFF) the files that need a robot are left out.
#   usage: examples.sh SCC SOURCE_DIR PLUGIN_DIR WITH_SIM
set -uo pipefail
scc=$1 src=$2 plugins=$3 sim=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$src" || exit 2
if [[ $sim == ON ]]; then
  mapfile -t files < <(find examples -name '*.sctest.xml' | sort)
else
  mapfile -t files < <(find examples -name '*.sctest.xml' | sort | xargs grep -L -E 'scene=|robot=|scenario=')
fi
[[ ${#files[@]} -gt 0 ]] || { echo "FAIL: no *.sctest.xml in examples/"; exit 1; }
status=0
"$scc" test -j 2 --plugin-path "$plugins" --junit "$tmp/report.xml" "${files[@]}" || status=$?
[[ $status -eq 0 ]] || echo "FAIL: scc test exited $status"
xmllint --noout --schema "$src/tests/cli/test/junit.xsd" "$tmp/report.xml" || status=1
python3 "$src/tests/cli/test/scripts/junit-summary.py" "$tmp/report.xml" >"$tmp/summary" || {
  cat "$tmp/summary"
  status=1
}
expected=$(cat "${files[@]}" | grep -c '<StatechartTest ')
reported=$(grep -c '^  ' "$tmp/summary")
if [[ $reported -ne $expected ]]; then
  echo "FAIL: the report has $reported tests, the files $expected"
  status=1
fi
if grep -q ': skipped' "$tmp/summary"; then
  echo "FAIL: an example's test is skipped"
  status=1
fi
exit $status
