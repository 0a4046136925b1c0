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
# The shared sanitizer runtime (so that Python can preload it, below), found
# at run time through an rpath to clang's runtime directory.
runtime="$(${CXX:-clang++} -print-file-name=libclang_rt.asan-x86_64.so)"
link="-fsanitize=address,undefined -shared-libsan -Wl,-rpath,$(dirname "$runtime")"
# -O1 with line tables only: stack traces keep file and line, and the build
# takes far less time than RelWithDebInfo's -O2 -g.
CXX=${CXX:-clang++} cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCMAKE_EXE_LINKER_FLAGS="$link" -DCMAKE_SHARED_LINKER_FLAGS="$link"
cmake --build "$dir" -j "$jobs"
# A sanitizer report ends the test with a non-zero status (abort_on_error,
# halt_on_error); leaks are reported at exit.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
ctest --test-dir "$dir" --output-on-failure -j "$jobs" -LE 'fuzz|python|install' "$@" || status=$?
# The Python module runs inside /usr/bin/python3, which is not instrumented
# (the Python suite, and the install test, which imports the installed
# module): the shared sanitizer runtime is preloaded, and leaks are not
# checked (the interpreter keeps its objects at exit).
LD_PRELOAD="$runtime" ASAN_OPTIONS=abort_on_error=1:detect_leaks=0 \
  ctest --test-dir "$dir" --output-on-failure -L 'python|install' "$@" || status=$?
exit $status
