#!/usr/bin/python3
"""The previous release and this one on the same files: olc_check before and after the chunk index.

Builds the baseline olc_check once from --baseline COMMIT (default 9dcd9fc,
the commit before the index work): `git archive` of the commit into a cache
directory (default olc-bench-baseline-COMMIT in the temporary directory; no
worktree is left registered), then

  cmake -S DIR -B DIR/build -G Ninja -DCMAKE_BUILD_TYPE=Release -DOLC_UNITY_BUILD=ON
        -DOLC_PYTHON=OFF -DBUILD_TESTING=OFF
  ninja -j1 -C DIR/build olc_check

and reuses DIR/build/olc_check when it exists. The current binary is --current
(default build/olc_check of this checkout). Then, per case, the two run on the
same generated file interleaved (baseline, current, baseline, ... for
--repeat K), each as

  olc_check --scalar double|exact --threads 1 [--no-exact-recheck] [--no-chunks | --algorithms]
            --max-memory MiB [--max-chunks N] FILE

with standard output to a temporary file. --no-exact-recheck in double mode
so that a double run never re-decides rows in exact arithmetic (olc_check does
on instances of at most 200 states and 20000 chunks: FrozenLake h = 4);
--max-chunks only where the case has more than olc_check's default 10^6
pairs (FrozenLake h = 8: 64 * 4^8). Per run: wall time (monotonic clock, spawn
to exit), CPU time (user + sys of the child, os.wait4), peak RSS (ru_maxrss;
Linux keeps the high-water mark across the exec, so it never reads below this
script's own RSS at the fork, about 20 MB: printed as the floor), the exit
code (0 and 3 are finished analyses, 3 meaning a bound is VIOLATED; anything
else is a failure), and the 1-minute load average just before it starts: the
machine may be shared, so read CPU beside wall. A run past --timeout-seconds
(default 600) is killed and recorded as a timeout. --max-memory is 8192 MiB
unless given (olc_check's own 3584 could stop the largest cases rather than
time them). Every file is written before the first run.

Cases (--list; --cases a,b,... selects):

  random-N-hH        peer.py's random family (seed 1, gamma 0.9, a policy of 2
                     random actions per state from every state, n = h), double
  vstar-N            a V*-alone process: peer.py's own instance of the same
                     MDP (one data segment, h = 1) with --no-chunks, double; the
                     yardstick of "whole analysis / V*-alone process" (run
                     whenever a random case of the same N is)
  frozenlake-S-hH    frozenlake.py's FrozenLake 8x8 (epsilon-greedy data,
                     epsilon 1/5, gamma 99/100, every chunk supported), S =
                     double or exact
  algorithms-N-hH    the random family with --algorithms, double

From the current binary's text report: "supported (s_t, chunk) pairs: N" and,
when it prints one, "chunk index: P prefix nodes, W distribution entries" (W,
the work measure: over the supported (s_t, a_{t:t+k}) prefixes, k = 0..h, the
states their P_D and P°_D distributions reach). Tables (markdown), one per
group: CPU and wall of both, CPU ratio baseline / current, peak RSS, load,
pairs, W, current CPU ns per W entry, current peak RSS bytes per supported
pair, and for the random family the current whole process's CPU over the
V*-alone process's at the same size. With --repeat K the run of each binary
with the least CPU is shown (every run is logged as it ends).

  /usr/bin/python3 bench/index_bench.py [--baseline 9dcd9fc] [--current build/olc_check]
      [--cases random-1000-h1,frozenlake-double-h4] [--list] [--repeat 1] [--timeout-seconds 600]
      [--max-memory 8192] [--baseline-dir DIR] [--workdir DIR]
"""
import argparse
import os
import re
import shlex
import subprocess
import sys
import tempfile
import threading
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree for the imports below
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import frozenlake  # noqa: E402
from peer import generate  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_MAX_CHUNKS = 10**6  # olc_check's --max-chunks default
PAIRS = re.compile(rb"supported \(s_t, chunk\) pairs: (\d+)")
INDEX = re.compile(rb"chunk index: (\d+) prefix nodes, (\d+) distribution entries")


def fail(message):
    sys.exit(f"index_bench.py: {message}")


def case_list():
    """name -> (group, scalar, extra flags, writer(path) -> the pair count if known, states for V*-alone or None)."""
    cases = {}

    def random_family(n, h):
        def write(path):
            generate(path, n, 0.9, 1, h=h, n=h, data_actions=2)
        return write

    def vstar_alone(n):
        def write(path):
            generate(path, n, 0.9, 1)  # peer.py's instance: one segment, h = 1
        return write

    def lake(h):
        return lambda path: frozenlake.write(path, h)  # every chunk supported: 64 * 4^h pairs

    for h in (1, 2, 3, 4):
        cases[f"random-1000-h{h}"] = ("random", "double", [], random_family(1000, h), 1000)
    cases["random-10000-h3"] = ("random", "double", [], random_family(10000, 3), 10000)
    for n in (1000, 10000):
        cases[f"vstar-{n}"] = ("vstar", "double", ["--no-chunks"], vstar_alone(n), None)
    for scalar, hs in (("double", (4, 5, 6, 8)), ("exact", (4, 5, 6))):
        for h in hs:
            cases[f"frozenlake-{scalar}-h{h}"] = ("frozenlake-" + scalar, scalar, [], lake(h), None)
    cases["algorithms-10000-h2"] = ("algorithms", "double", ["--algorithms"], random_family(10000, 2), 10000)
    return cases


GROUPS = {
    "random": "Random family (peer.generate, seed 1, gamma 0.9, 2 data actions per state, n = h), double",
    "vstar": "V*-alone processes (peer.py's instance, h = 1, --no-chunks), double",
    "frozenlake-double": "FrozenLake 8x8 slippery, epsilon 1/5, gamma 99/100, double",
    "frozenlake-exact": "FrozenLake 8x8 slippery, epsilon 1/5, gamma 99/100, exact",
    "algorithms": "--algorithms on the random family, double",
}


def build_baseline(commit, cache):
    """The baseline olc_check, built once into cache from `git archive` of commit."""
    binary = os.path.join(cache, "build", "olc_check")
    if os.access(binary, os.X_OK):
        return binary
    if subprocess.run(["git", "-C", REPO, "rev-parse", "--verify", "--quiet", commit + "^{commit}"],
                      capture_output=True).returncode != 0:
        fail(f"{commit} is not a commit of {REPO}")
    if not os.path.exists(os.path.join(cache, "CMakeLists.txt")):
        os.makedirs(cache, exist_ok=True)
        print(f"baseline: git archive {commit} into {cache}", file=sys.stderr, flush=True)
        archive = subprocess.Popen(["git", "-C", REPO, "archive", "--format=tar", commit], stdout=subprocess.PIPE)
        untar = subprocess.run(["tar", "-x", "-C", cache], stdin=archive.stdout)
        archive.stdout.close()
        if archive.wait() != 0 or untar.returncode != 0:
            fail(f"git archive {commit} | tar -x -C {cache} failed")
    # One job: the machine's cores are shared (an interrupted build resumes here).
    env = dict(os.environ, CMAKE_BUILD_PARALLEL_LEVEL="1")
    for command in (["cmake", "-S", cache, "-B", os.path.join(cache, "build"), "-G", "Ninja",
                     "-DCMAKE_BUILD_TYPE=Release", "-DOLC_UNITY_BUILD=ON", "-DOLC_PYTHON=OFF", "-DBUILD_TESTING=OFF"],
                    ["ninja", "-j1", "-C", os.path.join(cache, "build"), "olc_check"]):
        print(f"baseline: {shlex.join(command)}", file=sys.stderr, flush=True)
        if subprocess.run(command, env=env, stdout=sys.stderr).returncode != 0:
            fail(f"building the baseline failed: {shlex.join(command)}")
    return binary


def run(command, timeout):
    """One run: {"wall", "cpu", "rss_mb", "code" (None on timeout), "load", "pairs", "index", "stderr"}."""
    load = os.getloadavg()[0]
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:  # files, not pipes: no child waits
        start = time.monotonic()
        child = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=out, stderr=err)
        timed_out = threading.Event()

        def kill():
            timed_out.set()
            child.kill()

        # A timer, not a polling loop: the wait below returns at the exit itself.
        timer = threading.Timer(timeout, kill)
        timer.daemon = True
        timer.start()
        _, status, usage = os.wait4(child.pid, 0)
        end = time.monotonic()
        timer.cancel()
        child.returncode = os.waitstatus_to_exitcode(status)  # reaped here: Popen must not wait again
        # A kill racing a normal exit does not make the run a timeout.
        killed = timed_out.is_set() and child.returncode == -9
        out.seek(0)
        err.seek(0)
        report, message = out.read(), err.read().decode("utf-8", "replace").strip()
    pairs, index = PAIRS.search(report), INDEX.search(report)
    return {
        "wall": end - start,
        "cpu": usage.ru_utime + usage.ru_stime,
        "rss_mb": usage.ru_maxrss / 1024,
        "code": None if killed else child.returncode,
        "load": load,
        "pairs": int(pairs.group(1)) if pairs else None,
        "index": (int(index.group(1)), int(index.group(2))) if index else None,
        "stderr": message.splitlines()[-1] if message else "",
    }


def ok(r):
    return r["code"] in (0, 3)


def status(r):
    if r["code"] is None:
        return "TIMEOUT"
    return {0: "ok", 3: "ok (exit 3: a bound VIOLATED)"}.get(r["code"], f"FAILED (exit {r['code']})")


def best(runs):
    """The finished run with the least CPU, else the last (a timeout or failure, shown as such)."""
    finished = [r for r in runs if ok(r)]
    return min(finished, key=lambda r: r["cpu"]) if finished else runs[-1]


def cell(r, value):
    """value (text) for a finished run, else what became of the run."""
    if ok(r):
        return value
    return "timeout" if r["code"] is None else f"exit {r['code']}"


def table(group, results, vstar_cpu):
    """One markdown table: a row per case of the group, from each binary's best run; then the notes."""
    print(f"\n{GROUPS[group]}\n")
    alone = group in ("random", "algorithms")
    header = ["case", "baseline CPU s", "current CPU s", "CPU ratio B/C", "baseline wall s", "current wall s",
              "peak RSS MB B / C", "load B / C", "pairs", "W", "C ns per W entry", "C bytes per pair"]
    header += ["C CPU / V*-alone CPU"] if alone else []
    print("| " + " | ".join(header) + " |\n" + "|---" * len(header) + "|")
    notes = []
    for name, n, runs in results:
        b, c = best(runs["baseline"]), best(runs["current"])
        pairs = c["pairs"] if ok(c) else b["pairs"] if ok(b) else None
        w = c["index"][1] if ok(c) and c["index"] else None
        cells = [name, cell(b, f"{b['cpu']:.2f}"), cell(c, f"{c['cpu']:.2f}"),
                 f"{b['cpu'] / c['cpu']:.2f}" if ok(b) and ok(c) and c["cpu"] > 0 else "-",
                 cell(b, f"{b['wall']:.2f}"), cell(c, f"{c['wall']:.2f}"),
                 " / ".join(cell(r, f"{r['rss_mb']:.0f}") for r in (b, c)),
                 f"{b['load']:.2f} / {c['load']:.2f}", "-" if pairs is None else str(pairs),
                 "-" if group == "vstar" or not ok(c) else "not reported" if w is None else str(w),
                 f"{c['cpu'] * 1e9 / w:.1f}" if w else "-",
                 f"{c['rss_mb'] * 1048576 / pairs:.0f}" if ok(c) and pairs else "-"]
        if alone:
            cells.append(f"{c['cpu'] / vstar_cpu[n]:.1f}" if ok(c) and vstar_cpu.get(n) else "-")
        print("| " + " | ".join(cells) + " |")
        for who in ("baseline", "current"):
            for i, r in enumerate(runs[who]):
                if status(r) != "ok":
                    notes.append(f"{name}: {who} run {i + 1} of {len(runs[who])}: {status(r)}"
                                 f"{': ' + r['stderr'] if r['stderr'] and not ok(r) else ''}")
        if ok(b) and ok(c) and b["pairs"] != c["pairs"]:
            notes.append(f"{name}: the two binaries report different numbers of pairs ({b['pairs']}, {c['pairs']})")
    if notes:
        print("\n" + "\n".join(f"- {line}" for line in notes))
    finished = [best(runs["current"]) for _, _, runs in results if ok(best(runs["current"]))]
    if group != "vstar" and finished and not any(r["index"] for r in finished):
        print("\nW not reported (no 'chunk index: P prefix nodes, W distribution entries' line in the current "
              "binary's report)")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--baseline", default="9dcd9fc", help="commit of the baseline (default 9dcd9fc)")
    parser.add_argument("--baseline-dir", help="its source and build cache (default olc-bench-baseline-COMMIT in the temporary directory)")
    parser.add_argument("--current", default=os.path.join(REPO, "build", "olc_check"),
                        help="the current olc_check (default: build/olc_check of this checkout)")
    parser.add_argument("--cases", help="comma-separated case names (default: all; --list shows them)")
    parser.add_argument("--list", action="store_true", help="print the cases and exit")
    parser.add_argument("--repeat", type=int, default=1, help="interleaved runs per binary and case (default 1)")
    parser.add_argument("--timeout-seconds", type=float, default=600, help="per run, then killed (default 600)")
    parser.add_argument("--max-memory", type=int, default=8192,
                        help="olc_check --max-memory of every run, MiB (default 8192; olc_check's own is 3584)")
    parser.add_argument("--workdir", help="where the generated files go (default: a temporary directory)")
    args = parser.parse_args()
    cases = case_list()
    if args.list:
        for name, (group, scalar, extra, _, _) in cases.items():
            print(f"{name:24} {scalar:6} {' '.join(extra)}")
        return
    selected = args.cases.split(",") if args.cases else list(cases)
    unknown = [name for name in selected if name not in cases]
    if unknown:
        fail(f"unknown case(s) {', '.join(unknown)} (--list shows them)")
    # The V*-alone process of each random size, for the last column.
    for n in sorted({cases[name][4] for name in selected if cases[name][4]}):
        if f"vstar-{n}" in cases and f"vstar-{n}" not in selected:
            selected.append(f"vstar-{n}")
    if args.repeat < 1 or args.timeout_seconds <= 0:
        fail("--repeat must be >= 1 and --timeout-seconds > 0")
    if not os.access(args.current, os.X_OK):
        fail(f"no olc_check at {args.current} (build it, or pass --current)")
    cache = args.baseline_dir or os.path.join(tempfile.gettempdir(), f"olc-bench-baseline-{args.baseline}")
    baseline = build_baseline(args.baseline, cache)
    binaries = {"baseline": baseline, "current": os.path.abspath(args.current)}
    for who, binary in binaries.items():
        version = subprocess.run([binary, "--version"], capture_output=True, text=True).stdout.strip()
        print(f"{who}: {binary} ({f'commit {args.baseline}, ' if who == 'baseline' else ''}{version})")
    workdir = args.workdir or tempfile.mkdtemp(prefix="olc-index-bench-")
    os.makedirs(workdir, exist_ok=True)
    commands = {}  # name -> the flags and file, every file written before any run (see the RSS floor below)
    for name in selected:
        group, scalar, extra, write, _ = cases[name]
        path = os.path.join(workdir, name + ".json")
        known_pairs = write(path)
        limits = ["--max-memory", str(args.max_memory)]
        if known_pairs and known_pairs > DEFAULT_MAX_CHUNKS:
            limits += ["--max-chunks", str(known_pairs)]
        flags = ["--scalar", scalar, "--threads", "1"] + (["--no-exact-recheck"] if scalar == "double" else [])
        commands[name] = flags + extra + limits + [path]
    # A child's ru_maxrss starts at this process's RSS at the fork: measured once, the files being written.
    floor = run(["/bin/true"], 10)["rss_mb"]
    print(f"files in {workdir}; --repeat {args.repeat}, --timeout-seconds {args.timeout_seconds:g}, "
          f"{os.cpu_count()} cores; peak RSS floor (this script's RSS at the fork) {floor:.0f} MB\n", flush=True)
    results = {}  # name -> {"baseline": [runs], "current": [runs]}
    for name in selected:
        runs = {"baseline": [], "current": []}
        for who, binary in binaries.items():
            print(f"    {shlex.join([binary] + commands[name])}", flush=True)
        for i in range(args.repeat):
            for who, binary in binaries.items():
                r = run([binary] + commands[name], args.timeout_seconds)
                runs[who].append(r)
                print(f"      {name} {who} #{i + 1}: load {r['load']:.2f} before; wall {r['wall']:.2f} s, CPU "
                      f"{r['cpu']:.2f} s, peak RSS {r['rss_mb']:.0f} MB, {status(r)}", flush=True)
        results[name] = runs
    vstar_cpu = {int(name.split("-")[1]): best(runs["current"])["cpu"]
                 for name, runs in results.items() if cases[name][0] == "vstar" and ok(best(runs["current"]))}
    for group in GROUPS:
        rows = [(name, cases[name][4], runs) for name, runs in results.items() if cases[name][0] == group]
        if rows:
            table(group, rows, vstar_cpu)


if __name__ == "__main__":
    main()
