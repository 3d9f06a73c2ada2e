#!/usr/bin/env bash
# Installs every Debian 12 package scc needs to build, test, benchmark and run its demo.
# Idempotent: it asks dpkg first and prints nothing when all packages are already there.
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build ccache pkg-config git
  # XML parsing and schema validation (and xmllint for the benchmark baseline)
  libxml2-dev libxml2-utils
  # Clang libtooling (scc clone / scc lint), clang 19 for the fuzzer and sanitizers
  clang-19 libclang-19-dev llvm-19-dev libclang-rt-19-dev libzstd-dev clang-format-19
  # maths, simulation, robot models
  libeigen3-dev libode-dev liburdfdom-dev
  # CLI, JSON, templates, live monitor
  libcli11-dev nlohmann-json3-dev libkainjow-mustache-dev libcpp-httplib-dev
  # the allocator of the scc executables (scc generate and validate allocate per XML node)
  libmimalloc-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev libboost-dev python3 hyperfine
  # distribution
  libzeroc-ice-dev zeroc-ice-compilers zeroc-icegrid zeroc-ice-utils iproute2
  # statechart pictures (scc dot)
  graphviz
)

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
