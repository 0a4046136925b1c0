// The least eps for which T is eps-deterministic (appendix:edyn), with its
// witness, f and the residual dynamics T~.
#include <gtest/gtest.h>

#include "constructions/thm_bcvbiastight.hpp"
#include "mdp/json_io.hpp"
#include "properties/determinism.hpp"
#include "support/instances.hpp"
#include "support/random_instances.hpp"

using namespace olc;

TEST(Determinism, ForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto det = determinism(instance.mdp);
  EXPECT_EQ(det.eps, Rational(1, 2));
  EXPECT_EQ(det.state, 0);                        // A, where both actions split 1/2, 1/2
  EXPECT_EQ(det.f[instance.mdp.index(1, 0)], 0);  // B -> A surely
}

TEST(Determinism, DeterministicDynamicsHaveEpsZero) {
  for (std::uint64_t seed = 1; seed < 40; ++seed) {
    auto instance = test::random_instance(seed);
    for (auto& row : instance.mdp.transitions) row = {{row.front().next, Rational(1)}};
    EXPECT_EQ(determinism(instance.mdp).eps, 0);
  }
}

TEST(Determinism, BcvbiasTightIsMinDeltaOneMinusDelta) {
  for (int twelfths = 0; twelfths <= 12; ++twelfths) {
    Rational delta(twelfths, 12);
    auto instance = constructions::thm_bcvbiastight<Rational>({3, true}, Rational(1, 2), delta);
    EXPECT_EQ(determinism(instance.mdp).eps, std::min(delta, 1 - delta));
  }
}

// T = (1-eps) delta_f + eps T~ with T~ a distribution; and no smaller eps
// works: at the witness no successor has probability above 1 - eps.
TEST(Determinism, DecompositionAndMinimalityOnRandomInstances) {
  for (std::uint64_t seed = 1000; seed < 1200; ++seed) {
    auto instance = test::random_instance(seed);
    const auto& mdp = instance.mdp;
    auto det = determinism(mdp);
    ASSERT_GE(det.state, 0);
    for (const auto& t : mdp.next(det.state, det.action)) EXPECT_LE(t.probability, 1 - det.eps);
    for (int s = 0; s < mdp.num_states(); ++s)
      for (int a = 0; a < mdp.num_actions(); ++a) {
        int f = det.f[mdp.index(s, a)];
        EXPECT_GE(mdp.transition_probability(s, a, f), 1 - det.eps);
        if (det.eps == 0) continue;
        Rational total(0);
        for (const auto& [x, p] : det.residual(mdp, s, a)) {
          EXPECT_GT(p, 0);
          total += p;
          Rational rebuilt = det.eps * p + (x == f ? 1 - det.eps : Rational(0));
          EXPECT_EQ(rebuilt, mdp.transition_probability(s, a, x));
        }
        EXPECT_EQ(total, 1);
      }
  }
}

TEST(Determinism, UnavailableActionsImposeNothing) {
  auto mdp = make_mdp<Rational>({"s", "t"}, {"a", "b"}, Rational(1, 2));
  set_transition(mdp, 0, 0, 1, Rational(1));
  set_transition(mdp, 1, 0, 1, Rational(2, 3));
  set_transition(mdp, 1, 0, 0, Rational(1, 3));
  // (s, b) and (t, b) unavailable.
  auto det = determinism(mdp);
  EXPECT_EQ(det.eps, Rational(1, 3));
  EXPECT_EQ(det.state, 1);
  EXPECT_EQ(det.f[mdp.index(0, 1)], -1);
}
