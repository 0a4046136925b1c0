// RunControl's memory limit (olc_check --max-memory): the resident set is
// measured from the kernel, so memory a stage touches counts whoever
// allocated it, and check() stops the stage once it is past the limit.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <memory>
#include <thread>

#include "mdp/run_control.hpp"

using namespace olc;

namespace test_run_control {
namespace {

constexpr std::uint64_t mib = std::uint64_t{1} << 20;

// Allocates and touches `bytes`, so that they are resident. The empty asm
// makes the writes observable: clang otherwise elides the unused block.
std::unique_ptr<char[]> touched(std::uint64_t bytes) {
  std::unique_ptr<char[]> block(new char[bytes]);
  std::memset(block.get(), 1, bytes);
  asm volatile("" : : "r"(block.get()) : "memory");
  return block;
}

// Past the 10 ms between two reads of the resident set.
void wait_for_next_read() { std::this_thread::sleep_for(std::chrono::milliseconds(15)); }

}  // namespace

TEST(RunControlMemory, ResidentSetGrowsByWhatIsTouched) {
  const std::uint64_t before = resident_memory_bytes();
  ASSERT_GT(before, 0u);
  auto block = touched(256 * mib);
  const std::uint64_t after = resident_memory_bytes();
  EXPECT_GE(after, before + 250 * mib) << before << " -> " << after;
}

TEST(RunControlMemory, CheckStopsTheStageOnceTheResidentSetPassesTheLimit) {
  RunControl control;
  control.begin("a stage");
  control.set_memory_limit(resident_memory_bytes() + 128 * mib);
  wait_for_next_read();
  EXPECT_NO_THROW(control.check());
  auto block = touched(256 * mib);
  wait_for_next_read();
  try {
    control.check();
    FAIL() << "no MemoryLimitError with 256 MiB more resident than a limit 128 MiB above the start";
  } catch (const MemoryLimitError& e) {
    EXPECT_EQ(e.stage, "a stage");
    EXPECT_GT(e.resident, e.limit);
    const std::string expected = "memory limit reached while computing a stage (" +
                                 std::to_string((e.resident + mib - 1) / mib) + " MiB resident, limit " +
                                 std::to_string(e.limit / mib) + " MiB)";
    EXPECT_EQ(e.what(), expected);
  }
  // Without a limit nothing is read or thrown.
  control.set_memory_limit(0);
  wait_for_next_read();
  EXPECT_NO_THROW(control.check());
}

TEST(RunControlMemory, ANewStageFirstChargesTheOneBeforeIt) {
  RunControl control;
  control.begin("the first stage");
  control.set_memory_limit(1);  // below any process
  try {
    control.begin("the second stage");
    FAIL() << "begin did not check memory";
  } catch (const MemoryLimitError& e) {
    EXPECT_EQ(e.stage, "the first stage");
  }
}

}  // namespace test_run_control
