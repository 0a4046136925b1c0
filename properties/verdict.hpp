// Verdicts that respect the arithmetic (docs/verdicts.md). In exact mode a
// comparison is decided by exact equality and order; in the floating modes
// every compared quantity carries a certified error bound, and a comparison
// that the error bound cannot decide is "undecided", never a guess.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "mdp/scalar.hpp"

namespace olc {

enum class Truth { yes, no, undecided };

inline const char* truth_text(Truth t) {
  switch (t) {
    case Truth::yes:
      return "holds";
    case Truth::no:
      return "does NOT hold";
    default:
      return "undecided within rounding";
  }
}

inline Truth truth_and(Truth a, Truth b) {
  if (a == Truth::no || b == Truth::no) return Truth::no;
  if (a == Truth::undecided || b == Truth::undecided) return Truth::undecided;
  return Truth::yes;
}

// Is x <= y, when x - y is within `error` of the exact difference? Exact
// mode (error 0): the exact order, equality included. In the floating modes
// the difference is taken exactly, so the comparison adds no rounding.
template <class S>
Truth at_most(const S& x, const S& y, const S& error) {
  const Rational difference = exact_rational(x) - exact_rational(y), e = exact_rational(error);
  if (difference > e) return Truth::no;
  if (difference <= -e) return Truth::yes;
  return Truth::undecided;
}

// Is x = 0, for x >= 0 computed within `error`?
template <class S>
Truth is_zero(const S& x, const S& error) {
  if (error == S(0)) return x == S(0) ? Truth::yes : Truth::no;
  return abs_value(x) > error ? Truth::no : Truth::undecided;
}

// One hypothesis of a result, computed on the instance: what it says, whether
// it holds, the constant it computes (when it is one, with its certified
// error) and, when it does not hold or is undecided, why.
template <class S>
struct Hypothesis {
  std::string name;
  Truth holds = Truth::yes;
  std::optional<S> constant;
  S error{0};
  std::string witness;
};

template <class S>
Hypothesis<S> hypothesis(std::string name, Truth holds, std::string witness = {}) {
  Hypothesis<S> h;
  h.name = std::move(name);
  h.holds = holds;
  h.witness = std::move(witness);
  return h;
}

// A computed constant (eps_h, theta, alpha, ...): a hypothesis that always
// holds with that constant.
template <class S>
Hypothesis<S> constant_hypothesis(std::string name, const S& value, const S& error) {
  Hypothesis<S> h;
  h.name = std::move(name);
  h.constant = value;
  h.error = error;
  return h;
}

template <class S>
Truth all_hold(const std::vector<Hypothesis<S>>& hypotheses) {
  Truth t = Truth::yes;
  for (const auto& h : hypotheses) t = truth_and(t, h.holds);
  return t;
}

enum class Verdict {
  holds,                   // the bound is met, for every choice at uncovered states
  holds_for_some_choices,  // met for some choices at uncovered states, broken for others
  violated,                // hypotheses hold and every choice breaks the bound beyond the error: a counterexample
  out_of_scope,            // a hypothesis certainly fails: the result claims nothing here
  undecided,               // rounding cannot decide the comparison or a hypothesis
  not_evaluated,           // a quantity it needs is undefined or was not computed
  informational,           // a tightness result: what the instance attains, nothing to violate
};

inline const char* verdict_text(Verdict v) {
  switch (v) {
    case Verdict::holds:
      return "holds";
    case Verdict::holds_for_some_choices:
      return "holds for some choices at uncovered states, not for all";
    case Verdict::violated:
      return "VIOLATED: a counterexample to the paper";
    case Verdict::out_of_scope:
      return "hypotheses do not hold: no claim";
    case Verdict::undecided:
      return "undecided within rounding";
    case Verdict::not_evaluated:
      return "not evaluated";
    default:
      return "attained (tightness result)";
  }
}

inline const char* verdict_key(Verdict v) {
  switch (v) {
    case Verdict::holds:
      return "holds";
    case Verdict::holds_for_some_choices:
      return "holds_for_some_choices";
    case Verdict::violated:
      return "violated";
    case Verdict::out_of_scope:
      return "out_of_scope";
    case Verdict::undecided:
      return "undecided";
    case Verdict::not_evaluated:
      return "not_evaluated";
    default:
      return "informational";
  }
}

template <class S>
struct ValueRange {
  S lo, hi;
};

// One inequality a result claims, evaluated at the worst state of its scope.
template <class S>
struct Check {
  std::string claim;
  bool lower_bound = false;          // thm:compare bounds its quantity from below
  S bound{0}, bound_error{0};        // in the user's reward units
  ValueRange<S> actual{S(0), S(0)};  // worst over the scope; an interval over uncovered choices and ties
  S actual_error{0};
  int witness = -1;
  Verdict verdict = Verdict::not_evaluated;
  S margin{0};  // bound - actual.hi (upper bound) or actual.lo - bound (lower bound): negative when broken
};

// The verdict of a check given the hypotheses, in exact and floating modes
// alike: "violated" needs the hypotheses to hold and every choice to break the
// bound by more than the combined error; "holds" needs every choice to meet it.
template <class S>
Verdict decide(const Check<S>& check, Truth hypotheses) {
  const S error = round_up<S>(exact_rational(check.bound_error) + exact_rational(check.actual_error));
  Truth every_meets, some_meets;
  if (check.lower_bound) {
    every_meets = at_most(check.bound, check.actual.lo, error);
    some_meets = at_most(check.bound, check.actual.hi, error);
  } else {
    every_meets = at_most(check.actual.hi, check.bound, error);
    some_meets = at_most(check.actual.lo, check.bound, error);
  }
  if (hypotheses == Truth::no) return Verdict::out_of_scope;
  // A claim needs its hypotheses decided: the exact re-check settles them.
  if (hypotheses == Truth::undecided) return Verdict::undecided;
  if (every_meets == Truth::yes) return Verdict::holds;
  if (some_meets == Truth::no) return Verdict::violated;
  if (some_meets == Truth::yes && every_meets == Truth::no) return Verdict::holds_for_some_choices;
  return Verdict::undecided;
}

// Worst case over `states` of gap(s), an interval per state: the largest
// ends (smallest, for lower bounds); the witness is the state of the end that
// decides the verdict.
template <class S, class Gap>
bool evaluate_check(Check<S>& check, const std::vector<int>& states, Truth hypotheses, Gap gap) {
  bool first = true;
  int lo_state = -1, hi_state = -1;
  for (int s : states) {
    ValueRange<S> g = gap(s);
    if (check.lower_bound) {
      if (first || g.lo < check.actual.lo) check.actual.lo = g.lo, lo_state = s;
      if (first || g.hi < check.actual.hi) check.actual.hi = g.hi, hi_state = s;
    } else {
      if (first || g.hi > check.actual.hi) check.actual.hi = g.hi, hi_state = s;
      if (first || g.lo > check.actual.lo) check.actual.lo = g.lo, lo_state = s;
    }
    first = false;
  }
  if (first) return false;
  check.verdict = decide(check, hypotheses);
  check.margin = check.lower_bound ? check.actual.lo - check.bound : check.bound - check.actual.hi;
  // Violated: the state where every choice breaks it; else the worst end.
  check.witness = check.verdict == Verdict::violated ? (check.lower_bound ? hi_state : lo_state)
                                                     : (check.lower_bound ? lo_state : hi_state);
  return true;
}

// Severity order for combining verdicts: a row is as bad as its worst check.
inline int severity(Verdict v) {
  switch (v) {
    case Verdict::violated:
      return 6;
    case Verdict::undecided:
      return 5;
    case Verdict::out_of_scope:
      return 4;
    case Verdict::holds_for_some_choices:
      return 3;
    case Verdict::not_evaluated:
      return 2;
    case Verdict::holds:
      return 1;
    default:
      return 0;
  }
}

// A result of the paper on one instance: its hypotheses (computed), the
// statement checked (as printed, or as corrected in reports/errata.md), its
// inequalities, and the verdict.
template <class S>
struct ResultRow {
  std::string label;       // the paper's label
  std::string statement;   // the statement checked, in words
  bool corrected = false;  // true: the corrected statement of reports/errata.md
  bool informational = false;
  std::vector<Hypothesis<S>> hypotheses;
  Truth hypotheses_hold = Truth::yes;
  std::vector<Check<S>> checks;
  std::optional<std::string> not_evaluated;  // why it could not be evaluated
  Verdict verdict = Verdict::not_evaluated;
  std::string note;
  std::string recheck;  // set when a floating verdict was re-decided in exact arithmetic
  const Check<S>& main() const { return checks.front(); }
};

template <class S>
void finish_row(ResultRow<S>& row) {
  row.hypotheses_hold = all_hold(row.hypotheses);
  if (row.informational) {
    row.verdict = Verdict::informational;
    return;
  }
  if (row.not_evaluated || row.checks.empty()) {
    row.verdict = Verdict::not_evaluated;
    return;
  }
  row.verdict = Verdict::holds;
  for (const auto& c : row.checks)
    if (severity(c.verdict) > severity(row.verdict)) row.verdict = c.verdict;
}

// A scalar with its certified error: the exact quantity lies in
// [value - error, value + error].
template <class S>
struct Enclosed {
  S value, error;
};

// A closed form of the paper where its constants are enclosures
// (docs/verdicts.md, "Closed forms"). f(gamma, constants) is generic over the
// scalar and monotone in each constant on its domain (true of every bound of
// the paper), so its range over the box of the constants' enclosures, clamped
// to [low, high], is attained at a corner. Every corner is evaluated in exact
// rational arithmetic at the input's exact gamma and multiplied by each end of
// `scale` (the reward range, an enclosure too), so nothing is rounded but the
// result: the nearest scalar to the centre's value, and the distance from it
// to the farther end of the range, rounded up. Exact mode: f itself, error 0.
template <class S, class F>
Enclosed<S> enclose_closed_form(F f, const Rational& gamma, const Enclosed<S>& scale, const std::vector<S>& centre,
                                const std::vector<S>& errors, const std::vector<S>& low, const std::vector<S>& high) {
  if constexpr (is_exact<S>()) {
    return {scale.value * f(gamma, centre), S(0)};
  } else {
    const std::size_t k = centre.size();
    std::vector<Rational> x(k), e(k), lo(k), hi(k);
    for (std::size_t i = 0; i < k; ++i) {
      x[i] = exact_rational(centre[i]), e[i] = exact_rational(errors[i]);
      lo[i] = exact_rational(low[i]), hi[i] = exact_rational(high[i]);
    }
    const Rational s = exact_rational(scale.value), s_error = exact_rational(scale.error);
    const S value = from_rational<S>(s * f(gamma, x));
    const Rational at = exact_rational(value);
    Rational farthest(0);
    for (std::size_t mask = 0; mask < (std::size_t{1} << k); ++mask) {
      std::vector<Rational> corner(x);
      for (std::size_t i = 0; i < k; ++i) {
        corner[i] = (mask >> i) & 1 ? x[i] + e[i] : x[i] - e[i];
        corner[i] = std::min(std::max(corner[i], lo[i]), hi[i]);
      }
      const Rational v = f(gamma, corner);
      for (const Rational& end : {s - s_error, s + s_error}) farthest = std::max(farthest, abs_value(end * v - at));
    }
    return {value, round_up<S>(farthest)};
  }
}

}  // namespace olc
