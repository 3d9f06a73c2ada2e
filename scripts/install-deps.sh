#!/usr/bin/env bash
# Installs the Debian 12 packages scc needs. Every package here is used by a target, a test or
# the demo; the comment says by which.
#   install-deps.sh          everything: build, tests, benchmarks (scripts/test.sh, CI)
#   install-deps.sh --demo   only what scripts/demo.sh builds and runs (no Clang, no test tools)
# Idempotent: it asks dpkg first and prints nothing when all packages are already there.
set -euo pipefail

demo=(
  # build: compilers, CMake with Ninja and ccache; pkg-config finds ODE (scc/sim/CMakeLists.txt)
  build-essential cmake ninja-build ccache pkg-config
  # XML parsing and schema validation (scc/io)
  libxml2-dev
  # maths, simulation, robot models (scc/sim/, the demo's robot)
  libeigen3-dev libode-dev liburdfdom-dev
  # CLI (tools/), JSON (values, traces), templates (scc generate)
  libcli11-dev nlohmann-json3-dev libkainjow-mustache-dev
  # the allocator of the scc executables (scc generate and validate allocate per XML node)
  libmimalloc-dev
  # distribution: the Ice runtime and slice2cpp (scc/wire; scc run's offerers)
  libzeroc-ice-dev zeroc-ice-compilers
  # the web server of scc run --monitor and scc monitor (scc/monitor)
  libcpp-httplib-dev
)
full=(
  # Clang libtooling (scc clone / scc lint; LLVM's CMake package needs zstd), clang 19 and its
  # runtime for the sanitizer builds of tests/runtime and the fuzz targets, clang-format 19
  # (ctest format.check)
  clang-19 libclang-19-dev llvm-19-dev libzstd-dev libclang-rt-19-dev clang-format-19
  # tests: GoogleTest, python3 (tests/sim scripts, tests/fuzz corpus), IceGrid and icegridadmin
  # with network namespaces (tests/ice/scripts/icegrid-netns.sh, tests/cli/deploy), xmllint
  # (scc test's JUnit reports against tests/cli/test/junit.xsd; the validate baseline of bench/)
  libgtest-dev libgmock-dev python3 zeroc-icegrid zeroc-ice-utils iproute2 libxml2-utils
  # scc dot --svg (Graphviz's dot and neato) and its tests (tests/cli/dot)
  graphviz
  # the monitor's page in a headless browser (tests/monitor/browser: playwright-core from npm)
  chromium
  # benchmarks (bench/): Google Benchmark, Boost.Statechart as the runtime's baseline, hyperfine
  # and /usr/bin/time for whole processes
  libbenchmark-dev libboost-dev hyperfine time
)

packages=("${demo[@]}")
[[ "${1:-}" == --demo ]] || packages+=("${full[@]}")
# node and npm for the browser test, from Debian unless a node with its npm is installed already
# (NodeSource's nodejs bundles npm, and Debian's npm package conflicts with it).
if [[ "${1:-}" != --demo ]] && ! command -v npm >/dev/null; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null || true)
  [[ "$status" == ii* ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
[[ $(id -u) -eq 0 ]] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
