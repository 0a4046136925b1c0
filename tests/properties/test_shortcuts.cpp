// def:ss: the least theta_h for which M is free of theta_h-stochastic
// shortcuts, R_{t:t+h} + gamma^h V*(s_{t+h}) - V*(s_t) <= theta_h on every
// T-possible path; and the undiscounted form as printed (V*(s_{t+h}) without
// gamma^h), reports/errata/def_ss.md.
#include <gtest/gtest.h>

#include "mdp/json_io.hpp"
#include "mdp/random_instances.hpp"
#include "properties/shortcuts.hpp"
#include "solvers/optimal.hpp"
#include "support/instances.hpp"
#include "support/optvar_brute.hpp"

using namespace olc;

namespace test_shortcuts {
namespace {
constexpr int A = 0, B = 1, C = 2, u = 0;

Rational brute_shortcut(const Mdp<Rational>& mdp, int h, const std::vector<Rational>& V, bool discounted) {
  Rational theta(0);
  bool first = true;
  const Rational w = discounted ? power(mdp.gamma, h) : Rational(1);
  for (int s = 0; s < mdp.num_states(); ++s) {
    std::vector<test::BrutePath> paths;
    test::brute_paths(
        mdp, s, h,
        [&](int, int) {
          std::vector<int> all;
          for (int a = 0; a < mdp.num_actions(); ++a) all.push_back(a);
          return all;
        },
        paths);
    for (const auto& p : paths) {
      Rational adv = test::brute_value(mdp, p, V, w) - V[static_cast<std::size_t>(s)];
      if (first || adv > theta) theta = adv, first = false;
    }
  }
  return theta;
}
}  // namespace

// Fork, h = 2: the lucky path A -> B (u, reward 1) -> A beats V*(A) by
// gamma (1 - (1 + 1/4)/2) = gamma * 3/8.
TEST(Shortcuts, ForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto opt = optimal_values(instance.mdp);
  auto ss = stochastic_shortcuts(instance.mdp, 2, opt.V);
  EXPECT_EQ(ss.theta, Rational(9, 10) * Rational(3, 8));
  EXPECT_EQ(ss.witness.states, (std::vector<int>{A, B, A}));
  EXPECT_EQ(ss.witness.actions[1], u);
  EXPECT_EQ(ss.per_state[B], ss.per_state[C]);  // from B or C: one step back to A, then the fork
}

// A deterministic MDP has no stochastic shortcut (theta = 0) with the
// discount; the printed form without gamma^h gives theta >= (1 - gamma^h) min V* > 0
// whenever rewards are positive, so it can never vanish (appendix:ssf's
// "as alpha, theta -> 0" needs the discount).
TEST(Shortcuts, DeterministicMdpIsFreeOnlyWithTheDiscount) {
  auto mdp = make_mdp<Rational>({"p", "q"}, {"a", "b"}, Rational(9, 10));
  set_transition(mdp, 0, 0, 1, Rational(1));
  set_transition(mdp, 0, 1, 0, Rational(1));
  set_transition(mdp, 1, 0, 0, Rational(1));
  set_transition(mdp, 1, 1, 1, Rational(1));
  set_reward(mdp, 0, 0, Rational(1));
  set_reward(mdp, 0, 1, Rational(1, 2));
  set_reward(mdp, 1, 0, Rational(1, 4));
  set_reward(mdp, 1, 1, Rational(1));
  auto opt = optimal_values(mdp);
  for (int h : {2, 3, 5}) {
    EXPECT_EQ(stochastic_shortcuts(mdp, h, opt.V).theta, 0) << h;
    auto printed = stochastic_shortcuts(mdp, h, opt.V, false);
    EXPECT_GE(printed.theta, (1 - power(mdp.gamma, h)) * std::min(opt.V[0], opt.V[1])) << h;
    EXPECT_GT(printed.theta, 0);
  }
}

TEST(Shortcuts, EqualsBruteForceOnRandomInstances) {
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    auto instance = random::random_instance(seed);
    const auto& mdp = instance.mdp;
    auto opt = optimal_values(mdp);
    for (bool discounted : {true, false}) {
      auto ss = stochastic_shortcuts(mdp, instance.h, opt.V, discounted);
      ASSERT_EQ(ss.theta, brute_shortcut(mdp, instance.h, opt.V, discounted)) << "seed " << seed;
      // The witness is a T-possible path attaining theta.
      const auto& w = ss.witness;
      ASSERT_EQ(w.states.size(), static_cast<std::size_t>(instance.h) + 1);
      for (int k = 0; k < instance.h; ++k)
        EXPECT_GT(
            mdp.transition_probability(w.states[static_cast<std::size_t>(k)], w.actions[static_cast<std::size_t>(k)],
                                       w.states[static_cast<std::size_t>(k) + 1]),
            0);
      test::BrutePath p{w.states, w.actions};
      EXPECT_EQ(test::brute_value(mdp, p, opt.V, discounted ? power(mdp.gamma, instance.h) : Rational(1)) -
                    opt.V[static_cast<std::size_t>(w.states[0])],
                ss.theta);
      EXPECT_GE(ss.theta, 0);  // the optimal policy's expected advantage is 0
    }
    // Rewards in [0, 1], so V* >= 0 and the printed form bounds the discounted one.
    EXPECT_GE(stochastic_shortcuts(mdp, instance.h, opt.V, false).theta,
              stochastic_shortcuts(mdp, instance.h, opt.V).theta);
  }
}

}  // namespace test_shortcuts
