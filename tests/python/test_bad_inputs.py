"""A bad input raises ValueError with the message olc_check prints for it (one
line, naming what and where), never a crash."""

import glob
import json
import os
from fractions import Fraction

import numpy as np
import pytest

import olc
from conftest import EXIT_BAD_INPUT, SOURCE_DIR

BAD_INPUTS = sorted(glob.glob(os.path.join(SOURCE_DIR, "tests", "mdp", "bad_inputs", "*.json")))
MIN_BAD_INPUTS = 20  # the reader's bad-input corpus (tests/mdp/bad_inputs)
TOOL_PREFIX = "olc_check: "


def tool_error(olc_check, *args):
    status, out, err = olc_check(*args)
    assert status == EXIT_BAD_INPUT and out == "", err
    assert err.startswith(TOOL_PREFIX) and err.endswith("\n") and err.count("\n") == 1, err
    return err[len(TOOL_PREFIX) : -1]


def module_error(work):
    with pytest.raises(ValueError) as raised:
        work()
    message = str(raised.value)
    assert "\n" not in message
    return message


def test_every_bad_input_is_in_scope():
    assert len(BAD_INPUTS) >= MIN_BAD_INPUTS


@pytest.mark.parametrize("path", BAD_INPUTS, ids=os.path.basename)
def test_bad_file_raises_olc_checks_message(olc_check, path):
    expected = tool_error(olc_check, path)
    assert module_error(lambda: olc.load(path).analyse()) == expected
    # The same object as a dict: named "dict" instead of the file.
    with open(path, encoding="utf-8") as f:
        text = f.read()
    try:
        instance = json.loads(text)
    except ValueError:
        return  # not JSON at all: no dict to give
    assert module_error(lambda: olc.from_dict(instance).analyse()) == "dict" + expected[len(path) :]


def mdptoolbox_error(olc_check, tmp_path, model, gamma="9/10"):
    """olc_check --from mdptoolbox's message for `model` as a file, with the
    file named as from_arrays names its arrays."""
    path = tmp_path / "model.json"
    path.write_text(json.dumps(model))
    return tool_error(olc_check, "--from", "mdptoolbox", str(path), "--gamma", gamma).replace(str(path), "from_arrays")


def two_state_chain():
    P = np.array([[[0.5, 0.5], [0.0, 1.0]], [[1.0, 0.0], [0.0, 1.0]]])
    R = np.array([[1.0, 0.0], [0.0, 0.0]])
    return P, R


def test_valid_arrays_load():
    P, R = two_state_chain()
    instance = olc.from_arrays(P, R, Fraction(1, 2))
    assert (instance.num_states, instance.num_actions, instance.gamma) == (2, 2, Fraction(1, 2))


@pytest.mark.parametrize(
    "case",
    [
        "R_wrong_shape",  # R[S, A] with S = 3 for two states
        "P_not_square",  # P[a] with rows of three entries for two states
        "P_two_dimensional",  # P[S, S] without the action axis
        "row_sums_to_0.9",
        "nan_probability",
    ],
)
def test_bad_arrays_raise_the_importers_message(olc_check, tmp_path, case):
    P, R = two_state_chain()
    if case == "R_wrong_shape":
        R = np.zeros((3, 2))
    elif case == "P_not_square":
        P = np.concatenate([P, np.zeros((2, 2, 1))], axis=2)
    elif case == "P_two_dimensional":
        P = P[0]
    elif case == "row_sums_to_0.9":
        P[0, 0] = [0.5, 0.4]
    elif case == "nan_probability":
        P[0, 0] = [np.nan, 0.5]
    expected = mdptoolbox_error(olc_check, tmp_path, {"P": P.tolist(), "R": R.tolist()})
    assert module_error(lambda: olc.from_arrays(P, R, Fraction(9, 10))) == expected


def test_bad_gamma_names_the_keyword():
    P, R = two_state_chain()
    assert module_error(lambda: olc.from_arrays(P, R, 1)).startswith("gamma: ")


def test_policy_of_the_wrong_shape():
    P, R = two_state_chain()
    message = module_error(lambda: olc.from_arrays(P, R, Fraction(9, 10), pi=np.full((3, 2), 0.5)))
    assert message.startswith("from_arrays pi")


@pytest.mark.parametrize("scalar", ["quad", "float", ""])
def test_unknown_scalar(scalar):
    instance = olc.from_arrays(*two_state_chain(), Fraction(9, 10))
    assert module_error(lambda: instance.analyse(scalar=scalar)).startswith("scalar: ")


def test_digits_below_mpfrs_minimum():
    instance = olc.from_arrays(*two_state_chain(), Fraction(9, 10))
    assert module_error(lambda: instance.analyse(scalar="mpfr", digits=10)).startswith("digits: ")
