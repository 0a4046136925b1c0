// def:opt-var: local (per component, given s_t, a_t) and global (the
// mixture, given s_t, a_{t:t+h}) optimality variability, computed by the
// dynamic programmes of properties/variability.hpp, against a hand-computed
// instance and against brute-force enumeration of every supported segment.
#include <gtest/gtest.h>

#include "mdp/json_io.hpp"
#include "mdp/random_instances.hpp"
#include "properties/variability.hpp"
#include "solvers/optimal.hpp"
#include "support/instances.hpp"
#include "support/optvar_brute.hpp"

using namespace olc;

namespace test_variability {
namespace {
constexpr int A = 0, B = 1, C = 2, u = 0, v = 1;
}

// Fork (tests/support/instances.hpp), h = 2, gamma = 9/10. From A with a_t = u
// (or v) the segment goes through B (then u, reward 1) or C (then v, reward
// 0) and back to A: R + gamma^2 V*(A) differs by gamma * 1 = 9/10. Given the
// whole chunk the path is determined (u at s_{t+1} means B): global 0.
TEST(Variability, ForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  auto opt = optimal_values(instance.mdp);
  auto local = local_variability(instance.mdp, instance.data, 2, opt.V);
  EXPECT_EQ(local.theta, Rational(9, 10));
  EXPECT_EQ(local.witness.component, 0);
  EXPECT_EQ(local.witness.start, A);
  EXPECT_EQ(local.witness.max_path.states, (std::vector<int>{A, B, A}));
  EXPECT_EQ(local.witness.max_path.actions[1], u);
  EXPECT_EQ(local.witness.min_path.states, (std::vector<int>{A, C, A}));
  EXPECT_EQ(local.witness.min_path.actions[1], v);
  EXPECT_EQ(local.witness.max_path.value - local.witness.min_path.value, Rational(9, 10));
  auto global = global_variability(instance.mdp, instance.data, 2, opt.V);
  EXPECT_EQ(global.theta, 0);
  EXPECT_EQ(global.chunks, 4u);
}

// Explicit segments: the same spreads as the Markov form of the fork.
TEST(Variability, ForkSegmentsAndEpisodes) {
  for (const char* data : {test::fork_segments, test::fork_episodes}) {
    auto instance = read_instance_string(test::fork_mdp(data));
    auto opt = optimal_values(instance.mdp);
    EXPECT_EQ(local_variability(instance.mdp, instance.data, 2, opt.V).theta, Rational(9, 10));
    EXPECT_EQ(global_variability(instance.mdp, instance.data, 2, opt.V).theta, 0);
  }
}

// An open-loop chunk is rolled out through every T-possible path: given the
// chunk (u, u) from A the data reaches B or C, so the global spread is the
// reward difference of u at B and at C, gamma * (1 - 1/4).
TEST(Variability, OpenLoopChunkHasEveryRollout) {
  auto instance = read_instance_string(test::fork_mdp(R"({"components": [
      {"name": "scripted", "weight": 1, "start": {"A": 1}, "open_loop": true,
       "chunks": {"A": [{"actions": ["u", "u"], "p": 1}]}}]})"));
  auto opt = optimal_values(instance.mdp);
  auto global = global_variability(instance.mdp, instance.data, 2, opt.V);
  EXPECT_EQ(global.theta, Rational(9, 10) * Rational(3, 4));
  EXPECT_EQ(global.witness.condition, (std::vector<int>{u, u}));
  EXPECT_EQ(local_variability(instance.mdp, instance.data, 2, opt.V).theta, Rational(9, 10) * Rational(3, 4));
}

// The dynamic programmes equal the definitions read literally, on random
// exact instances (stationary, step-indexed and open-loop components).
TEST(Variability, EqualsBruteForceOnRandomInstances) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    auto instance = random::random_instance(seed);
    const auto& mdp = instance.mdp;
    auto opt = optimal_values(mdp);
    auto local = local_variability(mdp, instance.data, instance.h, opt.V);
    auto global = global_variability(mdp, instance.data, instance.h, opt.V);
    ASSERT_EQ(local.theta, test::brute_local(mdp, instance.data, instance.h, opt.V)) << "seed " << seed;
    ASSERT_EQ(global.theta, test::brute_global(mdp, instance.data, instance.h, opt.V)) << "seed " << seed;
    // Witnesses attain the spread and are supported segments of their event.
    EXPECT_EQ(local.witness.max_path.value - local.witness.min_path.value, local.theta);
    EXPECT_EQ(global.witness.max_path.value - global.witness.min_path.value, global.theta);
    EXPECT_EQ(global.witness.max_path.actions, global.witness.condition);
    EXPECT_EQ(global.witness.min_path.actions, global.witness.condition);
    EXPECT_EQ(local.witness.max_path.actions[0], local.witness.condition[0]);
    // theta^G of the mixture is at least each component's spread given the
    // chunk, and local spreads condition on less: theta^L >= theta^G for a
    // single component.
    if (instance.data.components.size() == 1) {
      EXPECT_GE(local.theta, global.theta);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

}  // namespace test_variability
