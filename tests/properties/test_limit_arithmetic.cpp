// The chunk count saturates instead of wrapping, and a count past every
// --max-chunks says to lower h instead of naming a value the flag refuses.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "mdp/json_io.hpp"
#include "properties/olc.hpp"

using namespace olc;

namespace test_limit_arithmetic {
namespace {

// One state, two actions looping, the data playing both uniformly: 2^h chunks.
std::string two_action_loop(int h) {
  return R"({"format": "olc-mdp/1", "gamma": "1/2", "h": )" + std::to_string(h) +
         R"(, "states": ["s"], "actions": ["a", "b"], "transitions": {"s": {"a": {"s": 1}, "b": {"s": 1}}},
      "rewards": {"s": {"a": 1}}, "data": {"components": [{"weight": 1, "start": {"s": 1},
      "policy": {"s": {"a": "1/2", "b": "1/2"}}}]}})";
}

}  // namespace

TEST(LimitArithmetic, ChunkCountPastEveryLimitSaysLowerH) {
  auto instance = read_instance_string(two_action_loop(70));
  EXPECT_EQ(count_supported_chunks(instance.mdp, instance.data, 0, 70), std::numeric_limits<std::uint64_t>::max());
  try {
    check_chunk_limit(instance.mdp, instance.data, 70, max_chunks_flag);
    FAIL() << "expected ChunkLimitError";
  } catch (const ChunkLimitError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("more than 1.8e19"), std::string::npos) << what;
    EXPECT_EQ(chunk_limit_advice(e, "--max-chunks"), "; lower h (no --max-chunks reaches it)");
  }
  // 2^40 pairs: within the flag's range, so the message names the value to pass.
  auto smaller = read_instance_string(two_action_loop(40));
  try {
    check_chunk_limit(smaller.mdp, smaller.data, 40, 1000);
    FAIL() << "expected ChunkLimitError";
  } catch (const ChunkLimitError& e) {
    EXPECT_EQ(chunk_limit_advice(e, "--max-chunks"), "; raise it with --max-chunks 1099511627776");
    EXPECT_EQ(chunk_limit_advice(e, ""), "; lower h");  // a tool with no chunk-limit option
  }
}

}  // namespace test_limit_arithmetic
