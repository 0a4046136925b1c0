// thm:lottery: for h > 1, gamma in [0, 1), c in [0, 1/2), eps_h in (0, 1/2):
// a weakly eps_h-OLC D and a D* with supp(P_D(s_t, a_{t:t+h})) containing
// supp(P_D*(s_t, a_{t:t+h})), with V*(A) - V+_ac(A) = V*_ac(A) - V+_ac(A) =
// gamma c / (1 - gamma).
#include <gtest/gtest.h>

#include "constructions/thm_lottery.hpp"
#include "properties/bounds.hpp"
#include "properties/olc.hpp"
#include "solvers/chunk_values.hpp"
#include "support/value_bias.hpp"

using namespace olc;

namespace test_thm_lottery {
namespace {

constexpr int A = 0;
const std::vector<Rational> gammas{Rational(0),    Rational(1, 100), Rational(1, 10),
                                   Rational(1, 2), Rational(9, 10),  Rational(99, 100)};
const std::vector<Rational> epsilons{Rational(1, 100), Rational(1, 10), Rational(1, 4), Rational(2, 5),
                                     Rational(49, 100)};
const std::vector<Rational> cs{Rational(0), Rational(1, 100), Rational(1, 4), Rational(49, 100)};

struct Measured {
  Rational eps, v_star, v_star_ac, v_plus;
};

Measured measure(const Instance<Rational>& instance, bool star_optimal = true) {
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  EXPECT_GT(h, 1);
  EXPECT_TRUE(test::rewards_in_unit_interval(mdp));
  auto olc = open_loop_consistency(mdp, instance.data, h, {false});
  const auto& star = *instance.data_star;
  auto opt = optimal_values(mdp);
  // D* is optimal data (in the figure's MDP it is not: see the erratum test).
  EXPECT_EQ(test::optimality_violation(mdp, star, h, opt.greedy).empty(), star_optimal || mdp.gamma == 0);
  EXPECT_TRUE(test::chunk_support_contains(mdp, instance.data, star, h));
  auto star_support = support_states(star);
  EXPECT_TRUE(std::count(star_support.begin(), star_support.end(), A));  // A in supp(P_D*(s_t))
  auto fp = chunked_fixed_point(mdp, instance.data, h);
  auto v_plus = chunk_policy_value(mdp, fp.best);
  EXPECT_TRUE(v_plus.exact_at(A)) << "V+_ac(A) depends on ties or on free actions";
  auto star_ac = optimal_chunk_value(mdp, h);
  return {olc.weak_eps, opt.V[A], star_ac.V[A], v_plus.lo[A]};
}

class Lottery : public ::testing::TestWithParam<int> {};

TEST_P(Lottery, GapIsGammaCOverOneMinusGamma) {
  const int h = GetParam();
  for (const auto& gamma : gammas)
    for (const auto& eps : epsilons)
      for (const auto& c : cs) {
        SCOPED_TRACE("h " + std::to_string(h) + " gamma " + to_text(gamma) + " eps " + to_text(eps) + " c " +
                     to_text(c));
        auto instance = constructions::thm_lottery<Rational>({h, true}, gamma, eps, c);
        auto m = measure(instance);
        EXPECT_EQ(m.eps, eps);  // weakly eps_h-OLC, and no better (2 theta delta (1 - delta) = eps)
        Rational gap = bounds::lottery(gamma, c);
        EXPECT_EQ(m.v_star - m.v_plus, gap);
        EXPECT_EQ(m.v_star_ac - m.v_plus, gap);
      }
}

INSTANTIATE_TEST_SUITE_P(Grid, Lottery, ::testing::Values(2, 3, 4, 5, 8));

// Erratum: in fig:lottery-example the unlucky branch of A --0--> ends in C,
// so a closed-loop policy that plays 0 at A and reacts (0 at B, 1 at C)
// earns gamma (delta + (1-delta) c~)/(1-gamma) > gamma c~/(1-gamma) = V*_ac(A).
// The second equality of the statement holds there, the first does not:
// V*(A) - V+_ac(A) = gamma (1-delta) c~/(1-gamma) = gamma (c/2 + 1/4)/(1-gamma),
// and the proof's pi* (1 at A) is not optimal, so its D* is not optimal data.
TEST(LotteryErratum, PaperMdpHasVStarAboveVStarAc) {
  for (int h : {2, 3, 5})
    for (const auto& gamma : gammas)
      for (const auto& eps : epsilons)
        for (const auto& c : cs) {
          SCOPED_TRACE("h " + std::to_string(h) + " gamma " + to_text(gamma) + " eps " + to_text(eps) + " c " +
                       to_text(c));
          auto instance = constructions::thm_lottery<Rational>({h, false}, gamma, eps, c);
          auto m = measure(instance, false);  // pi*(A) = 1 is not optimal there
          EXPECT_EQ(m.eps, eps);
          EXPECT_EQ(m.v_star_ac - m.v_plus, bounds::lottery(gamma, c));
          EXPECT_EQ(m.v_star - m.v_plus, gamma * (c / 2 + Rational(1, 4)) / (1 - gamma));
          if (gamma > 0) {
            EXPECT_GT(m.v_star, m.v_star_ac);
          }
        }
}

// Erratum: the proof's table has P°_D(s_{t+h} = Z | A) = (1-delta) theta delta
// and D_TV = 3/2 theta delta (1-delta); the three entries do not sum to 1.
// The kernel gives 2 (1-delta) theta delta and D_TV = 2 theta delta (1-delta)
// (in the figure's MDP; the h' = 1 term, 2 theta delta (1 - delta), is unchanged).
TEST(LotteryErratum, OpenLoopMassOnZ) {
  const Rational gamma(9, 10), eps(1, 4), c(1, 4), theta = 2 * eps, delta(1, 2);
  auto instance = constructions::thm_lottery<Rational>({2, false}, gamma, eps, c);
  auto open = open_loop_marginals(instance.mdp, instance.data, A, 2);
  constexpr int Z = 5;
  EXPECT_EQ(open.state[2].at(Z), 2 * (1 - delta) * theta * delta);
  auto data = data_marginals(instance.mdp, instance.data, A, 2);
  EXPECT_EQ(total_variation(open.state[2], data.state[2]), 2 * theta * delta * (1 - delta));
}

// The figure read with rewards on its arrows (r(B,0) = 1, r(C,1) = c~,
// D: 1, E: c~, all else 0) reproduces the proof's Qhat+_ac table, where the
// text's "rewards depend only on states (r(F) = 0, r(G) = c)" names states
// that do not exist; pi+_ac(A) = (0, 0, ...) since c~ < 1.
TEST(LotteryErratum, RewardsOnArrowsReproduceTheProofsQhat) {
  for (int h : {2, 3, 5})
    for (const auto& gamma : {Rational(1, 10), Rational(9, 10)}) {
      const Rational eps(1, 4), c(1, 4), c_tilde = c + Rational(1, 2);
      auto instance = constructions::thm_lottery<Rational>({h, false}, gamma, eps, c);
      auto fp = chunked_fixed_point(instance.mdp, instance.data, h);
      std::vector<int> zeros(h, 0), zero_one(h, 0), one_one(h, 0);
      zero_one[1] = 1, one_one[0] = one_one[1] = 1;
      EXPECT_EQ(qhat_by_chunk(fp, A).size(), 3u);
      EXPECT_EQ(qhat_by_chunk(fp, A).at(zeros), gamma / (1 - gamma));
      EXPECT_EQ(qhat_by_chunk(fp, A).at(zero_one), c_tilde * gamma / (1 - gamma));
      EXPECT_EQ(qhat_by_chunk(fp, A).at(one_one), c_tilde * gamma / (1 - gamma));
      EXPECT_EQ(fp.best.at(A), std::vector<std::vector<int>>{zeros});
    }
}

TEST(LotteryExample, BundledJsonIsTheConstruction) {
  auto instance = constructions::thm_lottery<Rational>({3, true}, Rational(9, 10), Rational(1, 4), Rational(1, 4));
  auto back = read_instance_string(test::check_bundled_example("thm_lottery", instance));
  auto m = measure(back);
  EXPECT_EQ(m.v_star - m.v_plus, bounds::lottery(back.mdp.gamma, Rational(1, 4)));
}

}  // namespace

}  // namespace test_thm_lottery
