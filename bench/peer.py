#!/usr/bin/python3
"""V* alone against a peer: olc_check against pymdptoolbox's value iteration.

Generates random sparse MDPs (4 actions, 3 to 5 successors per (s, a),
probabilities and rewards with two decimals, so the files read the same
exactly and in double) with the smallest data the format allows (one segment
of length 1 on a self-loop of state 0, h = n = 1), then runs on the same
files, interleaved:

  olc:  olc_check --scalar double --no-chunks FILE
  peer: pymdptoolbox's mdp.ValueIteration (same gamma, its default stopping
        rule: span of V_k+1 - V_k below 0.01 (1 - gamma) / gamma) on scipy
        sparse CSR matrices, after reading the same JSON

each under /usr/bin/time -v, and prints wall time, peak RSS and the ratios.
The peer's stopping rule is not a certified bound (olc's is, relative 1e-11,
docs/verdicts.md), so the peer does less: the ratio is what olc pays over it.

The peer is never part of olc: it is a checkout of
github.com/sawcordwell/pymdptoolbox somewhere outside this repository, given
by --peer DIR or the environment variable PYMDPTOOLBOX (DIR/src/mdptoolbox
must exist), with numpy and scipy importable by /usr/bin/python3 (Debian:
python3-numpy python3-scipy).

  /usr/bin/python3 bench/peer.py --peer DIR [--olc-check build/olc_check]
      [--sizes 1000,10000,100000] [--huge] [--gammas 0.9,0.99] [--repeat 1]
"""
import argparse
import json
import os
import random
import re
import subprocess
import sys
import tempfile
import time

ACTIONS = ["a", "b", "c", "d"]


def generate(path, num_states, gamma, seed, h=1, n=None, data_actions=0):
    """Writes one instance; returns the number of transitions.

    The defaults are peer.py's instance: h = 1 and one data segment on the
    self-loop of state 0. data_actions = k > 0 replaces the data by one
    stationary policy at every state (k random actions, two-decimal
    probabilities) started uniformly from every state: closed under any h, and
    every state has chunks for the chunk stages to work on. n is written only
    when given (the format's default is h). The MDP is the same either way."""
    rng = random.Random(seed)
    transitions = {}
    rewards = {}
    count = 0
    for s in range(num_states):
        row = {}
        rrow = {}
        for a in ACTIONS:
            m = rng.randint(3, 5)
            successors = rng.sample(range(num_states), m) if num_states >= m else list(range(num_states))
            if s == 0 and a == "a" and 0 not in successors:
                successors[0] = 0  # the data's self-loop
            cuts = sorted(rng.sample(range(1, 100), len(successors) - 1))
            parts = [b - a_ for a_, b in zip([0] + cuts, cuts + [100])]
            row[a] = {str(t): p / 100 for t, p in zip(successors, parts)}
            rrow[a] = rng.randint(0, 100) / 100
            count += len(successors)
        transitions[str(s)] = row
        rewards[str(s)] = rrow
    data = {"segments": [{"states": ["0", "0"], "actions": ["a"]}]}
    if data_actions > 0:
        policy = {}
        for s in range(num_states):
            chosen = rng.sample(ACTIONS, data_actions)
            cuts = sorted(rng.sample(range(1, 100), data_actions - 1))
            policy[str(s)] = {action: (hi - lo) / 100 for action, lo, hi in zip(chosen, [0] + cuts, cuts + [100])}
        start = {str(s): f"1/{num_states}" for s in range(num_states)}
        data = {"components": [{"weight": 1, "start": start, "policy": policy}]}
    instance = {
        "format": "olc-mdp/1",
        "gamma": gamma,
        "h": h,
        **({"n": n} if n is not None else {}),
        "states": [str(s) for s in range(num_states)],
        "actions": ACTIONS,
        "transitions": transitions,
        "rewards": rewards,
        "data": data,
    }
    with open(path, "w") as f:
        json.dump(instance, f, separators=(",", ":"))
    return count


def run_peer(path):
    """Child process: reads the JSON, builds the sparse model, solves."""
    import numpy as np
    import scipy.sparse as sp
    from mdptoolbox import mdp

    start = time.perf_counter()
    with open(path) as f:
        instance = json.load(f)
    index = {name: i for i, name in enumerate(instance["states"])}
    n = len(index)
    P, R = [], np.zeros((n, len(instance["actions"])))
    for ai, a in enumerate(instance["actions"]):
        rows, cols, vals = [], [], []
        for s, row in instance["transitions"].items():
            si = index[s]
            for t, p in row[a].items():
                rows.append(si)
                cols.append(index[t])
                vals.append(float(p))
            R[si, ai] = float(instance["rewards"][s][a])
        P.append(sp.csr_matrix((vals, (rows, cols)), shape=(n, n)))
    read = time.perf_counter()
    # Two parts of the peer do not scale to these sizes, and neither is its
    # value iteration: the input check builds an S x S dense array from a
    # sparse row sum (numpy broadcasting), and the a-priori iteration bound
    # (_boundIter) fills A x S dense columns for each of the S states. The
    # check is skipped (the generator writes stochastic rows) and the bound
    # left at the default max_iter = 1000; the stopping rule is unchanged.
    mdp.ValueIteration._boundIter = lambda self, epsilon: None
    vi = mdp.ValueIteration(P, R, float(instance["gamma"]), skip_check=True)
    vi.run()
    done = time.perf_counter()
    print(f"peer read {read - start:.3f} s, solve {done - read:.3f} s, {vi.iter} iterations, V[0] {vi.V[0]:.12g}")


def module_version(name):
    """The version of a module as the peer's interpreter imports it."""
    run = subprocess.run([sys.executable, "-c", f"import {name}; print({name}.__version__)"], capture_output=True,
                         text=True)
    return run.stdout.strip() or "(not importable)"


def timed(command, env=None):
    """Runs command under /usr/bin/time -v: (wall s, peak RSS MB, stdout, stderr)."""
    result = subprocess.run(["/usr/bin/time", "-v"] + command, capture_output=True, text=True, env=env)
    if result.returncode != 0:
        sys.exit(f"peer.py: {' '.join(command)} failed ({result.returncode}): {result.stderr.strip()[-2000:]}")
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", result.stderr)
    hours, minutes, seconds = wall.groups()
    elapsed = int(hours or 0) * 3600 + int(minutes) * 60 + float(seconds)
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", result.stderr).group(1)) / 1024
    return elapsed, rss, result.stdout, result.stderr


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--run-peer":
        return run_peer(sys.argv[2])
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--peer", default=os.environ.get("PYMDPTOOLBOX"),
                        help="checkout of sawcordwell/pymdptoolbox (expects DIR/src/mdptoolbox); "
                        "default: $PYMDPTOOLBOX")
    parser.add_argument("--olc-check", default=os.path.join(repo, "build", "olc_check"))
    parser.add_argument("--sizes", default="1000,10000,100000", help="numbers of states, comma-separated")
    parser.add_argument("--huge", action="store_true", help="also 10^6 states (about 16 M transitions in olc: slow)")
    parser.add_argument("--gammas", default="0.9,0.99")
    parser.add_argument("--repeat", type=int, default=1, help="interleaved runs per file (the best is reported)")
    parser.add_argument("--workdir", help="where the generated files go (default: a temporary directory)")
    parser.add_argument("--olc-args", default="", help="extra olc_check arguments, space-separated")
    args = parser.parse_args()
    if not args.peer or not os.path.isdir(os.path.join(args.peer, "src", "mdptoolbox")):
        sys.exit("peer.py: give a checkout of github.com/sawcordwell/pymdptoolbox with --peer DIR or "
                 "PYMDPTOOLBOX=DIR (DIR/src/mdptoolbox must exist)")
    if not os.access(args.olc_check, os.X_OK):
        sys.exit(f"peer.py: no olc_check at {args.olc_check} (build it, or pass --olc-check)")
    sizes = [int(x) for x in args.sizes.split(",")] + ([1000000] if args.huge else [])
    gammas = [float(x) for x in args.gammas.split(",")]
    workdir = args.workdir or tempfile.mkdtemp(prefix="olc-peer-")
    os.makedirs(workdir, exist_ok=True)
    env = dict(os.environ, PYTHONPATH=os.path.join(os.path.abspath(args.peer), "src"))
    revision = subprocess.run(["git", "-C", args.peer, "rev-parse", "HEAD"], capture_output=True, text=True)
    setup = os.path.join(args.peer, "setup.py")
    declared = re.search(r'version="([^"]+)"', open(setup).read()) if os.path.exists(setup) else None
    print(f"peer: pymdptoolbox {declared.group(1) if declared else '(no version in setup.py)'} at {args.peer} "
          f"({revision.stdout.strip() or 'not a git work tree: its commit is not known here'}); "
          f"numpy {module_version('numpy')}, scipy {module_version('scipy')}")
    print("olc: whole olc_check run; peer: whole process (reading the JSON in Python included) and its solve "
          "alone; x: olc / peer")
    print(f"{'states':>8} {'trans':>9} {'gamma':>5} | {'olc s':>7} {'olc MB':>7} {'B/tr':>5} | "
          f"{'peer s':>7} {'solve s':>7} {'peer MB':>7} | {'time x':>6} {'solve x':>7} {'mem x':>6}")
    for n in sizes:
        for gamma in gammas:
            path = os.path.join(workdir, f"random_{n}_{gamma}.json")
            transitions = generate(path, n, gamma, seed=n)
            limits = []  # 10^6 states pass olc_check's default input limits: raised, only then
            if os.path.getsize(path) > 64 << 20 or transitions > 10**7:
                limits = ["--max-input-bytes", str(2 * os.path.getsize(path)), "--max-transitions", str(2 * transitions)]
            best_olc = best_peer = None
            for _ in range(args.repeat):
                olc = timed([args.olc_check, "--scalar", "double", "--no-chunks"] + limits + args.olc_args.split() +
                            [path])
                peer = timed([sys.executable, os.path.abspath(__file__), "--run-peer", path], env=env)
                best_olc = olc if best_olc is None or olc[0] < best_olc[0] else best_olc
                best_peer = peer if best_peer is None or peer[0] < best_peer[0] else best_peer
            solve = float(re.search(r"solve ([\d.]+) s", best_peer[2]).group(1))
            print(f"{n:>8} {transitions:>9} {gamma:>5} | {best_olc[0]:>7.2f} {best_olc[1]:>7.0f} "
                  f"{best_olc[1] * 1048576 / transitions:>5.0f} | {best_peer[0]:>7.2f} {solve:>7.3f} "
                  f"{best_peer[1]:>7.0f} | {best_olc[0] / best_peer[0]:>6.2f} {best_olc[0] / max(solve, 1e-3):>7.1f} "
                  f"{best_olc[1] / best_peer[1]:>6.2f}")
            print(f"         {best_peer[2].strip()}")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
