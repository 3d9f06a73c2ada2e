#!/usr/bin/env bash
# The whole test suite on a fresh Debian 12 machine: installs the packages, builds, runs every
# test with ctest. Ends with ctest's summary line. .ci/run runs exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh -DSCC_BUILD_TESTS=ON -DSCC_BUILD_BENCH=ON -DSCC_WITH_TOOLING=ON
# A Release build (-O3) of what users and packagers build, as demo.sh builds it: GCC shows some
# warnings only there.
bash scripts/build.sh --dir build-release -DCMAKE_BUILD_TYPE=Release -DSCC_BUILD_TESTS=OFF -DSCC_BUILD_BENCH=OFF \
  -DSCC_WITH_TOOLING=OFF
jobs=$(nproc 2>/dev/null || echo 2)
status=0
(cd build && ctest -j "$jobs" --output-on-failure --timeout 1200) | tee build/ctest.log || status=$?
grep -E '^[0-9]+% tests passed' build/ctest.log | tail -n 1
exit $status
