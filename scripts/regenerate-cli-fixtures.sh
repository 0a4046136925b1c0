#!/bin/sh
# Rewrites tests/cli/expected/<example>.json: olc_check --json, exact mode, on
# every bundled example, without the "version" key (it changes with every
# commit; tests/cli/compare_fixtures.py ignores it). The only writer of those
# fixtures: read `git diff tests/cli/expected` before committing what it wrote.
# Usage: scripts/regenerate-cli-fixtures.sh [BUILD_DIR]   (default: build)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
olc_check="$build/olc_check"
[ -x "$olc_check" ] || { echo "regenerate-cli-fixtures: no $olc_check (build the olc_check target)" >&2; exit 2; }
mkdir -p "$root/tests/cli/expected"
for example in "$root"/examples/*.json; do
  name=$(basename "$example")
  status=0
  "$olc_check" --json --quiet "$example" > "$root/tests/cli/expected/$name.tmp" || status=$?
  if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then
    rm -f "$root/tests/cli/expected/$name.tmp"
    echo "regenerate-cli-fixtures: olc_check failed on $name (exit $status)" >&2
    exit 1
  fi
  python3 -c 'import json, sys
report = json.load(open(sys.argv[1]))
del report["version"]
print(json.dumps(report, indent=2, ensure_ascii=False))' "$root/tests/cli/expected/$name.tmp" > "$root/tests/cli/expected/$name"
  rm -f "$root/tests/cli/expected/$name.tmp"
done
for fixture in "$root"/tests/cli/expected/*.json; do
  [ -e "$root/examples/$(basename "$fixture")" ] || echo "regenerate-cli-fixtures: $fixture has no example; remove it" >&2
done
git -C "$root" diff --stat -- tests/cli/expected
echo "Now read: git diff tests/cli/expected (and git status for new files)"
