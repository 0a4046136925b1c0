#!/usr/bin/env python3
"""Compares olc_check --json (exact mode) on each bundled example with its
reviewed fixture tests/cli/expected/<example>.json. Never writes a fixture:
scripts/regenerate-cli-fixtures.sh does, and a person reads its diff. The
report's "version" (it changes with every commit) is not compared; every
other key is. Exit status 1 on any difference, a missing fixture or a
fixture without its example."""
import argparse
import json
import pathlib
import subprocess
import sys


def first_difference(expected, actual, path="$"):
    if type(expected) is not type(actual):
        return f"{path}: expected {json.dumps(expected)[:200]}, got {json.dumps(actual)[:200]}"
    if isinstance(expected, dict):
        for key in expected.keys() | actual.keys():
            if key not in actual:
                return f"{path}.{key}: missing from the report"
            if key not in expected:
                return f"{path}.{key}: not in the fixture"
            found = first_difference(expected[key], actual[key], f"{path}.{key}")
            if found:
                return found
        return None
    if isinstance(expected, list):
        if len(expected) != len(actual):
            return f"{path}: expected {len(expected)} entries, got {len(actual)}"
        for i, (e, a) in enumerate(zip(expected, actual)):
            found = first_difference(e, a, f"{path}[{i}]")
            if found:
                return found
        return None
    return None if expected == actual else f"{path}: expected {json.dumps(expected)[:200]}, got {json.dumps(actual)[:200]}"


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--olc-check", required=True)
    parser.add_argument("--examples", required=True)
    parser.add_argument("--expected", required=True)
    args = parser.parse_args()
    examples = sorted(pathlib.Path(args.examples).glob("*.json"))
    expected_dir = pathlib.Path(args.expected)
    failures, compared = [], 0
    for example in examples:
        fixture = expected_dir / example.name
        if not fixture.exists():
            failures.append(f"{fixture}: missing (scripts/regenerate-cli-fixtures.sh writes it; read its diff)")
            continue
        run = subprocess.run([args.olc_check, "--json", "--quiet", str(example)], capture_output=True, text=True)
        if run.returncode not in (0, 3):
            failures.append(f"{example.name}: exit {run.returncode}: {run.stderr.strip()}")
            continue
        report = json.loads(run.stdout)
        if "version" not in report:
            failures.append(f"{example.name}: the report has no version")
        report.pop("version", None)
        difference = first_difference(json.loads(fixture.read_text()), report)
        if difference:
            failures.append(f"{example.name}: {difference}")
        compared += 1
    for fixture in sorted(expected_dir.glob("*.json")):
        if not (pathlib.Path(args.examples) / fixture.name).exists():
            failures.append(f"{fixture}: no example of that name")
    for line in failures:
        print(line)
    print(f"compare_fixtures: {compared} of {len(examples)} examples compared, {len(failures)} failures")
    if len(examples) < 10:
        print("compare_fixtures: fewer than the ten bundled examples")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
