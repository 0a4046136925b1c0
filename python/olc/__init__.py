"""olc from Python: load an instance, run olc_check's analysis, read every value.

    import olc
    inst = olc.load("examples/components.json")      # or from_dict, from_arrays
    report = inst.analyse()                           # scalar="exact", "mpfr" or "double"
    report.per_state("V_star")                        # Fractions in exact mode
    report.panel[0]["verdict"]

The instance is read by olc's own reader and importers, and the analysis is
olc_check's: a report holds the olc-report/2 object of `olc_check --json`
(docs/report-format.md) with every number as Python gives it exactly
(docs/python.md). A bad input raises ValueError with the reader's one line.
"""

import json
import os
from decimal import Decimal
from fractions import Fraction

from . import _olc

__all__ = ["Instance", "Report", "load", "from_dict", "from_arrays", "analyse"]
__version__ = _olc.version

SCALARS = ("exact", "rational", "mpfr", "double")


def _json_default(x):
    """Fractions as the reader's exact text; numpy arrays and scalars as lists and numbers."""
    if isinstance(x, Fraction):
        return str(x)  # "p/q" or an integer: olc-mdp/1 reads it exactly
    if hasattr(x, "tolist"):
        return x.tolist()
    raise TypeError(f"{type(x).__name__} is not a number olc can read")


def _dumps(obj):
    # Floats are written as repr() writes them, the shortest text that reads
    # back to the same double; the reader takes that text exactly (0.1 is 1/10).
    return json.dumps(obj, default=_json_default)


class Instance:
    """An instance read by olc's reader: its olc-mdp/1 text and a name for messages."""

    def __init__(self, text, name):
        info = _olc.describe(text, name)
        self.text = text
        self.name = name
        self.states = list(info["states"])
        self.actions = list(info["actions"])
        self.gamma = Fraction(info["gamma"])
        self.h = info["h"]
        self.n = info["n"]

    @property
    def num_states(self):
        return len(self.states)

    @property
    def num_actions(self):
        return len(self.actions)

    def to_dict(self):
        """The olc-mdp/1 object (numbers as the text gives them)."""
        return json.loads(self.text)

    def analyse(self, scalar="exact", digits=50, chunks=True, max_chunks=None, exact_recheck=True, threads=0,
                all_states=False, uncovered="chunk"):
        """olc_check --json with the same options: --scalar, --digits, --no-chunks,
        --max-chunks, --no-exact-recheck, --threads, --all-states, --uncovered."""
        text = _olc.analyse(
            self.text,
            self.name,
            str(scalar),
            int(digits),
            bool(chunks),
            _olc.max_chunks if max_chunks is None else int(max_chunks),
            bool(exact_recheck),
            int(threads),
            bool(all_states),
            str(uncovered),
        )
        return Report(json.loads(text))

    def __repr__(self):
        return (
            f"<olc.Instance {self.name}: {self.num_states} states, {self.num_actions} actions, "
            f"gamma = {self.gamma}, h = {self.h}, n = {self.n}>"
        )


def load(path):
    """An olc-mdp/1 file (docs/input-format.md)."""
    path = os.fspath(path)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return Instance(text, path)


def from_dict(instance):
    """The olc-mdp/1 object as a Python dict; numbers may be int, float (read as
    repr() writes it), Fraction or a "p/q" string."""
    return Instance(_dumps(instance), "dict")


def _nested(array):
    """A numpy array (or nested sequences) as nested lists."""
    return array.tolist() if hasattr(array, "tolist") else array


def from_arrays(P, R, gamma, h=1, n=None, pi=None, episodes=None, init=None, states=None, actions=None,
                snap="1e-12"):
    """pymdptoolbox's arrays P[A, S, S'] and R[S, A] (or R[S], R[A, S, S']) with a
    behaviour policy pi[S, A] (or {state: {action: p}}), recorded episodes, or
    by default the uniform behaviour; converted as `olc_check --from mdptoolbox`
    converts them (docs/importers.md): a printed probability within `snap` of a
    fraction that makes its row sum to 1 becomes that fraction; rewards are read
    as written (give Fractions for exact ones)."""
    model = {"P": _nested(P), "R": _nested(R)}
    if states is not None:
        model["states"] = [str(s) for s in states]
    if actions is not None:
        model["actions"] = [str(a) for a in actions]
    text = _olc.import_arrays(
        _dumps(model),
        gamma if isinstance(gamma, str) else _dumps(gamma).strip('"'),
        int(h),
        0 if n is None else int(n),
        None if pi is None else _dumps(_nested(pi)),
        None if episodes is None else _dumps(_nested(episodes)),
        [str(s) for s in (init or [])],
        snap if isinstance(snap, str) else _dumps(snap).strip('"'),
    )
    return Instance(text, "from_arrays")


def analyse(source, **options):
    """The report of an Instance, an olc-mdp/1 file path or dict (options: Instance.analyse)."""
    if not isinstance(source, Instance):
        source = from_dict(source) if isinstance(source, dict) else load(source)
    return source.analyse(**options)


def _is_point(x):
    return isinstance(x, dict) and x.keys() == {"value", "decimal"}


def _is_interval(x):
    return isinstance(x, dict) and x.keys() == {"lo", "hi"} and all(_is_point(v) for v in x.values())


# The executed values, intervals in per_state (docs/report-format.md).
_PER_STATE_INTERVALS = {"V_ac", "V_plus_ac", "V_bullet", "V_plus_n"}

_TRUTH = {"holds": True, "fails": False, "undecided": None}


class Report:
    """The olc-report/2 object of `olc_check --json` (docs/report-format.md).

    json    the object as olc_check prints it (every "value" its exact text);
    values  the same with every point {"value", "decimal"} replaced by its value:
            a Fraction in exact mode, a Decimal holding the MPFR value's printed
            digits exactly in mpfr mode, a float (the computed double) in double
            mode; an interval stays {"lo": x, "hi": y};
    panel   the theorem panel, one dict per result (see Report.panel).
    """

    def __init__(self, report):
        self.json = report
        self.scalar = report["scalar"]
        number = {"exact": Fraction, "mpfr": Decimal, "double": float}[self.scalar]

        def convert(x):
            if _is_point(x):
                return number(x["value"])
            if isinstance(x, dict):
                return {k: convert(v) for k, v in x.items()}
            if isinstance(x, list):
                return [convert(v) for v in x]
            return x

        self.values = convert(report)
        self.states = list(report["per_state"].keys())

    def __getitem__(self, key):
        return self.values[key]

    def per_state(self, quantity):
        """`quantity` (a key of per_state: "V_star", "V_ac", ...) at every state,
        in state order: values, {"lo", "hi"} intervals, or None where it does
        not exist."""
        return [self.values["per_state"][s][quantity] for s in self.states]

    def array(self, quantity):
        """`quantity` at every state as a numpy float array: shape (S,) for a
        point, (S, 2) [lo, hi] for an interval; NaN where it does not exist.
        From each point's "decimal" (the nearest double): for reading and
        plotting, not for exact comparisons."""
        import numpy as np

        raw = [self.json["per_state"][s][quantity] for s in self.states]
        if not all(x is None or _is_point(x) or _is_interval(x) for x in raw):
            raise ValueError(f"{quantity}: not a number or an interval per state")
        interval = quantity in _PER_STATE_INTERVALS or any(_is_interval(x) for x in raw)

        def decimal(p):
            return np.nan if p is None or p["decimal"] is None else p["decimal"]

        if interval:
            return np.array([[np.nan, np.nan] if x is None else [decimal(x["lo"]), decimal(x["hi"])] for x in raw])
        return np.array([decimal(x) for x in raw], dtype=float)

    @property
    def panel(self):
        """One dict per result, in the report's order: label, statement, checked,
        informational, evaluated, not_evaluated, hypotheses_hold (True, False,
        or None when undecided within rounding), hypotheses [{name, holds,
        constant, error, witness}], verdict (docs/verdicts.md), holds, bound and
        actual (of the main inequality, checks[0]; None when not evaluated),
        checks (every inequality with its bound, actual, margin, errors and
        verdict), recheck, note."""
        rows = []
        for label, row in self.values["theorems"].items():
            entry = dict(row)
            entry["hypotheses_hold"] = _TRUTH[row["hypotheses_hold"]]
            entry["hypotheses"] = [dict(h, holds=_TRUTH[h["holds"]]) for h in row["hypotheses"]]
            main = row["checks"][0] if row["checks"] else None
            entry["bound"] = main["bound"] if main else None
            entry["actual"] = main["actual"] if main else None
            rows.append(entry)
        return rows

    @property
    def summary(self):
        """{"line": the summary line, "counts": {verdict: rows}}."""
        return self.values["summary"]

    def __repr__(self):
        return f"<olc.Report ({self.scalar}): {self.summary['line']}>"
