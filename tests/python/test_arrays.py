"""from_arrays is `olc_check --from mdptoolbox`: the same arrays written to
files and given to the tool, with the same policy table or episodes, give the
same report."""

import json
from fractions import Fraction

import numpy as np
import pytest

import olc
from conftest import same_report, tool_report

# Three states: from 0, action 0 moves on with probability 2/3 (printed as a
# double, as numpy writes it), action 1 stays; 2 is absorbing.
P = np.array(
    [
        [[1 / 3, 2 / 3, 0.0], [0.0, 1 / 3, 2 / 3], [0.0, 0.0, 1.0]],
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    ]
)
R = np.array([[0, Fraction(1, 4)], [1, 0], [0, 0]], dtype=object)
PI = np.array([[0.5, 0.5], [0.75, 0.25], [1.0, 0.0]])
EPISODES = [
    {"states": ["0", "1", "2"], "actions": ["0", "0"], "weight": 3},
    {"states": ["0", "0", "1"], "actions": ["1", "0"], "weight": 1},
]
GAMMA = "0.9"


def tool_import_report(olc_check, tmp_path, data_option, data):
    model = tmp_path / "model.json"
    model.write_text(json.dumps({"P": P.tolist(), "R": [[str(x) for x in row] for row in R.tolist()]}))
    args = [str(model), "--from", "mdptoolbox", "--gamma", GAMMA, "--h", "2"]
    if data_option:
        data_file = tmp_path / "data.json"
        data_file.write_text(json.dumps(data))
        args += [data_option, str(data_file)]
    return tool_report(olc_check, *args)


@pytest.mark.parametrize("data", ["uniform", "pi", "episodes"])
def test_arrays_report_equals_olc_check_from_mdptoolbox(olc_check, tmp_path, data):
    if data == "uniform":
        tool = tool_import_report(olc_check, tmp_path, None, None)
        instance = olc.from_arrays(P, R, GAMMA, h=2)
    elif data == "pi":
        tool = tool_import_report(olc_check, tmp_path, "--behaviour", PI.tolist())
        instance = olc.from_arrays(P, R, GAMMA, h=2, pi=PI)
    else:
        tool = tool_import_report(olc_check, tmp_path, "--episodes", EPISODES)
        instance = olc.from_arrays(P, R, GAMMA, h=2, episodes=EPISODES)
    assert instance.gamma == Fraction(9, 10)
    assert instance.states == ["0", "1", "2"]
    assert same_report(instance.analyse().json, tool)


def test_pi_and_episodes_together_are_refused():
    with pytest.raises(ValueError):
        olc.from_arrays(P, R, GAMMA, pi=PI, episodes=EPISODES)
