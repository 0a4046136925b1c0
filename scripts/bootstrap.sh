#!/usr/bin/env bash
# Installs the Debian packages olc needs (only those missing), then configures
# and builds it in ./build. Run as root on Debian 12 (or with sudo available).
#
#   scripts/bootstrap.sh check   olc_check only: the quickest way to a first result
#                                (BUILD_TESTING=OFF, no GoogleTest needed, OLC_UNITY_BUILD=ON,
#                                libraries in unity batches of 8 that compile in parallel)
#   scripts/bootstrap.sh tools   every tool: olc_check, olc_sweep, olc_import, olc_search
#                                (BUILD_TESTING=OFF, OLC_UNITY_BUILD=ON, batches of 8)
#   scripts/bootstrap.sh tests   everything, with the test suites (BUILD_TESTING=ON,
#                                OLC_UNITY_BUILD=ON, one unit per library and per
#                                test folder: the least CPU); the default
#                                when no mode is given. For edit-compile cycles
#                                configure with -DOLC_UNITY_BUILD=OFF instead: an
#                                edit then recompiles one file, not its batch
#
# All modes use the same build directory: switching reconfigures it and
# rebuilds only what changed. A new build directory uses Ninja (it compiles a
# library's objects while the layer below still builds; Make waits for it); an
# existing one keeps its generator. CMAKE_BUILD_PARALLEL_LEVEL sets the number
# of parallel jobs (default: the number of processors).
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-tests}"
targets=()
case "$mode" in
  check) testing=OFF unity=ON batch=8 targets=(--target olc_check) ;;
  tools) testing=OFF unity=ON batch=8 ;;
  tests) testing=ON unity=ON batch=0 ;;
  *)
    echo "usage: $0 [check|tools|tests]" >&2
    exit 2
    ;;
esac
packages=(g++ cmake make ninja-build libboost-dev libgmp-dev libmpfr-dev libcli11-dev nlohmann-json3-dev
          gnuplot-nox)
[ "$mode" = tests ] && packages+=(libgtest-dev python3-jsonschema pybind11-dev python3-dev python3-numpy python3-pytest)
missing=()
for p in "${packages[@]}"; do
  # No pipe into grep -q: under pipefail a SIGPIPE would count the package missing.
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == *"install ok installed"* ]] || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
generator=()
[ -f build/CMakeCache.txt ] || generator=(-G Ninja)
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING="$testing" \
  -DOLC_UNITY_BUILD="$unity" -DOLC_UNITY_BATCH="$batch" >&2
cmake --build build "${targets[@]}" -j "${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}" >&2
