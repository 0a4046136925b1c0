// prop:comparetight: for n in N+, delta~_n in (0, gamma - gamma^n), sigma in
// (0, delta~_n/(1-gamma)): a delta~_n-optimal D with supp(P_D(s_t, a_t))
// containing supp(P_D*(s_t, a_t)), V+_ac(s) - V+_n(s) = delta~_n/(1-gamma) -
// sigma at some s in supp(P_D*(s_t)) and V* = V+_ac on supp(P_D*(s_t)).
// (n = 1 leaves the delta~ range empty: gamma - gamma^1 = 0.)
#include <gtest/gtest.h>

#include "constructions/prop_comparetight.hpp"
#include "properties/bounds.hpp"
#include "properties/suboptimality.hpp"
#include "solvers/chunk_values.hpp"
#include "support/value_bias.hpp"

using namespace olc;

namespace test_prop_comparetight {
namespace {

constexpr int X = 0;
const std::vector<Rational> gammas{Rational(1, 100), Rational(1, 10), Rational(1, 2), Rational(9, 10),
                                   Rational(99, 100)};
const std::vector<Rational> fractions{Rational(1, 100), Rational(1, 2), Rational(99, 100)};

struct Measured {
  Rational delta_tilde, gap_lo, gap_hi;  // computed delta~_n; V+_ac(X) - V+_n(X) over the ends of V+_n
  std::vector<int> pi_n;                 // pi+_n(X), every tied action
  Rational nominal_q[2];                 // Qhat+_n(X, 0), Qhat+_n(X, 1)
  Rational v_star;
};

Measured measure(const Instance<Rational>& instance) {
  const auto& mdp = instance.mdp;
  const int h = instance.h, n = instance.n;
  const auto& star = *instance.data_star;
  EXPECT_TRUE(test::rewards_in_unit_interval(mdp));
  auto opt = optimal_values(mdp);
  EXPECT_EQ(test::optimality_violation(mdp, star, std::max(h, n), opt.greedy), "");  // D* is optimal data
  EXPECT_TRUE(test::pair_support_contains(mdp, instance.data, star));
  auto sub = data_suboptimality(mdp, instance.data, n, opt.V, opt.Q);
  // V* = V+_ac on supp(P_D*(s_t)).
  auto fp = chunked_fixed_point(mdp, instance.data, h);
  auto v_ac = chunk_policy_value(mdp, fp.best);
  for (int s : support_states(star)) {
    EXPECT_TRUE(v_ac.exact_at(s));
    EXPECT_EQ(v_ac.lo[static_cast<std::size_t>(s)], opt.V[static_cast<std::size_t>(s)]) << mdp.state_names[s];
  }
  auto ns = nstep_fixed_point(mdp, instance.data, n);
  auto v_n = closed_loop_value(mdp, ns.best);
  return {sub.delta_tilde,
          v_ac.lo[X] - v_n.hi[X],
          v_ac.lo[X] - v_n.lo[X],
          ns.best.at(X),
          {ns.Q.at({X, 0}), ns.Q.at({X, 1})},
          opt.V[X]};
}

class CompareTight : public ::testing::TestWithParam<int> {};

TEST_P(CompareTight, GapIsDeltaTildeOverOneMinusGammaMinusSigma) {
  const int n = GetParam();
  for (int h : {1, 2, n})
    for (const auto& gamma : gammas)
      for (const auto& fd : fractions)
        for (const auto& fs : fractions) {
          const Rational delta_tilde = fd * (gamma - power(gamma, n)), sigma = fs * delta_tilde / (1 - gamma);
          SCOPED_TRACE("n " + std::to_string(n) + " h " + std::to_string(h) + " gamma " + to_text(gamma) + " delta~ " +
                       to_text(delta_tilde) + " sigma " + to_text(sigma));
          auto m = measure(constructions::prop_comparetight<Rational>(n, h, gamma, delta_tilde, sigma));
          EXPECT_EQ(m.delta_tilde, delta_tilde);  // D is delta~_n-optimal, and no better
          EXPECT_EQ(m.pi_n, std::vector<int>{0});
          EXPECT_EQ(m.gap_lo, m.gap_hi);  // V+_n(X) exact
          EXPECT_EQ(m.gap_lo, bounds::comparetight(gamma, m.delta_tilde, sigma));
        }
}

INSTANTIATE_TEST_SUITE_P(Grid, CompareTight, ::testing::Values(2, 3, 4, 5, 8));

// Erratum: the proof's alpha = 1 - delta~/(gamma - gamma^n) in the figure's
// MDP makes every supported pair lose (1-alpha)(gamma-gamma^n)/(1-gamma), so
// the data is only delta~/(1-gamma)-optimal; the gap it attains,
// delta~/(1-gamma) - sigma, is (computed delta~_n) - sigma. Its display
// V*(X) - Qhat+_n(X, 1) = delta~/(1-gamma) is delta~/((1-gamma)(1-gamma^n)).
TEST(CompareTightErratum, PaperAlphaGivesDeltaTildeOverOneMinusGamma) {
  for (int n : {2, 3, 5})
    for (const auto& gamma : gammas)
      for (const auto& fd : fractions)
        for (const auto& fs : fractions) {
          const Rational delta_tilde = fd * (gamma - power(gamma, n)), sigma = fs * delta_tilde / (1 - gamma);
          SCOPED_TRACE("n " + std::to_string(n) + " gamma " + to_text(gamma) + " delta~ " + to_text(delta_tilde) +
                       " sigma " + to_text(sigma));
          const Rational alpha = 1 - delta_tilde / (gamma - power(gamma, n));
          const Rational c2 = delta_tilde - (1 - gamma) * sigma;
          auto m = measure(constructions::prop_comparetight_paper<Rational>(n, n, gamma, alpha, c2));
          EXPECT_EQ(m.delta_tilde, delta_tilde / (1 - gamma));
          EXPECT_GT(m.delta_tilde, delta_tilde);  // the hypothesis fails as written
          EXPECT_EQ(m.v_star - m.nominal_q[1], delta_tilde / ((1 - gamma) * (1 - power(gamma, n))));
          EXPECT_EQ(m.pi_n, std::vector<int>{0});
          EXPECT_EQ(m.gap_lo, m.gap_hi);
          EXPECT_EQ(m.gap_lo, delta_tilde / (1 - gamma) - sigma);
          EXPECT_EQ(m.gap_lo, m.delta_tilde - sigma);
        }
}

// The figure's MDP with the alpha that makes it delta~-optimal, alpha =
// 1 - delta~ (1-gamma)/(gamma-gamma^n): pi+_n(X) = 0 only while
// c2/(1-gamma) < delta~/(1-gamma^n), so the single decision at X attains
// delta~/(1-gamma) - sigma only for sigma > delta~ (gamma-gamma^n)/((1-gamma)(1-gamma^n));
// below that pi+_n(X) = 1 and the gap is 0 (an interval at the tie).
TEST(CompareTightErratum, PaperMdpWithCorrectAlphaAttainsOnlyPartOfTheRange) {
  for (int n : {2, 3, 5})
    for (const auto& gamma : gammas)
      for (const auto& fd : fractions)
        for (const auto& fs : {Rational(1, 100), Rational(1, 2), Rational(99, 100), Rational(-1)}) {
          const Rational delta_tilde = fd * (gamma - power(gamma, n)), gn = power(gamma, n);
          const Rational threshold = delta_tilde * (gamma - gn) / ((1 - gamma) * (1 - gn));
          const Rational sigma = fs > 0 ? fs * delta_tilde / (1 - gamma) : threshold;  // -1: the tie
          SCOPED_TRACE("n " + std::to_string(n) + " gamma " + to_text(gamma) + " delta~ " + to_text(delta_tilde) +
                       " sigma " + to_text(sigma));
          const Rational alpha = 1 - delta_tilde * (1 - gamma) / (gamma - gn);
          const Rational c2 = delta_tilde - (1 - gamma) * sigma;
          auto m = measure(constructions::prop_comparetight_paper<Rational>(n, n, gamma, alpha, c2));
          EXPECT_EQ(m.delta_tilde, delta_tilde);
          const Rational claimed = bounds::comparetight(gamma, delta_tilde, sigma);
          if (sigma > threshold) {
            EXPECT_EQ(m.pi_n, std::vector<int>{0});
            EXPECT_EQ(m.gap_lo, claimed);
            EXPECT_EQ(m.gap_hi, claimed);
          } else if (sigma < threshold) {
            EXPECT_EQ(m.pi_n, std::vector<int>{1});
            EXPECT_EQ(m.gap_hi, 0);
            EXPECT_EQ(m.gap_lo, 0);
          } else {
            EXPECT_EQ(m.pi_n, (std::vector<int>{0, 1}));
            EXPECT_EQ(m.gap_lo, 0);
            EXPECT_EQ(m.gap_hi, claimed);
          }
          EXPECT_LE(m.gap_hi, delta_tilde / (1 - gn));  // what one decision can cost at most here (= at the tie)
        }
}

TEST(CompareTightExample, BundledJsonIsTheConstruction) {
  const Rational gamma(9, 10), delta_tilde(1, 10), sigma(1, 2);  // delta~ < gamma - gamma^3 = 171/1000
  auto instance = constructions::prop_comparetight<Rational>(3, 3, gamma, delta_tilde, sigma);
  auto back = read_instance_string(test::check_bundled_example("prop_comparetight", instance));
  auto m = measure(back);
  EXPECT_EQ(m.delta_tilde, delta_tilde);
  EXPECT_EQ(m.gap_lo, bounds::comparetight(gamma, delta_tilde, sigma));
}

}  // namespace

}  // namespace test_prop_comparetight
