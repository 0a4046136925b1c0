// The suites' main. ctest -j N runs N suites side by side, so the kernel's
// worker threads (parallel_map) run on one thread here: more would only
// contend for the same cores. The suites that are about threads set their
// own count (tests/mdp/test_parallel.cpp, tests/cli/test_olc_check_threads.cpp).
#include <gtest/gtest.h>

#include "mdp/limits.hpp"

int main(int argc, char** argv) {
  olc::set_worker_threads(1);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
