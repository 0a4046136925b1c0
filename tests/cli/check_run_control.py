#!/usr/bin/env python3
"""olc_check's and olc_sweep's --timeout, and olc_check's progress, end to end.

timeout: an instance that takes far longer than a second (written here: a
stochastic chain with chunk length 7 in exact arithmetic) with --timeout 1
exits 2 within a few seconds, prints nothing on standard output and one line
on standard error naming the stage that was running.
big component: exact values of a random sparse MDP are one strongly
connected component of 400 states, solved by one elimination that takes
far longer than the test: --max-solve-memory 1 stops it at its memory limit
(exact and MPFR),
and --timeout 2 with --progress always shows its rows counted, then stops
inside it (exit 2, one line, nothing on standard output).
memory: an instance whose chunk stages need about 50 MB (30 states, h = 5,
every action in the data; its peak measured without a limit) with
--max-memory 32 stops with exit 2 and one line saying the memory limit was
reached, in which stage and with more than 32 MiB resident;
olc_sweep --max-memory 1 stops at once, the same way.
progress: with standard error on a terminal (a pty), olc_check draws the
stages on it and clears the line; standard output is the report alone;
--quiet and a non-terminal standard error draw nothing."""
import argparse
import csv as csv_module
import io
import json
import os
import pathlib
import pty
import re
import select
import subprocess
import sys
import tempfile
import time


def slow_instance(states=60, h=7):
    """A chain whose every action may slip, with odd probabilities: exact
    arithmetic on 60 start states x 2^7 supported chunks takes about a minute here
    (24 s at 40 x 2^6 on two loaded cores), far more than the 1 s limit."""
    names = [f"s{i}" for i in range(states)]
    transitions, rewards, policy = {}, {}, {}
    for i, s in enumerate(names):
        right, left = names[(i + 1) % states], names[(i - 1) % states]
        transitions[s] = {"r": {right: f"{i + 2}/{2 * i + 7}", s: f"{i + 5}/{2 * i + 7}"},
                          "l": {left: f"{i + 3}/{2 * i + 11}", s: f"{i + 8}/{2 * i + 11}"}}
        rewards[s] = {"r": f"1/{i + 2}", "l": f"1/{i + 3}"}
        policy[s] = {"r": f"{i + 1}/{2 * i + 3}", "l": f"{i + 2}/{2 * i + 3}"}
    start = {s: f"1/{states}" for s in names}
    return {"gamma": "9/10", "h": h, "states": names, "actions": ["r", "l"], "transitions": transitions,
            "rewards": rewards, "data": {"components": [{"weight": 1, "start": start, "policy": policy}]}}


def check_timeout(olc_check, directory):
    path = directory / "slow.json"
    path.write_text(json.dumps(slow_instance()))
    began = time.monotonic()
    run = subprocess.run([olc_check, "--timeout", "1", str(path)], capture_output=True, text=True)
    elapsed = time.monotonic() - began
    failures = []
    if run.returncode != 2:
        failures.append(f"timeout: exit {run.returncode}, not 2 (stderr: {run.stderr.strip()[:300]})")
    if run.stdout:
        failures.append(f"timeout: printed {len(run.stdout)} characters on standard output")
    lines = run.stderr.splitlines()
    if len(lines) != 1 or "time limit reached while computing " not in lines[0] or "--timeout 1" not in lines[0]:
        failures.append(f"timeout: standard error is not one line naming the stage: {run.stderr!r}")
    else:
        stage = lines[0].split("while computing ", 1)[1].split(" (--timeout")[0]
        if not stage:
            failures.append(f"timeout: no stage named: {lines[0]}")
    # The deadline is checked per supported chunk and per start state: well within seconds.
    if elapsed > 10:
        failures.append(f"timeout: took {elapsed:.1f} s to stop")
    print(f"timeout: exit {run.returncode} after {elapsed:.2f} s: {run.stderr.strip()}")
    # Without --timeout the same instance is not done within 3 s (so the test above did time out a long run).
    try:
        subprocess.run([olc_check, "--quiet", str(path)], capture_output=True, timeout=3)
        failures.append("timeout: the slow instance finished within 3 s; make it slower")
    except subprocess.TimeoutExpired:
        pass
    return failures


def check_sweep_timeout(olc_sweep, directory):
    """olc_sweep --timeout 1 on a sweep of far more than a second: exit 2 and
    one line naming the stage; the CSV holds whole rows only."""
    csv = directory / "sweep.csv"
    began = time.monotonic()
    run = subprocess.run([olc_sweep, "thm:suboptact", "--random", "100000", "--timeout", "1", "-q", "-o", str(csv)],
                         capture_output=True, text=True)
    elapsed = time.monotonic() - began
    failures = []
    lines = run.stderr.splitlines()
    if run.returncode != 2:
        failures.append(f"sweep timeout: exit {run.returncode}, not 2 ({run.stderr.strip()[:300]})")
    if len(lines) != 1 or "time limit reached while computing " not in lines[0] or "rows of the sweep" not in lines[0]:
        failures.append(f"sweep timeout: standard error is not one line naming the stage: {run.stderr!r}")
    if elapsed > 10:
        failures.append(f"sweep timeout: took {elapsed:.1f} s to stop")
    rows = list(csv_module.reader(io.StringIO(csv.read_text()))) if csv.exists() else []
    if not rows or any(len(row) != len(rows[0]) for row in rows):
        failures.append("sweep timeout: the CSV does not hold whole rows")
    print(f"sweep timeout: exit {run.returncode} after {elapsed:.2f} s, {max(len(rows) - 1, 0)} rows: {run.stderr.strip()}")
    return failures


def one_component_instance(states=400, seed=3):
    """4 actions, 3 successors each drawn from all states, with the data a
    self-loop of state 0: under every policy, almost every state is in one
    strongly connected component."""
    import random
    rng = random.Random(seed)
    names = [str(s) for s in range(states)]
    transitions, rewards = {}, {}
    for s in range(states):
        transitions[names[s]], rewards[names[s]] = {}, {}
        for a in "abcd":
            successors = rng.sample(range(states), 3)
            if s == 0 and a == "a" and 0 not in successors:
                successors[0] = 0  # the data's self-loop
            transitions[names[s]][a] = {names[t]: p for t, p in zip(successors, ["1/3", "1/4", "5/12"])}
            rewards[names[s]][a] = f"{rng.randint(0, 99)}/100"
    return {"format": "olc-mdp/1", "gamma": "9/10", "h": 1, "states": names, "actions": list("abcd"),
            "transitions": transitions, "rewards": rewards,
            "data": {"segments": [{"states": ["0", "0"], "actions": ["a"]}]}}


def check_big_component(olc_check, directory):
    path = directory / "one_component.json"
    path.write_text(json.dumps(one_component_instance()))
    failures = []
    for scalar in ("exact", "mpfr"):  # double iterates: no linear solve, no such limit
        began = time.monotonic()
        run = subprocess.run([olc_check, "--scalar", scalar, "--max-solve-memory", "1", str(path)],
                             capture_output=True, text=True)
        elapsed = time.monotonic() - began
        lines = run.stderr.splitlines()
        if run.returncode != 2 or run.stdout or len(lines) != 1 or "strongly connected component of" not in lines[0] \
                or "needs more than 1 MiB" not in lines[0] or "--max-solve-memory" not in lines[0]:
            failures.append(f"big component, {scalar}: --max-solve-memory 1 gave exit {run.returncode}, "
                            f"{len(run.stdout)} characters on standard output, standard error {run.stderr[:300]!r}")
        if elapsed > 30:
            failures.append(f"big component, {scalar}: the memory limit took {elapsed:.1f} s to stop the solve")
    began = time.monotonic()
    run = subprocess.run([olc_check, "--timeout", "2", "--progress", "always", str(path)], capture_output=True,
                         text=True)
    elapsed = time.monotonic() - began
    counts = {int(m) for m in re.findall(r"olc_check: V\* (\d+)", run.stderr)}
    last = [line for line in re.split(r"[\r\n]", run.stderr) if line.strip()][-1:]
    if run.returncode != 2 or run.stdout or last != ["olc_check: " + str(path) +
                                                     ": time limit reached while computing V* (--timeout 2 s)"]:
        failures.append(f"big component: --timeout 2 gave exit {run.returncode}, {len(run.stdout)} characters on "
                        f"standard output, last line {last!r}")
    if len(counts) < 3:
        failures.append(f"big component: V*'s progress showed {sorted(counts)}, not a count that grows")
    if elapsed > 30:
        failures.append(f"big component: --timeout 2 stopped after {elapsed:.1f} s")
    return failures


def chunky_instance(states=60, h=5, seed=5):
    """4 actions, 3 random successors each, the data every action at every
    state: 4^5 chunks from each of 60 states, about 75 MB in double."""
    import random
    rng = random.Random(seed)
    names = [str(s) for s in range(states)]
    transitions = {n: {a: {names[t]: p for t, p in zip(rng.sample(range(states), 3), ["1/3", "1/4", "5/12"])}
                       for a in "abcd"} for n in names}
    rewards = {n: {a: f"{rng.randint(0, 99)}/100" for a in "abcd"} for n in names}
    policy = {n: {a: "1/4" for a in "abcd"} for n in names}
    return {"format": "olc-mdp/1", "gamma": "9/10", "h": h, "states": names, "actions": list("abcd"),
            "transitions": transitions, "rewards": rewards,
            "data": {"components": [{"weight": 1, "start": {n: f"1/{states}" for n in names}, "policy": policy}]}}


def check_memory_limit(olc_check, olc_sweep, directory):
    path = directory / "chunky.json"
    path.write_text(json.dumps(chunky_instance()))
    failures = []
    # Without the limit it finishes (the instance is not simply broken) and
    # needs more than the limit: its peak resident set, from the kernel.
    run = subprocess.run([sys.executable, "-c",
                          "import resource, subprocess, sys; r = subprocess.run(sys.argv[1:], capture_output=True); "
                          "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)",
                          olc_check, "--scalar", "double", "--quiet", "--max-memory", "0", str(path)],
                         capture_output=True, text=True)
    code, peak_kib = (int(x) for x in run.stdout.split())
    if code != 0 or peak_kib < 40 * 1024:
        failures.append(f"memory: without a limit exit {code}, peak {peak_kib} KiB (expected 0 and over 40 MiB)")
    began = time.monotonic()
    run = subprocess.run([olc_check, "--scalar", "double", "--max-memory", "32", str(path)], capture_output=True,
                         text=True)
    elapsed = time.monotonic() - began
    lines = run.stderr.splitlines()
    if run.returncode != 2 or run.stdout or len(lines) != 1 \
            or not re.search(r"memory limit reached while computing [^;]+ \((\d+) MiB resident, limit 32 MiB\); "
                             r"raise --max-memory", lines[0]) \
            or int(re.search(r"\((\d+) MiB resident", lines[0]).group(1)) <= 32:
        failures.append(f"memory: --max-memory 32 gave exit {run.returncode}, {len(run.stdout)} characters on "
                        f"standard output, standard error {run.stderr[:300]!r}")
    if elapsed > 60:
        failures.append(f"memory: --max-memory 32 stopped after {elapsed:.1f} s")
    print(f"memory: peak {peak_kib >> 10} MiB without a limit; --max-memory 32: exit {run.returncode} after "
          f"{elapsed:.2f} s: {run.stderr.strip()}")
    run = subprocess.run([olc_sweep, "thm:bcvbiastight", "--max-memory", "1", "--quiet"], capture_output=True,
                         text=True)
    lines = run.stderr.splitlines()
    if run.returncode != 2 or len(lines) != 1 or "memory limit reached while computing" not in lines[0] \
            or "MiB resident, limit 1 MiB), after 0 rows of the sweep; raise --max-memory" not in lines[0]:
        failures.append(f"memory: olc_sweep --max-memory 1 gave exit {run.returncode}, standard error "
                        f"{run.stderr[:300]!r}")
    return failures


def run_on_pty(command):
    """Runs command with standard error on a pty; returns (exit, stdout, what the terminal got)."""
    master, slave = pty.openpty()
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=slave, stdin=subprocess.DEVNULL)
    os.close(slave)
    terminal = b""
    while True:
        ready, _, _ = select.select([master], [], [], 0.1)
        if ready:
            try:
                chunk = os.read(master, 65536)
            except OSError:  # the child closed the pty
                break
            if not chunk:
                break
            terminal += chunk
        elif process.poll() is not None:
            break
    stdout = process.stdout.read()
    process.wait()
    os.close(master)
    return process.returncode, stdout.decode(), terminal.decode(errors="replace")


def check_progress(olc_check, example):
    failures = []
    code, out, terminal = run_on_pty([olc_check, "--json", str(example)])
    if code != 0:
        failures.append(f"progress: exit {code}")
    try:
        json.loads(out)
    except ValueError:
        failures.append(f"progress: standard output is not the JSON report alone: {out[:200]!r}")
    # Stages of compute_facts (properties/facts.hpp), drawn on the terminal.
    for stage in ("olc_check: V*", "olc_check: olc", "olc_check: V_ac", "olc_check: Vhat+_ac"):
        if stage not in terminal:
            failures.append(f"progress: {stage!r} never drawn on the terminal: {terminal[:300]!r}")
    # The line is cleared before the report: the terminal's last text is blank.
    if terminal and terminal.rsplit("\r", 2)[-2].strip():
        failures.append(f"progress: the progress line is not cleared: {terminal[-200:]!r}")
    code, out, terminal = run_on_pty([olc_check, "--json", "--quiet", str(example)])
    if code != 0 or terminal:
        failures.append(f"progress: --quiet drew {terminal[:200]!r} (exit {code})")
    piped = subprocess.run([olc_check, "--json", str(example)], capture_output=True, text=True)
    if piped.returncode != 0 or piped.stderr:
        failures.append(f"progress: standard error not a terminal, yet got {piped.stderr[:200]!r}")
    forced = subprocess.run([olc_check, "--json", "--progress", "always", str(example)], capture_output=True,
                            text=True)
    if "olc_check: V*" not in forced.stderr:
        failures.append(f"progress: --progress always drew nothing: {forced.stderr[:200]!r}")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--olc-check", required=True)
    parser.add_argument("--olc-sweep", required=True)
    parser.add_argument("--example", required=True, help="a bundled example (quick)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as directory:
        failures = check_timeout(args.olc_check, pathlib.Path(directory))
        failures += check_sweep_timeout(args.olc_sweep, pathlib.Path(directory))
        failures += check_big_component(args.olc_check, pathlib.Path(directory))
        failures += check_memory_limit(args.olc_check, args.olc_sweep, pathlib.Path(directory))
    failures += check_progress(args.olc_check, args.example)
    for line in failures:
        print(line)
    print(f"check_run_control: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
