#!/usr/bin/env bash
# The bundled examples examples/thm_*.json, corollary_vbtight.json and
# prop_comparetight.json are written by their constructions; the tests compare
# them and never rewrite them. After a deliberate change of a construction
# (or of the writer), this script rebuilds the construction suites, has them
# write what they expect into a scratch directory, and shows the difference
# for a person to read:
#
#   scripts/write_examples.sh [BUILD_DIR]           show the differences (exit 1 if any)
#   scripts/write_examples.sh --apply [BUILD_DIR]   ... and copy the new texts into examples/
#
# BUILD_DIR defaults to ./build (configured with the tests on).
set -euo pipefail
cd "$(dirname "$0")/.."
apply=0
if [ "${1:-}" = --apply ]; then
  apply=1
  shift
fi
build="${1:-build}"
[ -d "$build" ] || { echo "$0: no build directory '$build'" >&2; exit 2; }
targets=(test_thm_lottery test_corollary_vbtight test_prop_comparetight test_thm_bcvbiastight test_thm_optvartight
         test_thm_suboptactight)
cmake --build "$build" --target "${targets[@]}" -j 1
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for t in "${targets[@]}"; do
  # The suites fail where an example differs: that is what is being shown.
  OLC_EXAMPLES_OUT="$out" "$build/tests/$t" --gtest_filter='*Bundled*' > /dev/null 2>&1 || true
done
status=0
for new in "$out"/*.json; do
  old="examples/$(basename "$new")"
  if ! diff -u "$old" "$new"; then
    status=1
    [ "$apply" = 1 ] && cp "$new" "$old" && echo "$0: wrote $old"
  fi
done
[ "$status" = 0 ] && echo "$0: every bundled example is its construction"
[ "$apply" = 1 ] && exit 0
exit "$status"
