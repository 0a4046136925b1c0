#!/usr/bin/env python3
"""Validates olc_check's --json report against docs/olc-report-2.schema.json
on every bundled example in each scalar (exact, mpfr, double), and checks
what a schema cannot: every point's decimal is its value as a double, every
interval has lo <= hi. Exit status 1 on any failure."""
import argparse
import fractions
import json
import math
import pathlib
import subprocess
import sys

try:
    import jsonschema
except ImportError:
    sys.exit("check_report_schema: needs python3-jsonschema (scripts/bootstrap.sh installs it)")

SCALARS = ("exact", "mpfr", "double")


def points(node, path="$"):
    """Every point {value, decimal} in a report, with its path."""
    if isinstance(node, dict):
        if set(node) == {"value", "decimal"}:
            yield path, node
            return
        for key, child in node.items():
            yield from points(child, f"{path}.{key}")
    elif isinstance(node, list):
        for i, child in enumerate(node):
            yield from points(child, f"{path}[{i}]")


def intervals(node, path="$"):
    if isinstance(node, dict):
        if set(node) == {"lo", "hi"}:
            yield path, node
        for key, child in node.items():
            yield from intervals(child, f"{path}.{key}")
    elif isinstance(node, list):
        for i, child in enumerate(node):
            yield from intervals(child, f"{path}[{i}]")


def exact(point):
    return fractions.Fraction(point["value"])


def semantic_errors(report):
    errors = []
    for path, p in points(report):
        value = exact(p)
        if p["decimal"] is None:
            if abs(value) <= sys.float_info.max:
                errors.append(f"{path}: decimal is null for {p['value']}")
        elif report["scalar"] != "mpfr" and p["decimal"] != float(value):  # float(): the nearest double
            errors.append(f"{path}: decimal {p['decimal']!r} is not {p['value']} as a double")
        elif report["scalar"] == "mpfr" and not math.isclose(p["decimal"], float(value), rel_tol=1e-15, abs_tol=1e-300):
            errors.append(f"{path}: decimal {p['decimal']!r} is far from {p['value']}")
    for path, i in intervals(report):
        if exact(i["lo"]) > exact(i["hi"]):
            errors.append(f"{path}: lo {i['lo']['value']} > hi {i['hi']['value']}")
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--olc-check", required=True)
    parser.add_argument("--schema", required=True)
    parser.add_argument("--examples", required=True)
    args = parser.parse_args()
    schema = json.loads(pathlib.Path(args.schema).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    examples = sorted(pathlib.Path(args.examples).glob("*.json"))
    failures, reports, points_seen = [], 0, 0
    for example in examples:
        for scalar in SCALARS:
            run = subprocess.run([args.olc_check, "--json", "--quiet", "--scalar", scalar, str(example)],
                                 capture_output=True, text=True)
            where = f"{example.name} --scalar {scalar}"
            if run.returncode != 0:
                failures.append(f"{where}: exit {run.returncode}: {run.stderr.strip()}")
                continue
            report = json.loads(run.stdout)
            last_report = run.stdout
            reports += 1
            for error in validator.iter_errors(report):
                at = "/".join(str(p) for p in error.absolute_path) or "$"
                failures.append(f"{where}: {at}: {error.message[:300]}")
            failures += [f"{where}: {e}" for e in semantic_errors(report)]
            points_seen += sum(1 for _ in points(report))
    # The schema is strict where olc-report/1 was irregular: these must fail.
    if reports:
        for what, spoil in (("a bare p/q point", lambda r: r.__setitem__("weak_eps", "1/2")),
                            ("a point for an interval",
                             lambda r: next(iter(r["per_state"].values())).__setitem__("V_ac", r["gamma"])),
                            ("a missing key", lambda r: r.pop("delta_n")),
                            ("a theorem key that is no label", lambda r: r["theorems"].__setitem__(
                                "corollary:vb (V*_ac)", next(iter(r["theorems"].values()))))):
            spoiled = json.loads(last_report)
            spoil(spoiled)
            if validator.is_valid(spoiled):
                failures.append(f"the schema accepts {what}")
    for line in failures[:50]:
        print(line)
    print(f"check_report_schema: {reports} reports ({len(examples)} examples x {len(SCALARS)} scalars), "
          f"{points_seen} points, {len(failures)} failures")
    # Every example in every scalar, and at least the ten bundled today.
    if len(examples) < 10 or reports != len(examples) * len(SCALARS):
        print("check_report_schema: fewer reports than expected")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
