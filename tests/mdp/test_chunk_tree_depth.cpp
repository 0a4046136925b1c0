// The chunk prefix tree at depths no recursion survives: its walks keep an
// explicit stack, and memory grows linearly in h (each level holds only its
// own forward distribution).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "mdp/chunk_tree.hpp"
#include "mdp/json_io.hpp"

using namespace olc;

namespace test_chunk_tree_depth {
namespace {

// Peak resident set size of this process in MiB (VmHWM), -1 if unknown.
// ctest runs each test of this suite in a process of its own.
long peak_rss_mib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      long kib = -1;
      status >> kib;
      return kib < 0 ? -1 : kib / 1024;
    }
    status.ignore(1 << 20, '\n');
  }
  return -1;
}

bool sanitized() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return true;
#endif
#endif
  return false;
}

// The bound asserted at h = 100000: one chunk with h + 1 joint and rollout
// distributions, h + 1 stack levels and h + 1 count memo entries, each a few
// hundred bytes, is tens of MiB; the former copies of the forward vectors
// per level needed h^2 / 2 distributions (h = 4000 took 1.25 GB).
constexpr long rss_bound_mib = 256;

// One state "s", actions a (and b), s -> s under each, data playing a only
// (or a and b uniformly, `two_actions`).
std::string loop_instance(int h, bool two_actions) {
  std::string actions = two_actions ? R"(["a", "b"])" : R"(["a"])";
  std::string transitions = two_actions ? R"({"s": {"a": {"s": 1}, "b": {"s": 1}}})" : R"({"s": {"a": {"s": 1}}})";
  std::string policy = two_actions ? R"({"s": {"a": "1/2", "b": "1/2"}})" : R"({"s": {"a": 1}})";
  return R"({"format": "olc-mdp/1", "gamma": "1/2", "h": )" + std::to_string(h) + R"(, "states": ["s"], "actions": )" +
         actions + R"(, "transitions": )" + transitions +
         R"(, "rewards": {"s": {"a": 1}}, "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": )" +
         policy + "}]}}";
}

ReadOptions deep() {
  ReadOptions o;
  o.max_h = 1000000;
  return o;
}

}  // namespace

TEST(ChunkTreeDepth, OneStateAtAHundredThousandSteps) {
  const int h = 100000;
  auto instance = read_instance_string(loop_instance(h, false), deep());
  EXPECT_EQ(count_supported_chunks(instance.mdp, instance.data, 0, h), 1u);
  int leaves = 0;
  for_each_supported_chunk(instance.mdp, instance.data, 0, h, [&](const ChunkLeaf<Rational>& leaf) {
    ++leaves;
    EXPECT_EQ(leaf.actions.size(), static_cast<std::size_t>(h));
    EXPECT_EQ(leaf.probability, Rational(1));
    ASSERT_EQ(leaf.joint.size(), static_cast<std::size_t>(h) + 1);
    ASSERT_EQ(leaf.rollout.size(), static_cast<std::size_t>(h) + 1);
    for (int k : {0, 1, h / 2, h - 1, h}) {
      EXPECT_EQ(leaf.joint[static_cast<std::size_t>(k)], (SparseDistribution<Rational>{{0, Rational(1)}})) << k;
      EXPECT_EQ(leaf.rollout[static_cast<std::size_t>(k)], (SparseDistribution<Rational>{{0, Rational(1)}})) << k;
    }
  });
  EXPECT_EQ(leaves, 1);
  const long peak = peak_rss_mib();
  RecordProperty("peak_rss_mib", static_cast<int>(peak));
  ASSERT_GT(peak, 0) << "no VmHWM in /proc/self/status";
  // AddressSanitizer's shadow memory and quarantine multiply the footprint;
  // a tree quadratic in h (1.25 GB at h = 4000) would still exceed 8x the bound.
  EXPECT_LT(peak, sanitized() ? 8 * rss_bound_mib : rss_bound_mib) << "peak RSS in MiB";
}

// Two actions: 2^h chunks, counted on supports with the memo (one node per
// level) without enumerating them; the count saturates at 2^64 - 1.
TEST(ChunkTreeDepth, CountSaturatesAtDepth) {
  for (int h : {63, 64, 65, 20000}) {
    auto instance = read_instance_string(loop_instance(h, true), deep());
    const std::uint64_t expected = h < 64 ? std::uint64_t{1} << h : std::numeric_limits<std::uint64_t>::max();
    EXPECT_EQ(count_supported_chunks(instance.mdp, instance.data, 0, h), expected) << "h = " << h;
  }
}

// The walk enumerates every chunk, in action order, with the probability of
// each: 2^-h for the uniform policy; the backward pass conditions on the
// whole chunk at every level.
TEST(ChunkTreeDepth, EnumerationOrderAndProbabilities) {
  const int h = 12;
  auto instance = read_instance_string(loop_instance(h, true), deep());
  std::uint64_t leaves = 0, previous = 0;
  for_each_supported_chunk(instance.mdp, instance.data, 0, h, [&](const ChunkLeaf<Rational>& leaf) {
    std::uint64_t code = 0;  // the chunk as a binary number, a = 0, b = 1
    for (int a : leaf.actions) code = 2 * code + static_cast<std::uint64_t>(a);
    if (leaves > 0) {
      EXPECT_EQ(code, previous + 1);
    }
    previous = code;
    ++leaves;
    EXPECT_EQ(leaf.probability, Rational(1, 1 << h));
    for (int k = 0; k <= h; ++k)
      EXPECT_EQ(probability_of(leaf.joint[static_cast<std::size_t>(k)], 0), Rational(1, 1 << h)) << "k = " << k;
  });
  EXPECT_EQ(leaves, std::uint64_t{1} << h);
}

}  // namespace test_chunk_tree_depth
