"""What the suites share: olc_check (its path from ctest's OLC_CHECK), the
bundled examples, and the comparison of a module report with the tool's."""

import glob
import json
import os
import subprocess
from decimal import Decimal
from fractions import Fraction

import pytest

OLC_CHECK = os.environ.get("OLC_CHECK", "")
SOURCE_DIR = os.environ.get("OLC_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = sorted(glob.glob(os.path.join(SOURCE_DIR, "examples", "*.json")))

# olc_check's exit statuses: 0 success, 2 bad input, 3 a result VIOLATED.
EXIT_OK, EXIT_BAD_INPUT, EXIT_VIOLATED = 0, 2, 3


@pytest.fixture(scope="session")
def olc_check():
    """Runs olc_check with `args`; (exit status, stdout, stderr)."""
    if not OLC_CHECK or not os.access(OLC_CHECK, os.X_OK):
        pytest.fail("OLC_CHECK must name the olc_check binary (ctest sets it)")

    def run(*args):
        done = subprocess.run([OLC_CHECK, *args, "--quiet"], capture_output=True, text=True, timeout=120)
        return done.returncode, done.stdout, done.stderr

    return run


def tool_report(olc_check, path, *options):
    status, out, err = olc_check(path, "--json", *options)
    assert status in (EXIT_OK, EXIT_VIOLATED), err
    return json.loads(out)


def without_version(report):
    """A report without its "version": olc_check and the module may have been
    linked at different commits."""
    return {k: v for k, v in report.items() if k != "version"}


def same_report(module, tool):
    assert module["version"]["olc"] == tool["version"]["olc"]
    return without_version(module) == without_version(tool)


# The number each scalar's point text stands for, read independently of the
# module: p/q exactly, MPFR's printed digits exactly, the double it reads back to.
TEXT_TO_NUMBER = {"exact": Fraction, "mpfr": Decimal, "double": float}


def is_point(x):
    return isinstance(x, dict) and set(x) == {"value", "decimal"}


def compare(tool, module, scalar, where="$"):
    """Asserts that the module's value tree equals the tool's JSON, each point
    as its exact number; returns how many points were compared."""
    if is_point(tool):
        expected = TEXT_TO_NUMBER[scalar](tool["value"])
        assert type(module) is TEXT_TO_NUMBER[scalar], where
        assert module == expected, f"{where}: {module!r} != {tool['value']}"
        return 1
    if isinstance(tool, dict):
        assert isinstance(module, dict) and list(module) == list(tool), where
        return sum(compare(tool[k], module[k], scalar, f"{where}.{k}") for k in tool)
    if isinstance(tool, list):
        assert isinstance(module, list) and len(module) == len(tool), where
        return sum(compare(t, m, scalar, f"{where}[{i}]") for i, (t, m) in enumerate(zip(tool, module)))
    assert module == tool, where
    return 0
