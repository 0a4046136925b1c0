// corollary:vbtight: the (3h-1)-state MDP whose optimal data D* is weakly
// eps_h-OLC and V*(X0) - V*_ac(X0) = gamma eps / ((1-gamma)(1-(1-eps)gamma^h)),
// for h > 1, gamma in [0, 1), eps_h in [0, 1/2] (delta = 2 eps_h in [0, 1]).
#include <gtest/gtest.h>

#include "constructions/corollary_vbtight.hpp"
#include "properties/bounds.hpp"
#include "properties/olc.hpp"
#include "solvers/chunk_values.hpp"
#include "support/value_bias.hpp"

using namespace olc;

namespace test_corollary_vbtight {
namespace {

const std::vector<Rational> gammas{Rational(0),    Rational(1, 100), Rational(1, 10),
                                   Rational(1, 2), Rational(9, 10),  Rational(99, 100)};
// eps_h = delta / 2 over [0, 1/2], edges included.
const std::vector<Rational> deltas{Rational(0),    Rational(1, 50), Rational(1, 5),
                                   Rational(1, 2), Rational(4, 5),  Rational(1)};

struct Measured {
  Rational eps, v_star, v_star_ac, v_cloned, v_hat;
};

Measured measure(const Instance<Rational>& instance) {
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  EXPECT_TRUE(test::rewards_in_unit_interval(mdp));
  auto opt = optimal_values(mdp);
  // D* is collected by an optimal policy: every action it plays is greedy for V*.
  EXPECT_EQ(test::optimality_violation(mdp, instance.data, h, opt.greedy), "");
  EXPECT_EQ(support_states(instance.data), std::vector<int>{0});  // X0 in supp(P_D*(s_t))
  auto olc = open_loop_consistency(mdp, instance.data, h, {false});
  EXPECT_LE(olc.weak_eps, Rational(1, 2));
  auto star_ac = optimal_chunk_value(mdp, h);
  auto cloned = cloned_chunk_policy_value(mdp, instance.data, h);
  EXPECT_TRUE(cloned.exact_at(0));
  auto vhat = behaviour_chunk_value(mdp, instance.data, h);
  return {olc.weak_eps, opt.V[0], star_ac.V[0], cloned.lo[0], vhat.at(0)};
}

class VbTight : public ::testing::TestWithParam<int> {};

TEST_P(VbTight, OptimalityGapEqualsTheBound) {
  const int h = GetParam();
  for (const auto& gamma : gammas)
    for (const auto& delta : deltas) {
      SCOPED_TRACE("h " + std::to_string(h) + " gamma " + to_text(gamma) + " delta " + to_text(delta));
      auto instance = constructions::corollary_vbtight<Rational>(h, gamma, delta);
      ASSERT_EQ(instance.mdp.num_states(), 3 * h - 1);
      auto m = measure(instance);
      EXPECT_EQ(m.eps, delta / 2);  // the proof's OLC computation
      Rational bound = bounds::corollary_vb(gamma, h, m.eps);
      EXPECT_EQ(m.v_star - m.v_star_ac, bound);
      // corollary:vb's chain on its own tight instance: V* - V*_ac <= V* - V~_ac <= bound.
      EXPECT_EQ(m.v_hat, m.v_star);        // the proof's key step: Vhat_ac on D* is V*
      EXPECT_EQ(m.v_star_ac, m.v_cloned);  // by symmetry every chunk earns the same from X0
      EXPECT_LE(m.v_star - m.v_cloned, bound);
    }
}

INSTANTIATE_TEST_SUITE_P(Grid, VbTight, ::testing::Values(2, 3, 4, 5, 8));

// Erratum: the proof lists pi*(a=0 | B_i) = 1/2. Action 1 at B_i earns 0,
// so that policy is not optimal (the kernel names the offence), and its data
// is not the D* of the proof's own P_D* table.
TEST(VbTightErratum, HalfAtBIsNotOptimal) {
  const int h = 3;
  auto instance = constructions::corollary_vbtight<Rational>(h, Rational(9, 10), Rational(1, 2));
  auto& policy = std::get<MarkovBehaviour<Rational>>(instance.data.components[0].behaviour);
  for (int i = 1; i < h; ++i) policy.steps[0].at_state[3 * i] = {{0, Rational(1, 2)}, {1, Rational(1, 2)}};
  auto opt = optimal_values(instance.mdp);
  EXPECT_NE(test::optimality_violation(instance.mdp, instance.data, h, opt.greedy), "");
}

TEST(VbTightExample, BundledJsonIsTheConstruction) {
  auto instance = constructions::corollary_vbtight<Rational>(3, Rational(9, 10), Rational(1, 5));
  auto back = read_instance_string(test::check_bundled_example("corollary_vbtight", instance));
  auto m = measure(back);
  EXPECT_EQ(m.v_star - m.v_star_ac, bounds::corollary_vb(back.mdp.gamma, back.h, m.eps));
}

}  // namespace

}  // namespace test_corollary_vbtight
