// olc_check's report does not depend on --threads: the per-start-state
// stages (parallel_map) give the same report, byte for byte, on one thread
// and on four, in every scalar, on the bundled examples and on seeded random
// instances. The suites run the kernel on one thread (ctest runs them side by
// side), so this is where its threaded path is compared with the sequential.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mdp/json_io.hpp"
#include "support/random_instances.hpp"
#include "support/run_tool.hpp"

namespace test_olc_check_threads {
namespace {

using olc::test_support::run_tool;

// Both thread counts on one file: the same exit code and output.
void expect_same_on_threads(const std::filesystem::path& file, const std::string& options) {
  const std::string args = "--json " + options + " " + file.string();
  auto one = run_tool(OLC_CHECK_BINARY, "--threads 1 " + args, "olc_check_threads");
  auto four = run_tool(OLC_CHECK_BINARY, "--threads 4 " + args, "olc_check_threads");
  ASSERT_NE(one.exit_code, 2) << file << " " << options << ": " << one.err;
  EXPECT_EQ(one.exit_code, four.exit_code) << file << " " << options;
  EXPECT_EQ(one.out, four.out) << file << " " << options;
  EXPECT_FALSE(one.out.empty()) << file << " " << options;
}

}  // namespace

TEST(OlcCheckThreads, ExamplesReportTheSameOnOneAndFourThreads) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(OLC_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".json") continue;
    for (const char* scalar : {"exact", "double"})
      expect_same_on_threads(entry.path(), std::string("--scalar ") + scalar);
    ++files;
  }
  EXPECT_GE(files, 10);
}

TEST(OlcCheckThreads, RandomInstancesReportTheSameOnOneAndFourThreads) {
  const auto dir = olc::test_support::scratch("olc_check_threads_random");
  olc::test::RandomInstanceOptions options;
  options.min_states = 4, options.max_states = 7;  // several start states to split
  int instances = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto file = dir / ("seed" + std::to_string(seed) + ".json");
    std::ofstream(file) << olc::write_instance_json(olc::test::random_instance(seed, options));
    expect_same_on_threads(file, seed % 3 == 0 ? "--scalar double" : "");
    ++instances;
  }
  EXPECT_EQ(instances, 30);
}

}  // namespace test_olc_check_threads
