// delta_n (def:suboptdata) and delta~_n (def:suboptdata-complete): the min
// and max over supp(P_D(s_t, a_t)) of Q*(s,a) - E_D[R_{t:t+n} + gamma^n V*(s_{t+n}) | s,a].
#include <gtest/gtest.h>

#include "mdp/json_io.hpp"
#include "properties/suboptimality.hpp"
#include "solvers/optimal.hpp"
#include "support/instances.hpp"
#include "support/random_instances.hpp"

using namespace olc;

namespace test_suboptimality {
namespace {

// Fork (gamma = 9/10), data uniform at A, u at B, v at C. At A both actions
// are optimal; v at C loses Q*(C,u) - Q*(C,v) = 1/4. From (A, a) the data is
// at C with probability 1/2 at step 1: L_2(A, a) = gamma/2 * 1/4 = 9/80;
// from (B, u) and (C, v) step 1 is at A, where every action is optimal.
TEST(Suboptimality, ForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto opt = optimal_values(instance.mdp);
  auto sub = data_suboptimality(instance.mdp, instance.data, 2, opt.V, opt.Q);
  EXPECT_EQ(sub.loss.size(), 2u);  // supp(P_D(s_t, a_t)) = {(A,u), (A,v)}: the data starts at A only
  EXPECT_EQ(sub.delta_tilde, Rational(9, 80));
  EXPECT_EQ(sub.delta, Rational(9, 80));
  auto one = data_suboptimality(instance.mdp, instance.data, 1, opt.V, opt.Q);
  EXPECT_EQ(one.delta_tilde, 0);  // n = 1: E[r + gamma V*(s_{t+1})] = Q* exactly
}

// The loss telescopes into the data's discounted advantage losses at steps
// 1..n-1: L_n(s,a) = sum_k gamma^k E_D[V*(s_{t+k}) - Q*(s_{t+k}, a_{t+k}) | s, a].
TEST(Suboptimality, EqualsDiscountedAdvantageLossesOnRandomInstances) {
  for (std::uint64_t seed = 2000; seed < 2150; ++seed) {
    auto instance = test::random_instance(seed);
    const auto& mdp = instance.mdp;
    auto opt = optimal_values(mdp);
    for (int n : {1, 2, instance.segment_length()}) {
      auto sub = data_suboptimality(mdp, instance.data, n, opt.V, opt.Q);
      EXPECT_LE(sub.delta, sub.delta_tilde);
      EXPECT_GE(sub.delta, 0) << "seed " << seed;
      for (const auto& [sa, loss] : sub.loss) {
        auto joint = data_marginals(mdp, instance.data, sa.first, n, sa.second);
        const Rational q = joint.state[0].at(sa.first);
        Rational expected(0), discount(1);
        for (int k = 1; k < n; ++k) {
          discount *= mdp.gamma;
          for (const auto& [xa, p] : joint.state_action[static_cast<std::size_t>(k)])
            expected += discount * p / q * (opt.V[xa.first] - opt.Q[mdp.index(xa.first, xa.second)]);
        }
        EXPECT_EQ(loss, expected) << "seed " << seed << " n " << n;
        EXPECT_GE(sub.delta_tilde, loss);
        EXPECT_LE(sub.delta, loss);
      }
    }
  }
}

// Data that plays only greedy actions is 0-sub-optimal and 0-optimal.
TEST(Suboptimality, OptimalDataLosesNothing) {
  for (std::uint64_t seed = 3000; seed < 3060; ++seed) {
    auto instance = test::random_instance(seed);
    const auto& mdp = instance.mdp;
    auto opt = optimal_values(mdp);
    for (auto& c : instance.data.components) {
      MarkovBehaviour<Rational> b;
      b.steps.resize(1);
      b.steps[0].at_state.resize(mdp.num_states());
      for (int s = 0; s < mdp.num_states(); ++s) b.steps[0].at_state[s] = {{opt.greedy[s].front(), Rational(1)}};
      c.behaviour = b;
      c.open_loop = false;
    }
    auto sub = data_suboptimality(mdp, instance.data, instance.n, opt.V, opt.Q);
    EXPECT_EQ(sub.delta_tilde, 0);
    EXPECT_EQ(sub.delta, 0);
  }
}

}  // namespace

}  // namespace test_suboptimality
