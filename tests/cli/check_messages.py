#!/usr/bin/env python3
"""The tools' one-line messages on hostile or limit-reaching input, and the
terminal-state convention of the chunk support inclusion, end to end.

chunk limit: the advice names the option of the tool that runs (olc_check
  --max-chunks with the count it needs; olc_sweep has no such option: "lower h").
names with newlines: every message stays one line, the name escaped (\\n).
parse errors: the position ("at line L, column C") once, no library prefix.
terminal states: D* playing another action than D at a terminal state
  does not break supp(P_D(s_t, a_{t:t+h})) >= supp(P_D*(s_t, a_{t:t+h})) (docs/values.md).
Each check runs in all three scalars where olc_check computes."""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

SCALARS = ("exact", "mpfr", "double")


def uniform_loop(h, state="s"):
    """One state, two looping actions played uniformly: 2^h supported chunks."""
    return {"format": "olc-mdp/1", "gamma": "1/2", "h": h, "states": [state, "t"], "actions": ["a", "b"],
            "transitions": {state: {"a": {state: 1}, "b": {state: 1}}, "t": {"a": {"t": 1}}},
            "rewards": {state: {"a": 1}},
            "data": {"components": [{"weight": 1, "start": {state: 1}, "policy": {state: {"a": "1/2", "b": "1/2"}}}]}}


def write(directory, name, content):
    path = directory / name
    path.write_text(content if isinstance(content, str) else json.dumps(content))
    return path


def run(command):
    return subprocess.run([str(c) for c in command], capture_output=True, text=True, timeout=600)


def one_line_error(failures, what, result, status=2):
    """Exit `status`, nothing on standard output, one line on standard error; returns the line."""
    if result.returncode != status:
        failures.append(f"{what}: exit {result.returncode}, not {status} ({result.stderr.strip()[:300]})")
    if result.stdout:
        failures.append(f"{what}: {len(result.stdout)} characters on standard output")
    lines = result.stderr.split("\n")
    if len(lines) != 2 or lines[1] != "":
        failures.append(f"{what}: standard error is not one line: {result.stderr!r}")
    return lines[0]


def check_chunk_limit(olc_check, olc_sweep, directory, failures):
    path = write(directory, "eight_chunks.json", uniform_loop(3))
    for scalar in SCALARS:
        what = f"olc_check --max-chunks 2 --scalar {scalar}"
        line = one_line_error(failures, what, run([olc_check, path, "--max-chunks", "2", "--scalar", scalar]))
        # 2^3 = 8 supported (s_t, chunk) pairs, all at s.
        if "the data supports 8 (s_t, chunk) pairs" not in line or "; raise it with --max-chunks 8" not in line:
            failures.append(f"{what}: {line}")
    # The sweeps' limit is 10^6 pairs: 2^20 = 1048576 pass it. olc_sweep has no
    # option raising it, so its notes must not send the user to one.
    big = write(directory, "million_chunks.json", uniform_loop(20))
    csv = directory / "algorithms.csv"
    result = run([olc_sweep, "-q", "--instance", big, "-o", csv])
    text = (csv.read_text() if csv.exists() else "") + result.stdout + result.stderr
    if "the data supports 1048576 (s_t, chunk) pairs" not in text or "; lower h" not in text:
        failures.append(f"olc_sweep --instance: no chunk-limit note saying to lower h: {text[:600]!r}")
    if "--max-chunks" in text:
        failures.append(f"olc_sweep --instance: names --max-chunks, which olc_sweep lacks: {text[:600]!r}")
    rows = directory / "rows.csv"
    result = run([olc_sweep, "-q", "thm:suboptact", "--random", "1", "--seed", "201", "--horizons", "22:22",
                  "--states", "2:2", "--actions", "2:2", "-o", rows])
    line = one_line_error(failures, "olc_sweep thm:suboptact at h = 22", result)
    text = line + (rows.read_text() if rows.exists() else "")
    if "stopped at a limit" not in line or "; lower h" not in text or "--max-chunks" in text:
        failures.append(f"olc_sweep thm:suboptact at h = 22: {text[:600]!r}")


def check_newline_names(olc_check, directory, failures):
    # The chunk limit's message names the state with the most chunks.
    limit = write(directory, "newline_limit.json", uniform_loop(3, state="s\nX"))
    # A policy silent at a state its data reaches: an input error naming both states.
    silent = write(directory, "newline_silent.json", {
        "format": "olc-mdp/1", "gamma": "1/2", "h": 2, "states": ["s\nX", "t\nY"], "actions": ["a"],
        "transitions": {"s\nX": {"a": {"t\nY": 1}}, "t\nY": {"a": {"s\nX": 1}}},
        "data": {"components": [{"weight": 1, "start": {"s\nX": 1}, "policy": {"s\nX": {"a": 1}}}]}})
    for scalar in SCALARS:
        for path, extra, expected in ((limit, ["--max-chunks", "2"], ["at state 's\\nX'"]),
                                      (silent, [], ["state 't\\nY'", "start state 's\\nX'"])):
            what = f"olc_check {path.name} --scalar {scalar}"
            line = one_line_error(failures, what, run([olc_check, path, "--scalar", scalar] + extra))
            for part in expected:
                if part not in line:
                    failures.append(f"{what}: {part!r} not in {line!r}")


def check_parse_error(olc_check, olc_sweep, directory, failures):
    path = write(directory, "malformed.json", '{"gamma": 0.5,\n "h": 1, x}')
    for what, command in (("olc_check", [olc_check, path]), ("olc_sweep", [olc_sweep, "--instance", path])):
        line = one_line_error(failures, f"{what} on malformed JSON", run(command))
        # The x is at line 2, column 10; the position is said once, in the reader's words.
        if line.count("line 2, column 10") != 1 or line.count("line ") != 1 or "json.exception" in line:
            failures.append(f"{what} on malformed JSON: {line!r}")
        # Both tools name the file the error is in.
        if str(path) not in line:
            failures.append(f"{what} on malformed JSON: the message does not name {path}: {line!r}")


def terminal_instance(action_at_hole):
    """A 2x2 slippery grid (examples/terminal.json) whose episode into the hole H
    plays `action_at_hole` there; the default D* plays its lowest greedy action
    at H ("right": every action ties at a terminal state)."""
    return {"format": "olc-mdp/1", "gamma": "9/10", "h": 2, "states": ["S0", "S1", "H", "G"],
            "actions": ["right", "down"], "terminal": ["H", "G"],
            "transitions": {"S0": {"right": {"S1": "4/5", "H": "1/5"}, "down": {"H": "4/5", "S1": "1/5"}},
                            "S1": {"down": {"G": "4/5", "H": "1/5"}, "right": {"H": 1}}},
            "rewards": {"S1": {"down": "4/5"}},
            "data": {"episodes": [
                {"states": ["S0", "S1", "G"], "actions": ["right", "down"], "weight": 3},
                {"states": ["S0", "H", "H"], "actions": ["right", action_at_hole], "weight": 1}]}}


def chunk_inclusion(olc_check, path, scalar, failures):
    result = run([olc_check, path, "--json", "--scalar", scalar])
    if result.returncode not in (0, 1):
        failures.append(f"olc_check {path.name} --scalar {scalar}: exit {result.returncode}: {result.stderr[:300]}")
        return None
    report = json.loads(result.stdout)
    found = [h for h in report["theorems"]["thm:suboptact"]["hypotheses"]
             if h["name"] == "supp(P_D(s_t, a_{t:t+h})) contains supp(P_D*(s_t, a_{t:t+h}))"]
    if len(found) != 1:
        failures.append(f"olc_check {path.name}: {len(found)} chunk support hypotheses in thm:suboptact")
        return None
    return found[0]


def check_terminal_support(olc_check, directory, failures):
    # D plays "down" at H after "right", D* "right": they differ only in the
    # terminal state, so D* is covered.
    differ = write(directory, "terminal_differs.json", terminal_instance("down"))
    # D never plays "down" first from S0 while D* (after a data_star that does)
    # needs it: a real gap, also at h' = 1 where no terminal state is involved.
    gap = terminal_instance("down")
    gap["data_star"] = {"segments": [{"states": ["S0", "H", "H"], "actions": ["down", "down"]}]}
    gap_path = write(directory, "terminal_gap.json", gap)
    for scalar in SCALARS:
        h = chunk_inclusion(olc_check, differ, scalar, failures)
        if h is not None and h["holds"] != "holds":
            failures.append(f"terminal_differs --scalar {scalar}: chunk support inclusion {h}")
        h = chunk_inclusion(olc_check, gap_path, scalar, failures)
        if h is not None and (h["holds"] != "fails" or "D* plays chunk (down, down) from 'S0'" not in (h["witness"] or "")):
            failures.append(f"terminal_gap --scalar {scalar}: chunk support inclusion {h}")
        # D*'s chunk (down, down) is surely in H after its first action: only "down" is compared.
        elif h is not None and "its first 1 actions" not in h["witness"]:
            failures.append(f"terminal_gap --scalar {scalar}: the witness does not say what was compared: {h}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--olc-check", required=True)
    parser.add_argument("--olc-sweep", required=True)
    args = parser.parse_args()
    failures = []
    with tempfile.TemporaryDirectory() as name:
        directory = pathlib.Path(name)
        check_chunk_limit(args.olc_check, args.olc_sweep, directory, failures)
        check_newline_names(args.olc_check, directory, failures)
        check_parse_error(args.olc_check, args.olc_sweep, directory, failures)
        check_terminal_support(args.olc_check, directory, failures)
    for failure in failures:
        print("FAIL:", failure)
    if failures:
        return 1
    print("all message and terminal-state checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
