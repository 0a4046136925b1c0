#!/usr/bin/env bash
# The whole project and its test suite built with clang++ under
# AddressSanitizer and UndefinedBehaviorSanitizer, then the suite run on it
# (docs/testing.md, "Sanitizer build"). It shows both that clang builds
# everything and that no test trips a sanitizer.
#
#   scripts/sanitize.sh                 # build-asan/, one job, every test but -L fuzz
#   scripts/sanitize.sh build-asan -R Reference   # further arguments go to ctest
#   OLC_JOBS=2 scripts/sanitize.sh      # more build and test jobs
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-asan}
shift || true
jobs=${OLC_JOBS:-1}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
CXX=${CXX:-clang++} cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$dir" -j "$jobs"
# A sanitizer report ends the test with a non-zero status (abort_on_error,
# halt_on_error); leaks are reported at exit.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$dir" --output-on-failure -j "$jobs" -LE fuzz "$@"
