#include <gtest/gtest.h>

#include "mdp/json_io.hpp"
#include "solvers/chunk_values.hpp"
#include "support/instances.hpp"
#include "support/random_instances.hpp"

using namespace olc;

namespace test_values {
namespace {
constexpr int A = 0, B = 1, C = 2, u = 0, v = 1;
const Rational gamma_fork(9, 10);
}  // namespace

// Fork by hand (gamma = 9/10): V*(A) = gamma (1/2 * 1 + 1/2 * 1/4) / (1 - gamma^2) = 225/76.
TEST(OptimalValues, ForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto opt = optimal_values(instance.mdp);
  EXPECT_EQ(opt.V[A], Rational(225, 76));
  EXPECT_EQ(opt.V[B], 1 + gamma_fork * Rational(225, 76));
  EXPECT_EQ(opt.Q[instance.mdp.index(B, v)], gamma_fork * Rational(225, 76));
  EXPECT_EQ(opt.greedy[A], (std::vector<int>{u, v}));  // both actions at A are equivalent
  EXPECT_EQ(opt.greedy[C], std::vector<int>{u});
}

// Vhat_ac(A) = (gamma * 1/2) / (1 - gamma^2) = 45/19; V_ac(A): the second
// action is u with probability 1/2 whatever s_{t+1}, E[R] = gamma 5/16.
TEST(ChunkValues, BehaviourAndClonedValuesForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto vhat = behaviour_chunk_value(instance.mdp, instance.data, 2);
  EXPECT_EQ(vhat.at(A), Rational(45, 19));
  auto vac = cloned_chunk_policy_value(instance.mdp, instance.data, 2);
  EXPECT_TRUE(vac.exact_at(A));
  EXPECT_EQ(vac.lo[A], Rational(225, 152));
  EXPECT_TRUE(vac.uncovered.empty());  // open-loop execution from A returns to A after h = 2
}

// Qhat+_ac: the second action reveals s_{t+1} (u <-> B, reward 1), so
// (u, u) and (v, u) tie at gamma + gamma^2 Vhat+; executed blind, (., u)
// earns V*(A).
TEST(ChunkValues, ChunkedFixedPointForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto fp = chunked_fixed_point(instance.mdp, instance.data, 2);
  EXPECT_EQ(fp.V.at(A), Rational(90, 19));
  EXPECT_EQ(qhat_by_chunk(fp, A).at({u, v}), gamma_fork * gamma_fork * Rational(90, 19));
  EXPECT_EQ(fp.best.at(A), (std::vector<std::vector<int>>{{u, u}, {v, u}}));
  auto v_plus = chunk_policy_value(instance.mdp, fp.best);
  EXPECT_TRUE(v_plus.exact_at(A));  // both tie-breaks earn the same
  EXPECT_EQ(v_plus.lo[A], Rational(225, 76));
  auto v_star_ac = optimal_chunk_value(instance.mdp, 2);
  EXPECT_EQ(v_star_ac.V[A], Rational(225, 76));
}

// V-bullet: after the first action the process is at B or C, which the data
// never covers as start states: the value is the interval over the actions
// there, [0, V*(A)], and B, C are named.
TEST(ExecutedValue, UncoveredStatesGiveASoundInterval) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto fp = chunked_fixed_point(instance.mdp, instance.data, 2);
  auto bullet = closed_loop_value(instance.mdp, first_actions(fp.best));
  EXPECT_EQ(bullet.uncovered, (std::vector<int>{B, C}));
  EXPECT_EQ(bullet.lo[A], Rational(0));
  EXPECT_EQ(bullet.hi[A], Rational(225, 76));
}

TEST(ExecutedValue, IntervalIsAPointWhenUncoveredActionsAreEquivalent) {
  // B's and C's two actions have equal rewards and transitions: no choice matters.
  std::string text = test::fork_mdp(test::fork_components);
  auto instance = read_instance_string(text);
  set_reward(instance.mdp, B, v, Rational(1));
  set_reward(instance.mdp, C, v, Rational(1, 4));
  auto bullet = closed_loop_value(instance.mdp, std::map<int, std::vector<int>>{{A, {u}}});
  EXPECT_TRUE(bullet.exact_at(A));
  EXPECT_EQ(bullet.lo[A], optimal_values(instance.mdp).V[A]);
}

TEST(NStep, FixedPointForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto ns = nstep_fixed_point(instance.mdp, instance.data, 2);
  EXPECT_EQ(ns.V.at(A), Rational(45, 19));
  EXPECT_EQ(ns.Q.at({A, u}), Rational(45, 19));
  EXPECT_EQ(ns.best.at(A), (std::vector<int>{u, v}));
}

// Property suite on random exact instances (data starts everywhere, so no
// state is uncovered and every executed value is a point).
TEST(ValuesProperty, OrderingsAndIdentities) {
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    auto instance = test::random_instance(seed);
    const auto& mdp = instance.mdp;
    const int h = instance.h;
    auto opt = optimal_values(mdp);
    auto fp = chunked_fixed_point(mdp, instance.data, h);
    auto v_plus = chunk_policy_value(mdp, fp.best);
    auto v_star_ac = optimal_chunk_value(mdp, h);
    auto bullet = closed_loop_value(mdp, first_actions(fp.best));
    for (int s = 0; s < mdp.num_states(); ++s) {
      EXPECT_LE(v_plus.hi[s], v_star_ac.V[s]) << "seed " << seed;
      EXPECT_LE(v_star_ac.V[s], opt.V[s]) << "seed " << seed;
      EXPECT_LE(bullet.hi[s], opt.V[s]) << "seed " << seed;
      EXPECT_LE(v_plus.lo[s], v_plus.hi[s]);
      // Bellman optimality of V* (independent of the solver's own stopping rule).
      for (int a = 0; a < mdp.num_actions(); ++a) EXPECT_LE(opt.Q[mdp.index(s, a)], opt.V[s]);
    }
  }
}

TEST(ValuesProperty, BehaviourValueOfOptimalDataIsVStar) {
  for (std::uint64_t seed = 500; seed <= 560; ++seed) {
    auto instance = test::random_instance(seed);
    auto opt = optimal_values(instance.mdp);
    // Replace the data by an optimal deterministic policy from every state.
    Component<Rational> c;
    c.name = "optimal";
    c.weight = 1;
    for (int s = 0; s < instance.mdp.num_states(); ++s) c.start[s] = Rational(1, instance.mdp.num_states());
    MarkovBehaviour<Rational> b;
    b.steps.resize(1);
    b.steps[0].at_state.resize(instance.mdp.num_states());
    for (int s = 0; s < instance.mdp.num_states(); ++s) b.steps[0].at_state[s] = {{opt.greedy[s].front(), Rational(1)}};
    c.behaviour = b;
    instance.data.components = {c};
    auto vhat = behaviour_chunk_value(instance.mdp, instance.data, instance.h);
    for (const auto& [s, value] : vhat) EXPECT_EQ(value, opt.V[s]) << "seed " << seed;
  }
}

TEST(ValuesProperty, OpenLoopDataHasUnbiasedBehaviourValue) {
  for (std::uint64_t seed = 600; seed <= 660; ++seed) {
    auto instance = test::random_instance(seed);
    for (auto& c : instance.data.components) {
      OpenLoopBehaviour<Rational> b;
      b.chunks_at.resize(instance.mdp.num_states());
      for (int s = 0; s < instance.mdp.num_states(); ++s) {
        std::vector<int> first(instance.h, s % instance.mdp.num_actions()), second(instance.h, 0);
        second.back() = 1;
        b.chunks_at[s] = {{first, Rational(1, 4)}, {second, Rational(3, 4)}};
      }
      c.behaviour = b;
      c.open_loop = true;
    }
    auto vhat = behaviour_chunk_value(instance.mdp, instance.data, instance.h);
    auto vac = cloned_chunk_policy_value(instance.mdp, instance.data, instance.h);
    for (const auto& [s, value] : vhat) {
      EXPECT_TRUE(vac.exact_at(s));
      EXPECT_EQ(vac.lo[s], value) << "seed " << seed;
    }
  }
}

// double against exact: within the certified error bound (plus 1e-12 for
// rounding in the final Bellman evaluation).
TEST(ValuesProperty, DoubleAgreesWithExactWithinItsCertifiedBound) {
  for (std::uint64_t seed = 700; seed <= 740; ++seed) {
    auto exact = test::random_instance(seed);
    auto approx = convert_instance<double>(exact);
    auto e = optimal_values(exact.mdp);
    auto d = optimal_values(approx.mdp);
    EXPECT_GT(d.error_bound, 0.0);
    for (int s = 0; s < exact.mdp.num_states(); ++s) EXPECT_NEAR(d.V[s], to_double(e.V[s]), d.error_bound + 1e-12);
    auto fe = chunked_fixed_point(exact.mdp, exact.data, exact.h);
    auto fd = chunked_fixed_point(approx.mdp, approx.data, exact.h);
    for (const auto& [s, value] : fe.V) EXPECT_NEAR(fd.V.at(s), to_double(value), fd.error_bound + 1e-12);
  }
}

// Value iteration in double (span rule where every option has one discount,
// the contraction rule otherwise), max and min, from 0 and from a far start,
// against exact policy iteration: within the certified error bound (plus
// 1e-12 for the rounding of the final Bellman evaluation).
TEST(ValuesProperty, ValueIterationWithinItsCertifiedBound) {
  int in_scope = 0;  // instances of two states or more
  for (std::uint64_t seed = 700; seed <= 740; ++seed) {
    auto exact = test::random_instance(seed);
    auto approx = convert_instance<double>(exact);
    auto exact_model = primitive_model(exact.mdp);
    auto model = primitive_model(approx.mdp);
    // Every other seed: one option of state 0 a two-step option (discount
    // gamma^2), so the model mixes discounts.
    if (seed % 2 == 1) {
      exact_model.options[0][0].discount *= exact.mdp.gamma;
      model.options[0][0].discount *= approx.mdp.gamma;
    }
    in_scope += model.size() >= 2;
    const std::vector<double> far(static_cast<std::size_t>(model.size()), 1e3);
    for (bool maximize : {true, false})
      for (const std::vector<double>* initial : {static_cast<const std::vector<double>*>(nullptr), &far}) {
        auto e = detail::policy_iteration(exact_model, maximize);
        auto d = detail::value_iteration(model, maximize, value_iteration_target, initial);
        const double bound = std::max(d.error_bound, certified_error(model, d.value, maximize));
        EXPECT_GT(bound, 0.0);
        for (int s = 0; s < model.size(); ++s)
          EXPECT_NEAR(d.value[s], to_double(e.value[s]), bound + 1e-12) << "seed " << seed << " state " << s;
      }
  }
  EXPECT_GE(in_scope, 30);
}

}  // namespace test_values
