"""The module gives olc_check's values: on every bundled example, each value of
the report (every per-state value, every panel row's bound, actual and
verdict) equals the one `olc_check --json` prints, exactly in exact mode."""

import json
import os
from fractions import Fraction

import numpy as np
import pytest

import olc
from conftest import EXAMPLES, SOURCE_DIR, compare, same_report, tool_report, without_version

# The bundled examples (examples/*.json); the suite must see them all.
MIN_EXAMPLES = 12


def test_every_example_is_in_scope():
    assert len(EXAMPLES) >= MIN_EXAMPLES


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.rsplit("/", 1)[-1])
def test_exact_values_equal_olc_check(olc_check, path):
    tool = tool_report(olc_check, path)
    report = olc.load(path).analyse()
    assert report.scalar == "exact"
    # Every point of the report: per_state, the panel, the facts.
    points = compare(without_version(tool), without_version(report.values), "exact")
    per_state_points = compare(tool["per_state"], report.values["per_state"], "exact")
    assert per_state_points >= len(tool["per_state"])  # at least V* at each state
    assert points > per_state_points
    # The per-state accessor, state by state, against the tool's p/q.
    for quantity in tool["per_state"][report.states[0]]:
        for state, value in zip(report.states, report.per_state(quantity)):
            expected = tool["per_state"][state][quantity]
            compare(expected, value, "exact", f"{state}.{quantity}")
    # The panel: one dict per row, bound, actual, verdict, hypotheses.
    assert [row["label"] for row in report.panel] == list(tool["theorems"])
    truth = {"holds": True, "fails": False, "undecided": None}
    for row in report.panel:
        expected = tool["theorems"][row["label"]]
        assert row["verdict"] == expected["verdict"]
        assert row["hypotheses_hold"] is truth[expected["hypotheses_hold"]]
        assert [(h["name"], h["holds"]) for h in row["hypotheses"]] == [
            (h["name"], truth[h["holds"]]) for h in expected["hypotheses"]
        ]
        if expected["checks"]:
            main = expected["checks"][0]
            assert row["bound"] == Fraction(main["bound"]["value"])
            assert row["actual"]["lo"] == Fraction(main["actual"]["lo"]["value"])
            assert row["actual"]["hi"] == Fraction(main["actual"]["hi"]["value"])
        else:
            assert row["bound"] is None and row["actual"] is None
    # Nothing is lost on the way: the report object is olc_check's.
    assert same_report(report.json, tool)


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.rsplit("/", 1)[-1])
def test_double_values_equal_olc_check(olc_check, path):
    tool = tool_report(olc_check, path, "--scalar", "double")
    report = olc.analyse(path, scalar="double")
    assert compare(without_version(tool), without_version(report.values), "double") >= len(tool["per_state"])
    v_star = report.array("V_star")
    assert v_star.shape == (len(report.states),)
    assert list(v_star) == [tool["per_state"][s]["V_star"]["decimal"] for s in report.states]
    # An interval quantity: (S, 2), NaN where the tool has null.
    v_ac = report.array("V_ac")
    assert v_ac.shape == (len(report.states), 2)
    for row, state in zip(v_ac, report.states):
        expected = tool["per_state"][state]["V_ac"]
        if expected is None:
            assert np.isnan(row).all()
        else:
            assert list(row) == [expected["lo"]["decimal"], expected["hi"]["decimal"]]


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.rsplit("/", 1)[-1])
def test_double_errors_contain_the_exact_values(path):
    """In double every per-state entry carries each quantity's certified error,
    and the exact value lies within it (each end of an interval); exact mode
    has none."""
    exact = olc.analyse(path)
    double = olc.analyse(path, scalar="double", exact_recheck=False)
    assert all("errors" not in exact.json["per_state"][s] for s in exact.states)
    checked = 0
    for s in double.states:
        entry, truth = double.values["per_state"][s], exact.values["per_state"][s]
        if not entry["reached"]:
            continue
        for quantity in ("V_star", "Vhat_ac", "V_ac", "Vhat_plus_ac", "V_star_ac", "Vhat_plus_n", "V_plus_n"):
            x, y, error = entry[quantity], truth[quantity], entry["errors"][quantity]
            if x is None or y is None:
                continue
            # An interval: the exact one inside the floating one widened by the
            # error (floating ties are a superset of the exact ones).
            lo, hi = (x["lo"], x["hi"]) if isinstance(x, dict) else (x, x)
            exact_lo, exact_hi = (y["lo"], y["hi"]) if isinstance(y, dict) else (y, y)
            assert Fraction(lo) - Fraction(error) <= exact_lo, (path, s, quantity)
            assert exact_hi <= Fraction(hi) + Fraction(error), (path, s, quantity)
            checked += 1
    assert checked >= len(double.states)


# MPFR is the slowest scalar: two examples, one with chunk ties.
@pytest.mark.parametrize("name", ["components.json", "thm_lottery.json"])
def test_mpfr_values_equal_olc_check(olc_check, name):
    path = next(p for p in EXAMPLES if p.endswith("/" + name))
    tool = tool_report(olc_check, path, "--scalar", "mpfr", "--digits", "60")
    report = olc.analyse(path, scalar="mpfr", digits=60)
    assert report.json["digits"] == 60
    assert compare(without_version(tool), without_version(report.values), "mpfr") >= len(tool["per_state"])


def test_dict_and_file_give_the_same_report():
    path = next(p for p in EXAMPLES if p.endswith("/components.json"))
    from_file = olc.load(path)
    from_dict = olc.from_dict(from_file.to_dict())
    assert (from_dict.states, from_dict.gamma, from_dict.h) == (from_file.states, from_file.gamma, from_file.h)
    assert from_dict.analyse().json == from_file.analyse().json


def test_all_states_as_olc_check(olc_check, tmp_path):
    """A state the data never reaches (Z, reward 1/2 forever): null with
    "reached": false by default, V*(Z) = (1/2) / (1 - 9/10) = 5 with
    all_states=True, each as olc_check prints it (with --all-states)."""
    path = next(p for p in EXAMPLES if p.endswith("/segments.json"))
    instance = olc.load(path).to_dict()
    instance["states"].append("Z")
    instance["transitions"]["Z"] = {"u": {"Z": 1}}
    instance["rewards"]["Z"] = {"u": "1/2"}
    padded = tmp_path / "padded.json"
    padded.write_text(json.dumps(instance))
    reached = olc.analyse(str(padded))
    assert reached.json["per_state"]["Z"]["reached"] is False
    assert reached.per_state("V_star")[-1] is None
    assert same_report(reached.json, tool_report(olc_check, str(padded)))
    every = olc.analyse(str(padded), all_states=True)
    assert every.json["all_states"] is True
    assert every.per_state("V_star")[-1] == Fraction(5)
    assert same_report(every.json, tool_report(olc_check, str(padded), "--all-states"))


def test_uncovered_reading_as_olc_check(olc_check):
    """uncovered="action" is olc_check --uncovered action: on
    tests/solvers/instances/uncovered_completion.json V_ac(X) is [1/8, 5/32]
    with whole chunks and [1/8, 4/31] with single actions (derived in
    tests/solvers/test_algorithms.cpp), and a bad reading is a ValueError."""
    path = os.path.join(SOURCE_DIR, "tests", "solvers", "instances", "uncovered_completion.json")
    chunk = olc.analyse(path)
    action = olc.analyse(path, uncovered="action")
    assert "uncovered_completion" not in chunk.json
    assert action.json["uncovered_completion"] == "action"
    assert chunk.per_state("V_ac")[0] == {"lo": Fraction(1, 8), "hi": Fraction(5, 32)}
    assert action.per_state("V_ac")[0] == {"lo": Fraction(1, 8), "hi": Fraction(4, 31)}
    assert same_report(action.json, tool_report(olc_check, path, "--uncovered", "action"))
    with pytest.raises(ValueError):
        olc.analyse(path, uncovered="half")
