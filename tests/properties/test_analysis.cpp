// The analysis behind olc_check: the theorem panel and reward rescaling.
#include <gtest/gtest.h>

#include "mdp/json_io.hpp"
#include "properties/analysis.hpp"
#include "support/instances.hpp"

using namespace olc;

namespace test_analysis {
namespace {
const ResultRow<Rational>& row(const Analysis<Rational>& a, const std::string& label) {
  if (const auto* r = find_row(a, label)) return *r;
  throw std::runtime_error("no panel row " + label);
}
}  // namespace

TEST(TheoremPanel, ForkRowsAreComputedFromTheKernel) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto a = analyse_instance(instance);
  const auto& bias = row(a, "thm:bcvbias");
  EXPECT_EQ(bias.hypotheses_hold, Truth::yes);
  // gamma eps / ((1-gamma)(1-(1-eps)gamma^h)) at gamma = 9/10, h = 2, eps = 1/2, by hand:
  // (9/20) / ((1/10)(1 - 81/200)) = (9/20) / (119/2000) = 900/119.
  EXPECT_EQ(bias.main().bound, Rational(900, 119));
  // |V_ac - Vhat_ac| at A = 45/19 - 225/152 (hand-computed in test_values).
  EXPECT_EQ(bias.main().actual.lo, Rational(45, 19) - Rational(225, 152));
  EXPECT_EQ(bias.verdict, Verdict::holds);
}

// The VIOLATED path: the panel's own check with a deliberately wrong bound
// (the true one times 1/10) is decided violated, with the witness state;
// with hypotheses that fail it is out of scope instead.
TEST(TheoremPanel, AWrongBoundIsReportedViolated) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto a = analyse_instance(instance);
  auto check = row(a, "thm:bcvbias").main();
  check.bound /= 10;
  ASSERT_TRUE(evaluate_check(check, a.support, Truth::yes, [&](int s) {
    const Rational d = abs_value(a.v_ac.lo[static_cast<std::size_t>(s)] - a.vhat_ac.at(s));
    return ValueRange<Rational>{d, d};
  }));
  EXPECT_EQ(check.verdict, Verdict::violated);
  EXPECT_EQ(check.witness, 0);
  EXPECT_EQ(decide(check, Truth::no), Verdict::out_of_scope);
  EXPECT_EQ(row(a, "thm:suboptact").verdict, Verdict::holds);
}

// A bound whose hypothesis fails is never reported violated.
TEST(TheoremPanel, NoViolationWithoutTheHypotheses) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  // D* that plays v at B, which is not optimal (Q*(B, v) < V*(B)).
  auto star = read_instance_string(test::fork_mdp(R"({"components": [{"weight": 1, "start": {"A": 1},
      "policy": {"A": {"u": 1}, "B": {"v": 1}, "C": {"u": 1}}}]})"));
  instance.data_star = star.data;
  auto a = analyse_instance(instance);
  ASSERT_TRUE(a.data_star_not_optimal.has_value());
  EXPECT_NE(a.data_star_not_optimal->find("'v' at state 'B'"), std::string::npos) << *a.data_star_not_optimal;
  EXPECT_EQ(row(a, "corollary:vb").hypotheses_hold, Truth::no);
  EXPECT_EQ(row(a, "corollary:vb").verdict, Verdict::out_of_scope);
}

// Rewards outside [0, 1]: r' = (r - min) / range; the bound in user units is
// range times the bound of the rescaled MDP, and an affine change of rewards
// leaves the panel's verdicts and ratios unchanged.
TEST(TheoremPanel, RewardsOutsideTheUnitIntervalAreRescaled) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto scaled = instance;
  for (auto& r : scaled.mdp.rewards) r = Rational(3) * r - Rational(2);  // rewards now in [-2, 1]
  auto a = analyse_instance(instance), b = analyse_instance(scaled);
  EXPECT_FALSE(a.scale.rescaled);
  EXPECT_TRUE(b.scale.rescaled);
  EXPECT_EQ(b.scale.offset, Rational(-2));
  EXPECT_EQ(b.scale.range, Rational(3));
  // 3r - 2 rescales back to r itself, so bounds and gaps are 3 times the
  // fork's, by hand (gamma = 9/10, h = 2, eps = 1/2, strong eps = 1/2):
  // thm:bcvbias: 900/119 (above) and |V_ac - Vhat_ac| = 45/19 - 225/152 = 135/152;
  // thm:suboptact: eps gamma/(1-gamma) (2/(1-(1-2eps)gamma^2) + 1/(1-(1-eps)gamma^2))
  //   = (9/2)(2 + 200/119) = 1971/119. Its gap V* - V+_ac is 0: both tied
  //   chunks of pi+_ac end in u, which at s_{t+1} is the optimal action, so
  //   V+_ac(A) = gamma (5/8) / (1 - gamma^2) = 225/76 = V*(A).
  EXPECT_EQ(row(a, "thm:bcvbias").main().bound, Rational(900, 119));
  EXPECT_EQ(row(b, "thm:bcvbias").main().bound, Rational(2700, 119));
  EXPECT_EQ(row(a, "thm:bcvbias").main().actual.hi, Rational(135, 152));
  EXPECT_EQ(row(b, "thm:bcvbias").main().actual.hi, Rational(405, 152));
  EXPECT_EQ(row(a, "thm:suboptact").main().bound, Rational(1971, 119));
  EXPECT_EQ(row(b, "thm:suboptact").main().bound, Rational(5913, 119));
  EXPECT_EQ(row(b, "thm:suboptact").main().actual.hi, Rational(0));
  EXPECT_EQ(a.optimal.V[0], Rational(225, 76));
  EXPECT_EQ(b.optimal.V[0], Rational(3 * 225, 76) - Rational(2) / (1 - Rational(9, 10)));
  for (const auto& label : {"thm:bcvbias", "thm:suboptact"})
    EXPECT_EQ(row(b, label).verdict, row(a, label).verdict) << label;
}

// Ties that matter: A --u--> {B, C} half each, A --v--> {B: 1/4, C: 3/4};
// the data plays u at B (reward 1) and v at C. The chunks (u, u) and (v, u)
// both reveal s_{t+1} = B, so their nominal values tie, but executed blind
// they earn gamma/2 and gamma/4 per two-step cycle: with gamma = 9/10,
// V+_ac(A) = (9/20)/(19/100) = 45/19 for (u, u) and 45/38 for (v, u).
TEST(TheoremPanel, ValueOfEachTieBreakWhenTheyDiffer) {
  auto instance = read_instance_string(R"({"gamma": "9/10", "h": 2, "states": ["A", "B", "C"], "actions": ["u", "v"],
    "transitions": {"A": {"u": {"B": "1/2", "C": "1/2"}, "v": {"B": "1/4", "C": "3/4"}},
                    "B": {"u": {"A": 1}, "v": {"A": 1}}, "C": {"u": {"A": 1}, "v": {"A": 1}}},
    "rewards": {"B": {"u": 1}},
    "data": {"components": [{"weight": 1, "start": {"A": 1},
             "policy": {"A": {"u": "1/2", "v": "1/2"}, "B": {"u": 1}, "C": {"v": 1}}}]}})");
  auto a = analyse_instance(instance);
  EXPECT_EQ(a.fixed_point.best.at(0), (std::vector<std::vector<int>>{{0, 0}, {1, 0}}));
  EXPECT_EQ(a.v_plus_ac.lo[0], Rational(45, 38));
  EXPECT_EQ(a.v_plus_ac.hi[0], Rational(45, 19));
  const auto& by_tie = a.v_plus_ac_by_tie.at(0);
  ASSERT_EQ(by_tie.size(), 2u);
  EXPECT_EQ(by_tie[0].first, (std::vector<int>{0, 0}));
  EXPECT_EQ(by_tie[0].second.lo, Rational(45, 19));
  EXPECT_EQ(by_tie[0].second.hi, Rational(45, 19));
  EXPECT_EQ(by_tie[1].second.lo, Rational(45, 38));
  EXPECT_EQ(by_tie[1].second.hi, Rational(45, 38));
  // Only the report's analysis evaluates the tie-breaks; the facts alone have the same V+_ac.
  const auto facts = compute_facts(instance);
  EXPECT_TRUE(facts.v_plus_ac_by_tie.empty());
  EXPECT_EQ(facts.v_plus_ac.lo[0], a.v_plus_ac.lo[0]);
  EXPECT_EQ(facts.v_plus_ac.hi[0], a.v_plus_ac.hi[0]);
}

}  // namespace test_analysis
