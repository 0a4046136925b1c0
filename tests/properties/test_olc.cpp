#include <gtest/gtest.h>

#include "constructions/thm_bcvbiastight.hpp"
#include "mdp/json_io.hpp"
#include "properties/olc.hpp"
#include "support/instances.hpp"
#include "support/random_instances.hpp"

using namespace olc;

TEST(OpenLoopConsistency, ForkByHand) {
  for (const char* data : {test::fork_components, test::fork_segments, test::fork_episodes}) {
    auto instance = read_instance_string(test::fork_mdp(data));
    auto olc = open_loop_consistency(instance.mdp, instance.data, instance.h);
    EXPECT_EQ(olc.weak_eps, Rational(1, 2));
    EXPECT_EQ(olc.per_state.at(0).weak_step, 1);
    EXPECT_EQ(olc.strong_eps, Rational(1, 2));
    EXPECT_EQ(olc.per_state.size(), 1u);
  }
}

// proof:bcvbiastight: with data from the optimal policy, weak eps_h = 2 delta (1 - delta).
class BcvbiasTightWeakOlc : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(BcvbiasTightWeakOlc, EqualsTwoDeltaOneMinusDelta) {
  auto [h, delta_twelfths] = GetParam();
  Rational delta(delta_twelfths, 12);
  auto instance = constructions::thm_bcvbiastight<Rational>({h, true}, Rational(9, 10), delta);
  auto olc = open_loop_consistency(instance.mdp, instance.data, h, {false});
  EXPECT_EQ(olc.weak_eps, 2 * delta * (1 - delta)) << "h " << h << " delta " << delta;
  EXPECT_EQ(olc.per_state.size(), 1u);  // supp(P_D(s_t)) = {X0}
}

INSTANTIATE_TEST_SUITE_P(Grid, BcvbiasTightWeakOlc,
                         ::testing::Combine(::testing::Values(2, 3, 5), ::testing::Values(0, 1, 3, 5, 6, 7, 12)));

TEST(OpenLoopConsistency, DeterministicDynamicsGiveWeakEpsZero) {
  for (std::uint64_t seed = 100; seed < 160; ++seed) {
    auto instance = test::random_instance(seed);
    auto& mdp = instance.mdp;
    // Keep only the first successor of every (s, a): T deterministic.
    for (auto& row : mdp.transitions) row = {{row.front().next, Rational(1)}};
    auto olc = open_loop_consistency(mdp, instance.data, instance.h, {false});
    EXPECT_EQ(olc.weak_eps, Rational(0)) << "seed " << seed;
  }
}

TEST(OpenLoopConsistency, OpenLoopDataHasStrongEpsZero) {
  test::RandomInstanceOptions options;
  for (std::uint64_t seed = 200; seed < 260; ++seed) {
    auto instance = test::random_instance(seed, options);
    // Make every component open-loop: a chunk distribution independent of states.
    for (auto& c : instance.data.components) {
      OpenLoopBehaviour<Rational> b;
      b.chunks_at.resize(instance.mdp.num_states());
      for (int s = 0; s < instance.mdp.num_states(); ++s) {
        std::vector<int> first(instance.h, 0), second(instance.h, s % instance.mdp.num_actions());
        second.back() = 1;
        b.chunks_at[s] = {{first, Rational(1, 3)}, {second, Rational(2, 3)}};
      }
      c.behaviour = b;
      c.open_loop = true;
    }
    auto olc = open_loop_consistency(instance.mdp, instance.data, instance.h);
    EXPECT_EQ(olc.weak_eps, Rational(0)) << "seed " << seed;
    EXPECT_EQ(olc.strong_eps, Rational(0)) << "seed " << seed;
  }
}

TEST(OpenLoopConsistency, StrongIsAtLeastWeakAndTvIsAtMostOne) {
  for (std::uint64_t seed = 300; seed < 360; ++seed) {
    auto instance = test::random_instance(seed);
    auto olc = open_loop_consistency(instance.mdp, instance.data, instance.h);
    EXPECT_GE(olc.strong_eps, olc.weak_eps);
    EXPECT_LE(olc.strong_eps, Rational(1));
    for (const auto& [s, at] : olc.per_state) EXPECT_LE(at.weak_eps, olc.weak_eps);
  }
}

// The three scalar modes compute the same quantity. Inputs are multiples of
// 1/120 and every value is a sum of at most a few thousand products of
// numbers in [0, 1]; double's relative error per operation is 2^-53, so
// 1e-12 is a generous bound; MPFR at 50 digits likewise within 1e-45.
TEST(OpenLoopConsistency, ScalarModesAgree) {
  Mpfr::default_precision(50);
  for (std::uint64_t seed = 400; seed < 430; ++seed) {
    auto exact = test::random_instance(seed);
    auto in_double = convert_instance<double>(exact);
    auto in_mpfr = convert_instance<Mpfr>(exact);
    auto e = open_loop_consistency(exact.mdp, exact.data, exact.h);
    auto d = open_loop_consistency(in_double.mdp, in_double.data, exact.h);
    auto m = open_loop_consistency(in_mpfr.mdp, in_mpfr.data, exact.h);
    EXPECT_NEAR(d.weak_eps, to_double(e.weak_eps), 1e-12);
    EXPECT_NEAR(d.strong_eps, to_double(e.strong_eps), 1e-12);
    EXPECT_LT(abs_value(m.weak_eps - from_rational<Mpfr>(e.weak_eps)), Mpfr("1e-45"));
    EXPECT_LT(abs_value(m.strong_eps - from_rational<Mpfr>(e.strong_eps)), Mpfr("1e-45"));
  }
}

TEST(ChunkLimit, StopsWithTheCountItWouldNeed) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  try {
    open_loop_consistency(instance.mdp, instance.data, 2, {true, 3});
    FAIL() << "expected ChunkLimitError";
  } catch (const ChunkLimitError& e) {
    EXPECT_NE(std::string(e.what()).find("supports 4 (s_t, chunk) pairs"), std::string::npos) << e.what();
    EXPECT_EQ(e.needed, std::optional<std::uint64_t>(4));
    EXPECT_EQ(chunk_limit_advice(e, "--max-chunks"), "; raise it with --max-chunks 4");
  }
}
