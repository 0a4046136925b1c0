#include <gtest/gtest.h>

#include "mdp/chunk_tree.hpp"
#include "mdp/json_io.hpp"
#include "support/instances.hpp"
#include "support/random_instances.hpp"

using namespace olc;

namespace test_distributions {
namespace {
constexpr int A = 0, B = 1, C = 2, u = 0, v = 1;
}

TEST(DataMarginals, ForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto m = data_marginals(instance.mdp, instance.data, A, 2);
  EXPECT_EQ(m.state_action[0].at({A, u}), Rational(1, 2));
  EXPECT_EQ(m.state_action[1].size(), 2u);
  EXPECT_EQ(m.state_action[1].at({B, u}), Rational(1, 2));
  EXPECT_EQ(m.state_action[1].at({C, v}), Rational(1, 2));
  EXPECT_EQ(m.state[2].at(A), Rational(1));
}

TEST(OpenLoopMarginals, ForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto m = open_loop_marginals(instance.mdp, instance.data, A, 2);
  ASSERT_EQ(m.state_action[1].size(), 4u);
  for (int s : {B, C})
    for (int a : {u, v}) EXPECT_EQ(m.state_action[1].at({s, a}), Rational(1, 4));
  EXPECT_EQ(m.state[2].at(A), Rational(1));
}

TEST(DataMarginals, FirstActionGivesTheJoint) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto m = data_marginals(instance.mdp, instance.data, A, 2, v);
  EXPECT_EQ(m.state[0].at(A), Rational(1, 2));
  EXPECT_EQ(m.state_action[1].at({B, u}), Rational(1, 4));
}

TEST(DataRepresentations, ComponentsSegmentsAndEpisodesAgree) {
  auto from_components = read_instance_string(test::fork_mdp(test::fork_components));
  auto from_segments = read_instance_string(test::fork_mdp(test::fork_segments));
  auto from_episodes = read_instance_string(test::fork_mdp(test::fork_episodes));
  for (const auto* other : {&from_segments, &from_episodes}) {
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(data_marginals(other->mdp, other->data, A, 2).state_action[k],
                data_marginals(from_components.mdp, from_components.data, A, 2).state_action[k]);
      EXPECT_EQ(open_loop_marginals(other->mdp, other->data, A, 2).state_action[k],
                open_loop_marginals(from_components.mdp, from_components.data, A, 2).state_action[k]);
    }
  }
}

TEST(DataMarginals, StepIndexedPolicyUsesTheStepNotTheState) {
  // policy_steps: step 0 plays u, step 1 plays v, whatever the state.
  auto instance = read_instance_string(test::fork_mdp(R"({"components": [{"weight": 1, "start": {"A": 1},
      "policy_steps": [{"A": {"u": 1}}, {"B": {"v": 1}, "C": {"v": 1}}]}]})"));
  auto m = data_marginals(instance.mdp, instance.data, A, 2);
  EXPECT_EQ(m.state_action[0].at({A, u}), Rational(1));
  EXPECT_EQ(m.state_action[1].at({B, v}), Rational(1, 2));
  EXPECT_EQ(m.state_action[1].at({C, v}), Rational(1, 2));
}

TEST(MixtureGivenStart, WeightsByStartDistribution) {
  // Component 0 (weight 1/4) starts at A; component 1 (weight 3/4) at A or B half each.
  auto instance = read_instance_string(test::fork_mdp(R"({"components": [
      {"weight": "1/4", "start": {"A": 1}, "policy": {"A": {"u": 1}, "B": {"u": 1}, "C": {"u": 1}}},
      {"weight": "3/4", "start": {"A": "1/2", "B": "1/2"}, "policy": {"A": {"v": 1}, "B": {"v": 1}, "C": {"v": 1}}}]})"));
  auto lambda = mixture_given_start(instance.data, A);
  ASSERT_EQ(lambda.size(), 2u);
  EXPECT_EQ(lambda[0].second, Rational(2, 5));  // (1/4) / (1/4 + 3/8)
  EXPECT_EQ(lambda[1].second, Rational(3, 5));
  auto starts = start_distribution(instance.data);
  EXPECT_EQ(starts.at(A), Rational(5, 8));
  EXPECT_EQ(starts.at(B), Rational(3, 8));
}

TEST(ChunkTree, ForkChunksConditionOnTheWholeChunk) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  int leaves = 0;
  for_each_supported_chunk(instance.mdp, instance.data, A, 2, [&](const ChunkLeaf<Rational>& leaf) {
    ++leaves;
    EXPECT_EQ(leaf.probability, Rational(1, 4));
    // The second action reveals s_{t+1}: u <-> B, v <-> C.
    int revealed = leaf.actions[1] == u ? B : C;
    EXPECT_EQ(probability_of(leaf.joint[1], revealed), Rational(1, 4));
    EXPECT_EQ(leaf.joint[1].size(), 1u);
    EXPECT_EQ(probability_of(leaf.rollout[1], B), Rational(1, 2));
  });
  EXPECT_EQ(leaves, 4);
  EXPECT_EQ(count_supported_chunks(instance.mdp, instance.data, A, 2), 4u);
}

// Two independent computations of the same numbers: the pair recursion (no
// chunks) against sums over the enumerated chunk tree.
TEST(DistributionsProperty, RecursionsAgreeWithChunkEnumeration) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    auto instance = test::random_instance(seed);
    const auto& mdp = instance.mdp;
    const int h = instance.h;
    for (int s : support_states(instance.data)) {
      auto data_m = data_marginals(mdp, instance.data, s, h);
      auto open_m = open_loop_marginals(mdp, instance.data, s, h);
      std::vector<StateDistribution<Rational>> data_state(h + 1), open_state(h + 1);
      std::vector<StateActionDistribution<Rational>> open_sa(h);
      Rational total(0);
      std::uint64_t leaves = 0;
      for_each_supported_chunk(mdp, instance.data, s, h, [&](const ChunkLeaf<Rational>& leaf) {
        ++leaves;
        total += leaf.probability;
        for (int k = 0; k <= h; ++k) {
          for (const auto& [x, p] : leaf.joint[k]) add_to(data_state[k], x, p);
          for (const auto& [y, p] : leaf.rollout[k]) add_to(open_state[k], y, leaf.probability * p);
          if (k < h)
            for (const auto& [y, p] : leaf.rollout[k])
              add_to(open_sa[k], std::pair{y, leaf.actions[k]}, leaf.probability * p);
        }
      });
      EXPECT_EQ(total, Rational(1)) << "seed " << seed;
      EXPECT_EQ(leaves, count_supported_chunks(mdp, instance.data, s, h)) << "seed " << seed;
      for (int k = 0; k <= h; ++k) {
        EXPECT_EQ(data_state[k], data_m.state[k]) << "seed " << seed << " k " << k;
        EXPECT_EQ(open_state[k], open_m.state[k]) << "seed " << seed << " k " << k;
        if (k < h) {
          EXPECT_EQ(open_sa[k], open_m.state_action[k]) << "seed " << seed << " k " << k;
        }
      }
    }
  }
}

TEST(Validation, PolicySilentAtAReachedState) {
  auto instance = read_instance_string(test::fork_mdp(R"({"components": [{"weight": 1, "start": {"A": 1},
      "policy": {"A": {"u": 1}, "B": {"u": 1}}}]})"));
  try {
    data_marginals(instance.mdp, instance.data, A, 2);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path, "data.components[0].policy.C");
    EXPECT_NE(std::string(e.what()).find("reaches at step 1"), std::string::npos) << e.what();
  }
}

}  // namespace test_distributions
