#!/usr/bin/env python3
"""Checks docs/olc-mdp-1.schema.json against olc_check's own verdicts: every
file under a --valid directory must validate, every file under an --invalid
directory must not. Exit status 1 on any disagreement."""
import argparse
import json
import pathlib
import sys

try:
    import jsonschema
except ImportError:
    sys.exit("check_schema: needs python3-jsonschema (scripts/bootstrap.sh installs it)")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("schema")
    parser.add_argument("--valid", nargs="+", default=[], help="directories of inputs olc_check accepts")
    parser.add_argument("--invalid", nargs="+", default=[], help="directories of inputs olc_check rejects")
    args = parser.parse_args()
    schema = json.loads(pathlib.Path(args.schema).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    disagreements, seen = [], 0
    for directories, should_validate in ((args.valid, True), (args.invalid, False)):
        for directory in directories:
            files = sorted(pathlib.Path(directory).glob("*.json"))
            if not files:
                disagreements.append(f"{directory}: no .json files")
            for path in files:
                seen += 1
                errors = list(validator.iter_errors(json.loads(path.read_text())))
                if should_validate and errors:
                    first = errors[0]
                    where = "/".join(str(p) for p in first.absolute_path) or "$"
                    disagreements.append(f"{path}: olc_check accepts it, the schema rejects it at {where}: {first.message}")
                elif not should_validate and not errors:
                    disagreements.append(f"{path}: olc_check rejects it, the schema accepts it")
    for line in disagreements:
        print(line)
    print(f"check_schema: {seen} files, {len(disagreements)} disagreements")
    return 1 if disagreements else 0


if __name__ == "__main__":
    sys.exit(main())
