// The verdict logic of properties/verdict.hpp on hand-made checks: every
// branch of at_most, decide and evaluate_check, in exact mode (error 0:
// equality holds) and with an error bound (inside it: undecided), for upper
// and lower bounds and for intervals over the choices at uncovered states.
#include <gtest/gtest.h>

#include "properties/verdict.hpp"

using namespace olc;
using Q = Rational;

namespace test_verdict_logic {
namespace {

Q q(long p, long d = 1) { return Q(p) / Q(d); }

Check<Q> upper(const Q& bound, const Q& lo, const Q& hi, const Q& error = 0) {
  Check<Q> c;
  c.bound = bound;
  c.actual = {lo, hi};
  c.actual_error = error;
  return c;
}

Check<Q> lower(const Q& bound, const Q& lo, const Q& hi, const Q& error = 0) {
  Check<Q> c = upper(bound, lo, hi, error);
  c.lower_bound = true;
  return c;
}

}  // namespace

TEST(VerdictLogic, AtMostExactAndWithError) {
  EXPECT_EQ(at_most(q(1, 3), q(1, 2), q(0)), Truth::yes);
  EXPECT_EQ(at_most(q(1, 2), q(1, 2), q(0)), Truth::yes);  // exact: equality holds
  EXPECT_EQ(at_most(q(2, 3), q(1, 2), q(0)), Truth::no);
  // error 1/10: x - y must be <= -1/10 for yes, > 1/10 for no.
  EXPECT_EQ(at_most(q(2, 5), q(1, 2), q(1, 10)), Truth::yes);  // difference -1/10
  EXPECT_EQ(at_most(q(9, 20), q(1, 2), q(1, 10)), Truth::undecided);
  EXPECT_EQ(at_most(q(1, 2), q(1, 2), q(1, 10)), Truth::undecided);
  EXPECT_EQ(at_most(q(3, 5), q(1, 2), q(1, 10)), Truth::undecided);  // difference exactly 1/10
  EXPECT_EQ(at_most(q(31, 50), q(1, 2), q(1, 10)), Truth::no);
}

TEST(VerdictLogic, IsZeroAndTruthAnd) {
  EXPECT_EQ(is_zero(q(0), q(0)), Truth::yes);
  EXPECT_EQ(is_zero(q(1, 100), q(0)), Truth::no);
  EXPECT_EQ(is_zero(q(1, 100), q(1, 10)), Truth::undecided);
  EXPECT_EQ(is_zero(q(1, 5), q(1, 10)), Truth::no);
  EXPECT_EQ(truth_and(Truth::yes, Truth::yes), Truth::yes);
  EXPECT_EQ(truth_and(Truth::yes, Truth::undecided), Truth::undecided);
  EXPECT_EQ(truth_and(Truth::undecided, Truth::no), Truth::no);
}

TEST(VerdictLogic, UpperBoundOverAnInterval) {
  // Every choice meets the bound, the worst one with equality: holds.
  EXPECT_EQ(decide(upper(q(1), q(1, 2), q(1)), Truth::yes), Verdict::holds);
  // Some choices break it: holds for some choices only, never violated.
  EXPECT_EQ(decide(upper(q(1), q(1, 2), q(3, 2)), Truth::yes), Verdict::holds_for_some_choices);
  EXPECT_EQ(decide(upper(q(1), q(1), q(3, 2)), Truth::yes), Verdict::holds_for_some_choices);
  // Every choice breaks it: violated when the hypotheses hold, undecided when they are undecided.
  EXPECT_EQ(decide(upper(q(1), q(5, 4), q(3, 2)), Truth::yes), Verdict::violated);
  EXPECT_EQ(decide(upper(q(1), q(5, 4), q(3, 2)), Truth::undecided), Verdict::undecided);
  // A hypothesis that fails puts it out of scope, whatever the actual.
  EXPECT_EQ(decide(upper(q(1), q(5, 4), q(3, 2)), Truth::no), Verdict::out_of_scope);
  EXPECT_EQ(decide(upper(q(1), q(0), q(0)), Truth::no), Verdict::out_of_scope);
  // An exact value: holds or violated.
  EXPECT_EQ(decide(upper(q(1), q(1), q(1)), Truth::yes), Verdict::holds);
  EXPECT_EQ(decide(upper(q(1), q(11, 10), q(11, 10)), Truth::yes), Verdict::violated);
  // Within the error bound: undecided, never violated.
  EXPECT_EQ(decide(upper(q(1), q(21, 20), q(21, 20), q(1, 10)), Truth::yes), Verdict::undecided);
  EXPECT_EQ(decide(upper(q(1), q(19, 20), q(19, 20), q(1, 10)), Truth::yes), Verdict::undecided);
  EXPECT_EQ(decide(upper(q(1), q(4, 5), q(4, 5), q(1, 10)), Truth::yes), Verdict::holds);
  EXPECT_EQ(decide(upper(q(1), q(6, 5), q(6, 5), q(1, 10)), Truth::yes), Verdict::violated);
  // The bound's own error counts too.
  Check<Q> c = upper(q(1), q(11, 10), q(11, 10));
  c.bound_error = q(1, 5);
  EXPECT_EQ(decide(c, Truth::yes), Verdict::undecided);
}

TEST(VerdictLogic, LowerBoundOverAnInterval) {
  // thm:compare bounds its quantity from below: every choice >= bound holds.
  EXPECT_EQ(decide(lower(q(1), q(1), q(2)), Truth::yes), Verdict::holds);
  EXPECT_EQ(decide(lower(q(1), q(1, 2), q(2)), Truth::yes), Verdict::holds_for_some_choices);
  EXPECT_EQ(decide(lower(q(1), q(1, 4), q(1, 2)), Truth::yes), Verdict::violated);
  EXPECT_EQ(decide(lower(q(1), q(1, 4), q(1, 2)), Truth::no), Verdict::out_of_scope);
  EXPECT_EQ(decide(lower(q(1), q(19, 20), q(19, 20), q(1, 10)), Truth::yes), Verdict::undecided);
}

TEST(VerdictLogic, WorstStateAndWitness) {
  // Upper bound 1 over three states: gaps [0, 1/2], [1/4, 3/2], [6/5, 5/4].
  const std::map<int, ValueRange<Q>> gaps{{0, {q(0), q(1, 2)}}, {1, {q(1, 4), q(3, 2)}}, {2, {q(6, 5), q(5, 4)}}};
  auto gap = [&](int s) { return gaps.at(s); };
  Check<Q> c = upper(q(1), q(0), q(0));
  ASSERT_TRUE(evaluate_check(c, {0, 1, 2}, Truth::yes, gap));
  EXPECT_EQ(c.actual.lo, q(6, 5));  // the largest lower end
  EXPECT_EQ(c.actual.hi, q(3, 2));  // the largest upper end
  EXPECT_EQ(c.verdict, Verdict::violated);
  EXPECT_EQ(c.witness, 2);  // where every choice breaks it
  EXPECT_EQ(c.margin, q(-1, 2));
  // Without state 2: some choices break it at state 1, the worst end.
  Check<Q> d = upper(q(1), q(0), q(0));
  ASSERT_TRUE(evaluate_check(d, {0, 1}, Truth::yes, gap));
  EXPECT_EQ(d.actual.lo, q(1, 4));
  EXPECT_EQ(d.actual.hi, q(3, 2));
  EXPECT_EQ(d.verdict, Verdict::holds_for_some_choices);
  EXPECT_EQ(d.witness, 1);
  // A lower bound takes the smallest ends.
  Check<Q> e = lower(q(0), q(0), q(0));
  ASSERT_TRUE(evaluate_check(e, {0, 1, 2}, Truth::yes, gap));
  EXPECT_EQ(e.actual.lo, q(0));
  EXPECT_EQ(e.actual.hi, q(1, 2));
  EXPECT_EQ(e.verdict, Verdict::holds);
  EXPECT_EQ(e.margin, q(0));
  // No state in the scope: nothing evaluated.
  Check<Q> f = upper(q(1), q(0), q(0));
  EXPECT_FALSE(evaluate_check(f, {}, Truth::yes, gap));
  EXPECT_EQ(f.verdict, Verdict::not_evaluated);
}

TEST(VerdictLogic, RowIsItsWorstCheck) {
  ResultRow<Q> row;
  row.hypotheses.push_back(hypothesis<Q>("a", Truth::yes));
  row.checks.push_back(upper(q(1), q(0), q(0)));
  row.checks.back().verdict = Verdict::holds;
  row.checks.push_back(upper(q(1), q(0), q(0)));
  row.checks.back().verdict = Verdict::holds_for_some_choices;
  finish_row(row);
  EXPECT_EQ(row.verdict, Verdict::holds_for_some_choices);
  row.checks.back().verdict = Verdict::violated;
  finish_row(row);
  EXPECT_EQ(row.verdict, Verdict::violated);
  row.hypotheses.push_back(hypothesis<Q>("b", Truth::undecided));
  finish_row(row);
  EXPECT_EQ(row.hypotheses_hold, Truth::undecided);
  row.not_evaluated = "a quantity is undefined";
  finish_row(row);
  EXPECT_EQ(row.verdict, Verdict::not_evaluated);
  ResultRow<Q> tight;
  tight.informational = true;
  finish_row(tight);
  EXPECT_EQ(tight.verdict, Verdict::informational);
}

}  // namespace test_verdict_logic
