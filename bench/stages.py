#!/usr/bin/python3
"""The whole analysis, stage by stage: olc_check's stages as states and h grow.

Generates random sparse MDPs with peer.py's generator (4 actions, 3 to 5
successors per (s, a), two-decimal probabilities and rewards) whose data is one
stationary policy at every state (--data-actions random actions per state,
two-decimal probabilities) started uniformly from every state, so that every
state has chunks for the chunk stages to work on, with n = h. Then runs

  olc_check --scalar double --progress always FILE   (stdout to a temporary file)

and once per file of the states sweep with --no-chunks as well. What is
measured, per run:

  stages   olc_check's run control draws "olc_check: STAGE [done/total]" on
           standard error, one line redrawn with "\\r", once when a stage
           begins and then at most every 200 ms; the line is cleared (blanks)
           when the analysis is done, before the report is written. The
           script reads standard error unbuffered and stamps each draw with
           its own monotonic clock on arrival: a stage's wall time is the next
           stage's first draw minus its own (the last stage ends at the clear,
           so it includes evaluating the results and formatting the report).
           "(reading)" is from the spawn to the first draw (exec, reading and
           checking the file); "(output, exit)" from the clear to the exit.
           The stamps are late by the pipe's and the scheduler's latency, so a
           stage shorter than --resolution (default 0.01 s) is shown as
           "< res", and no growth exponent or factor is computed from it.
           On instances of at most 200 states olc_check may analyse twice
           (its exact re-check of rows undecided within rounding): the stages
           then recur, their times are summed and the table says so.
  process  wall time (spawn to exit, the script's clock), CPU time (user +
           sys of the child, from os.wait4) and peak RSS (ru_maxrss); the
           supported (s_t, chunk) pairs from the text report (standard output,
           to a temporary file).
  V* alone a whole olc_check --no-chunks process on peer.py's own instance of
           the same MDP (same seed; one data segment, h = 1): reading the file,
           V* and little else, the other yardstick for "whole analysis / V*".

Tables (markdown): seconds per stage and size, the log-log slope in states
between consecutive sizes and the least-squares slope over all sizes; seconds
per stage and h, and the factor t(h+1) / t(h); the ratio of the whole run (and
of the analysis alone: first stage to the clear) to the V* stage. Stage times
are wall times: on a machine with other load, compare them with the CPU
column. One run per point unless --repeat (then the run with the least CPU).

  /usr/bin/python3 bench/stages.py [--olc-check build/olc_check]
      [--sizes 1000,3000,10000] [--large] [--h-values 1,2,3] [--h4]
      [--h-sizes 1000,10000] [--h 3] [--gamma 0.9] [--data-actions 2]
"""
import argparse
import contextlib
import io
import math
import os
import re
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree for the import below
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from peer import generate  # noqa: E402  (one generator for both scripts)

READING = "(reading)"
OUTPUT = "(output, exit)"
DRAW = re.compile(r"olc_check: (.+?)(?: \d+(?:/\d+)?)?")


def fail(message):
    sys.exit(f"stages.py: {message}")


def parse_draws(events, path):
    """(arrival time, text) chunks of standard error -> [(time, stage or None for the clear)]."""
    draws = []
    current, current_time = None, None
    for arrival, text in events:
        for i, piece in enumerate(text.split("\r")):
            if i > 0:  # a "\r": the previous draw is complete, a new one starts now
                if current is not None:
                    draws.append((current_time, current))
                current, current_time = "", arrival
            elif current is None:
                if piece.strip():
                    fail(f"{path}: standard error before any progress line: {piece.strip()[:200]!r}")
                continue
            current += piece
    if current:  # the clear ends with a "\r" followed by nothing
        draws.append((current_time, current))
    stages = []
    for stamp, line in draws:
        if line == "":
            fail(f"{path}: an empty progress line (a draw is text, the clear is blanks)")
        line = line.rstrip(" ")
        if line == "":
            stages.append((stamp, None))  # the clear: blanks over the last draw
            continue
        match = DRAW.fullmatch(line)
        if not match:
            fail(f"{path}: cannot parse the progress line {line[:200]!r}")
        stages.append((stamp, match.group(1)))
    return stages


def run(olc_check, path, extra):
    """One olc_check run: {"stages": {name: s}, "order": [...], "wall", "cpu", "rss_mb", "analysis"}."""
    command = [olc_check, "--scalar", "double", "--progress", "always"] + extra + [path]
    start = time.monotonic()
    report = tempfile.TemporaryFile()  # a file, not a pipe: the child never waits on it
    child = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=report, stderr=subprocess.PIPE)
    fd = child.stderr.fileno()
    events, raw = [], b""
    while True:
        data = os.read(fd, 65536)
        now = time.monotonic()
        if not data:
            break
        raw += data
        events.append((now, data.decode("utf-8", "replace")))
    _, status, usage = os.wait4(child.pid, 0)
    end = time.monotonic()
    child.returncode = os.waitstatus_to_exitcode(status)
    child.stderr.close()
    # 3: a bound certainly violated, a finished analysis (and news: reported).
    if child.returncode not in (0, 3):
        last = raw.decode("utf-8", "replace").replace("\r", "\n").strip().splitlines()
        fail(f"{' '.join(command)} failed ({child.returncode}): {last[-1] if last else 'no message'}")
    report.seek(0)
    pairs = re.search(rb"supported \(s_t, chunk\) pairs: (\d+)", report.read())
    report.close()
    if pairs is None and "--no-chunks" not in extra:
        fail(f"{path}: no 'supported (s_t, chunk) pairs' line in olc_check's report")
    draws = parse_draws(events, path)
    if not draws or draws[0][1] is None:
        fail(f"{path}: no progress line on standard error (is --progress always supported?)")
    # The clear ("\r", blanks, "\r") comes once, after every stage.
    cleared = next((i for i, d in enumerate(draws) if d[1] is None), None)
    if cleared is None or cleared != len(draws) - 1:
        fail(f"{path}: the progress line was not cleared at the end, after every stage")
    clear_time = draws[cleared][0]
    draws = draws[:cleared] + [(clear_time, "")]
    stages, order = {READING: draws[0][0] - start}, [READING]
    previous_time, previous = draws[0][0], draws[0][1]
    analyses = 1  # the first stage again: a second analysis (the exact re-check), its stages summed in
    for stamp, name in draws[1:]:
        if name == previous:
            continue  # a redraw of the same stage (a progress update)
        analyses += name == draws[0][1]
        if previous not in stages:
            order.append(previous)
        stages[previous] = stages.get(previous, 0.0) + stamp - previous_time
        previous_time, previous = stamp, name
    stages[OUTPUT] = end - clear_time
    order.append(OUTPUT)
    return {
        "stages": stages,
        "order": order,
        "wall": end - start,
        "cpu": usage.ru_utime + usage.ru_stime,
        "rss_mb": usage.ru_maxrss / 1024,
        "analysis": clear_time - draws[0][0],
        "violated": child.returncode == 3,
        "pairs": int(pairs.group(1)) if pairs else None,
        "analyses": analyses,
    }


def best_run(olc_check, path, extra, repeat):
    runs = [run(olc_check, path, extra) for _ in range(repeat)]
    return min(runs, key=lambda r: r["cpu"])


def seconds(value, resolution):
    if value is None:
        return "-"
    return f"< {resolution:g}" if value < resolution else f"{value:.2f}"


def slope(xs, ts, resolution):
    """Least-squares slope of log t against log x; None if any t is below the resolution."""
    if len(xs) < 2 or any(t is None or t < resolution for t in ts):
        return None
    lx, lt = [math.log(x) for x in xs], [math.log(t) for t in ts]
    mx, mt = sum(lx) / len(lx), sum(lt) / len(lt)
    return sum((a - mx) * (b - mt) for a, b in zip(lx, lt)) / sum((a - mx) ** 2 for a in lx)


def merged_order(runs):
    order = []
    for r in runs:
        for name in r["order"]:
            if name not in order:
                # keep the output pseudo-stage last whatever the runs saw
                order.insert(order.index(OUTPUT) if OUTPUT in order and name != OUTPUT else len(order), name)
    return order


PROCESS_ROWS = [("whole process, wall", "wall", "{:.2f}"), ("whole process, CPU (user+sys)", "cpu", "{:.2f}"),
                ("peak RSS, MB", "rss_mb", "{:.0f}"), ("supported (s_t, chunk) pairs", "pairs", "{}")]


def table(title, header, columns, runs, resolution, growth):
    """Prints one markdown table: a row per stage, a column per run, then the growth columns."""
    print(f"\n{title}\n")
    names = merged_order(runs)
    growth_header, growth_cells = growth
    print("| stage | " + " | ".join(f"{header} {c}" for c in columns) + " | " + " | ".join(growth_header) + " |")
    print("|---" * (1 + len(columns) + len(growth_header)) + "|")
    for name in names:
        ts = [r["stages"].get(name) for r in runs]
        cells = [seconds(t, resolution) if t is not None else "not shown" for t in ts]
        print(f"| {name} | " + " | ".join(cells) + " | " + " | ".join(growth_cells(ts)) + " |")
    for label, key, form in PROCESS_ROWS:
        values = [r[key] for r in runs]
        if None in values:
            continue  # no supported pairs in the report (--no-chunks)
        print(f"| {label} | " + " | ".join(form.format(v) for v in values) + " | " +
              " | ".join(growth_cells(values)) + " |")
    for c, r in zip(columns, runs):
        if r["analyses"] > 1:
            print(f"\n{header} {c}: {r['analyses']} analyses (olc_check's exact re-check of rows undecided within "
                  "rounding, at most 200 states): their stage times are summed; --olc-args --no-exact-recheck "
                  "leaves it out")


def state_growth(sizes, resolution):
    header = [f"slope {a}->{b}" for a, b in zip(sizes, sizes[1:])] + ["least-squares slope"]

    def cells(ts):
        out = []
        for (a, ta), (b, tb) in zip(zip(sizes, ts), zip(sizes[1:], ts[1:])):
            s = slope([a, b], [ta, tb], resolution)
            out.append("< res" if s is None else f"{s:.2f}")
        s = slope(sizes, ts, resolution)
        out.append("< res" if s is None else f"{s:.2f}")
        return out

    return header, cells


def h_growth(hs, resolution):
    header = [f"t(h={b}) / t(h={a})" for a, b in zip(hs, hs[1:])]

    def cells(ts):
        out = []
        for ta, tb in zip(ts, ts[1:]):
            if ta is None or tb is None or ta < resolution or tb < resolution:
                out.append("< res")
            else:
                out.append(f"{tb / ta:.2f}")
        return out

    return header, cells


def ratio_line(label, r, resolution):
    v_star = r["stages"].get("V*")
    if v_star is None:
        return f"| {label} | no V* stage shown | - | - |"
    if v_star < resolution:
        return (f"| {label} | < {resolution:g} | > {r['wall'] / resolution:.0f} (V* < res) | "
                f"> {r['analysis'] / resolution:.0f} (V* < res) |")
    return f"| {label} | {v_star:.3f} | {r['wall'] / v_star:.1f} | {r['analysis'] / v_star:.1f} |"


def main():
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--olc-check", default=os.path.join(repo, "build", "olc_check"),
                        help="the olc_check binary (default: build/olc_check of this checkout)")
    parser.add_argument("--sizes", default="1000,3000,10000",
                        help="numbers of states of the states sweep, comma-separated (default 1000,3000,10000)")
    parser.add_argument("--large", action="store_true",
                        help="add 30000 and 100000 states to the states sweep (peak RSS grows about linearly from "
                        "1.4 GB at 10^4 states, h = 3, --data-actions 2: 10^5 states needs more than 14 GB)")
    parser.add_argument("--h", type=int, default=3, help="chunk length h (= n) of the states sweep (default 3)")
    parser.add_argument("--h-values", default="1,2,3", help="values of h (= n) of the h sweep (default 1,2,3)")
    parser.add_argument("--h4", action="store_true",
                        help="add h = 4 to the h sweep (time and memory grew about 9 to 12 times from h = 2 to 3)")
    parser.add_argument("--h-sizes", default="1000,10000",
                        help="numbers of states of the h sweep, comma-separated; '' for no h sweep "
                        "(default 1000,10000)")
    parser.add_argument("--gamma", type=float, default=0.9, help="discount (default 0.9)")
    parser.add_argument("--data-actions", type=int, default=2,
                        help="actions of the data's policy at each state, 1 to 4 (default 2)")
    parser.add_argument("--resolution", type=float, default=0.01,
                        help="seconds below which a stage time is shown as '< res' and not used for growth "
                        "(default 0.01: the lateness of a progress line's arrival stamp under load)")
    parser.add_argument("--repeat", type=int, default=1,
                        help="runs per point; the one with the least CPU time is reported (default 1)")
    parser.add_argument("--workdir", help="where the generated files go (default: a temporary directory)")
    parser.add_argument("--olc-args", default="", help="extra olc_check arguments, space-separated")
    args = parser.parse_args()
    if not os.access(args.olc_check, os.X_OK):
        fail(f"no olc_check at {args.olc_check} (build it, or pass --olc-check)")
    try:
        sizes = [int(x) for x in args.sizes.split(",")] + ([30000, 100000] if args.large else [])
        h_values = [int(x) for x in args.h_values.split(",")] + ([4] if args.h4 else [])
        h_sizes = [int(x) for x in args.h_sizes.split(",")] if args.h_sizes else []
    except ValueError as e:
        fail(f"--sizes, --h-values and --h-sizes take comma-separated whole numbers ({e})")
    if min(sizes + h_sizes) < 1 or min(h_values + [args.h]) < 1:
        fail("numbers of states and h must be >= 1")
    if not 1 <= args.data_actions <= 4:
        fail("--data-actions must be 1 to 4")
    if args.repeat < 1 or args.resolution <= 0:
        fail("--repeat must be >= 1 and --resolution > 0")
    workdir = args.workdir or tempfile.mkdtemp(prefix="olc-stages-")
    os.makedirs(workdir, exist_ok=True)
    extra = args.olc_args.split()
    files = {}

    def instance(n, h):
        if (n, h) not in files:
            path = os.path.join(workdir, f"random_{n}_h{h}.json")
            transitions = generate(path, n, args.gamma, seed=n, h=h, n=h, data_actions=args.data_actions)
            files[(n, h)] = (path, transitions)
        return files[(n, h)]

    results = {}

    def measure(n, h, chunks=True):
        key = (n, h, chunks)
        if key not in results:
            path, transitions = instance(n, h)
            r = best_run(args.olc_check, path, extra + ([] if chunks else ["--no-chunks"]), args.repeat)
            r["transitions"] = transitions
            r["bytes"] = os.path.getsize(path)
            results[key] = r
            print(f"  measured {n} states, h = {h}{'' if chunks else ', --no-chunks'}: wall {r['wall']:.2f} s, "
                  f"CPU {r['cpu']:.2f} s{' (a bound reported VIOLATED)' if r['violated'] else ''}",
                  file=sys.stderr, flush=True)
        return results[key]

    v_star_alone = {}

    def measure_v_star_alone(n):
        """peer.py's instance of the same MDP (same seed): V* and little else, --no-chunks."""
        if n not in v_star_alone:
            path = os.path.join(workdir, f"random_{n}_v_star_alone.json")
            generate(path, n, args.gamma, seed=n)
            v_star_alone[n] = best_run(args.olc_check, path, extra + ["--no-chunks"], args.repeat)
        return v_star_alone[n]

    # The tables go to standard output only once every run has succeeded.
    tables = io.StringIO()
    with contextlib.redirect_stdout(tables):
        report(args, sizes, h_values, h_sizes, measure, measure_v_star_alone, results)
    sys.stdout.write(tables.getvalue())


def report(args, sizes, h_values, h_sizes, measure, measure_v_star_alone, results):
    print(f"olc_check: {args.olc_check}; gamma {args.gamma}; data: a policy with {args.data_actions} action(s) "
          f"per state from every state; n = h; --scalar double --progress always; times in seconds, wall "
          f"(stages: from the progress lines' arrival); resolution {args.resolution:g} s")
    by_size = [measure(n, args.h) for n in sizes]
    no_chunks = [measure(n, args.h, chunks=False) for n in sizes]
    print("\n| states | transitions | file MB | supported (s_t, chunk) pairs | olc s per 10^5 pairs "
          "| olc_star s per 10^5 pairs |\n|---|---|---|---|---|---|")
    for n, r in zip(sizes, by_size):
        per_pairs = [seconds(r["stages"].get(q), args.resolution) if r["stages"].get(q, 0) < args.resolution else
                     f"{r['stages'][q] / r['pairs'] * 1e5:.3f}" for q in ("olc", "olc_star")]
        print(f"| {n} | {r['transitions']} | {r['bytes'] / 1e6:.1f} | {r['pairs']} | {' | '.join(per_pairs)} |")
    table(f"Stages in states, h = n = {args.h}:", "n =", sizes, by_size, args.resolution,
          state_growth(sizes, args.resolution))
    table(f"The same files with --no-chunks (h = n = {args.h}):", "n =", sizes, no_chunks, args.resolution,
          state_growth(sizes, args.resolution))
    for n in h_sizes:
        by_h = [measure(n, h) for h in h_values]
        table(f"Stages in h (= n), {n} states:", "h =", h_values, by_h, args.resolution,
              h_growth(h_values, args.resolution))
    print("\nWhole analysis against V* alone: the V* stage of the run itself, and a whole olc_check process on "
          "peer.py's instance of the same MDP (one data segment, h = 1, --no-chunks: reading the file, V* and "
          "little else):\n")
    print("| run | V* stage s | whole process / V* stage | analysis (first stage to clear) / V* stage "
          "| V*-alone process s (CPU s) | whole process / V*-alone process |\n|---|---|---|---|---|---|")
    for (n, h, chunks), r in sorted(results.items(), key=lambda kv: (not kv[0][2], kv[0][1], kv[0][0])):
        alone = measure_v_star_alone(n)
        print(ratio_line(f"{n} states, h = {h}{'' if chunks else ', --no-chunks'}", r, args.resolution) +
              f" {alone['wall']:.2f} ({alone['cpu']:.2f}) | {r['wall'] / alone['wall']:.1f} |")


if __name__ == "__main__":
    main()
