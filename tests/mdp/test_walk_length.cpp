// Walks h steps deep: the variability witnesses cost time linear in h (their
// paths are parent pointers, spelled out once), and a walk longer than the
// explicit segments or open-loop chunks the data holds is an InputError
// naming the component, never a read past their end.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "mdp/chunk_tree.hpp"
#include "mdp/json_io.hpp"
#include "properties/variability.hpp"
#include "solvers/optimal.hpp"

using namespace olc;

namespace test_walk_length {

template <class S>
Instance<S> as_scalar(const Instance<Rational>& exact) {
  if constexpr (std::is_same_v<S, Rational>)
    return exact;
  else
    return convert_instance<S>(exact);
}

template <class S>
class WalkLength : public ::testing::Test {};
using Scalars = ::testing::Types<Rational, Mpfr, double>;
TYPED_TEST_SUITE(WalkLength, Scalars);

// One state looping under "a" (reward 1) and "b" (reward 0), the data
// playing "a" only. gamma = 0 keeps every value at most 1 in all scalars, so
// the work measured is the paths' (exact gamma^k would have k bits).
std::string loop(int h) {
  return R"({"format": "olc-mdp/1", "gamma": "0", "h": )" + std::to_string(h) +
         R"(, "states": ["s"], "actions": ["a", "b"], "transitions": {"s": {"a": {"s": 1}, "b": {"s": 1}}},
      "rewards": {"s": {"a": 1}}, "data": {"components": [{"weight": 1, "start": {"s": 1},
      "policy": {"s": {"a": 1}}}]}})";
}

// The segment's value R_{t:t+h} + gamma^h V*(s) = r(s, a) = 1 at gamma = 0
// (every term past the first is an exact 0 in every scalar).
template <class S>
void expect_loop_path(const SegmentPath<S>& p, int h) {
  ASSERT_EQ(p.states.size(), static_cast<std::size_t>(h) + 1);
  ASSERT_EQ(p.actions.size(), static_cast<std::size_t>(h));
  for (int x : p.states) ASSERT_EQ(x, 0);
  for (int a : p.actions) ASSERT_EQ(a, 0);
  EXPECT_EQ(p.value, S(1));
}

// h = 100000: the paths copied per step held h^2 / 2 entries per path and
// level (tens of GB); linear work takes seconds (11 s in exact mode under
// AddressSanitizer on a loaded core), so the bound of 60 s separates the two.
TYPED_TEST(WalkLength, VariabilityWitnessesAtAHundredThousandSteps) {
  using S = TypeParam;
  const int h = 100000;
  ReadOptions deep;
  deep.max_h = static_cast<std::uint64_t>(h);
  const auto instance = as_scalar<S>(read_instance_string(loop(h), deep));
  const auto start = std::chrono::steady_clock::now();
  const auto optimal = optimal_values(instance.mdp);
  EXPECT_EQ(optimal.V[0], S(1));
  const auto global = global_variability(instance.mdp, instance.data, h, optimal.V);
  EXPECT_EQ(global.chunks, 1u);
  EXPECT_EQ(global.theta, S(0));  // one supported segment: max = min
  expect_loop_path(global.witness.max_path, h);
  expect_loop_path(global.witness.min_path, h);
  const auto local = local_variability(instance.mdp, instance.data, h, optimal.V);
  EXPECT_EQ(local.theta, S(0));
  expect_loop_path(local.witness.max_path, h);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ::testing::Test::RecordProperty("seconds", std::to_string(seconds));
  EXPECT_LT(seconds, 60.0);
}

// Segments of 2 actions (h = 2) walked 3 deep, as a library caller with
// another h would: an InputError naming the segments, from every walk.
TYPED_TEST(WalkLength, WalkPastTheSegmentsIsAnInputError) {
  using S = TypeParam;
  const auto instance = as_scalar<S>(read_instance_string(R"({"format": "olc-mdp/1", "gamma": "1/2", "h": 2,
      "states": ["s"], "actions": ["a"], "transitions": {"s": {"a": {"s": 1}}}, "rewards": {"s": {"a": 1}},
      "data": {"segments": [{"states": ["s", "s", "s"], "actions": ["a", "a"]}]}})"));
  const auto V = optimal_values(instance.mdp).V;
  auto expect_refused = [&](const char* walk, auto&& run) {
    try {
      run();
      ADD_FAILURE() << walk << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.path, "data.segments") << walk;
      EXPECT_NE(std::string(e.what()).find("a segment from state 's' has 2 actions, fewer than the 3"),
                std::string::npos)
          << walk << ": " << e.what();
    }
  };
  expect_refused("the chunk tree",
                 [&] { for_each_supported_chunk(instance.mdp, instance.data, 0, 3, [](const ChunkLeaf<S>&) {}); });
  expect_refused("the chunk count", [&] { count_supported_chunks(instance.mdp, instance.data, 0, 3); });
  expect_refused("the marginals", [&] { data_marginals(instance.mdp, instance.data, 0, 3); });
  expect_refused("theta_L", [&] { local_variability(instance.mdp, instance.data, 3, V); });
  expect_refused("theta_G", [&] { global_variability(instance.mdp, instance.data, 3, V); });
  // The length the data was read with is walked as before.
  EXPECT_EQ(count_supported_chunks(instance.mdp, instance.data, 0, 2), 1u);
}

// Open-loop chunks: the same refusal, naming the component.
TYPED_TEST(WalkLength, WalkPastTheChunksIsAnInputError) {
  using S = TypeParam;
  const auto instance = as_scalar<S>(read_instance_string(R"({"format": "olc-mdp/1", "gamma": "1/2", "h": 1,
      "states": ["s"], "actions": ["a"], "transitions": {"s": {"a": {"s": 1}}}, "rewards": {"s": {"a": 1}},
      "data": {"components": [{"weight": 1, "start": {"s": 1}, "chunks": {"s": [{"actions": ["a"], "p": 1}]}}]}})"));
  try {
    count_supported_chunks(instance.mdp, instance.data, 0, 2);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path, "data.components[0]");
    EXPECT_NE(std::string(e.what()).find("a chunk from state 's' has 1 actions, fewer than the 2"), std::string::npos)
        << e.what();
  }
}

}  // namespace test_walk_length
