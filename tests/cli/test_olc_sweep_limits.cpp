// olc_sweep end to end: a row stopped by the chunk limit is reported as a
// limit (exit 2, the summary line names the row), never as a failed row.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace test_olc_sweep_limits {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

// 2 states, 2 actions, h = 22: random data supporting 2^22 chunks at a
// state, past the sweeps' limit of 10^6 supported (s_t, chunk) pairs.
TEST(OlcSweepLimits, ChunkLimitRowIsALimit) {
  const auto dir = std::filesystem::temp_directory_path() / ("olc_sweep_limits_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto csv = dir / "rows.csv", err = dir / "err";
  // Built by appending: GCC 12 warns falsely (-Warray-bounds) on a chain of
  // + over temporaries here.
  std::string command = OLC_SWEEP_BINARY;
  command += " -q thm:suboptact --random 1 --seed 201 --horizons 22:22 --states 2:2 --actions 2:2 -o ";
  command += csv.string();
  command += " 2> ";
  command += err.string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << command;
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string message = slurp(err);
  EXPECT_EQ(message.find('\n'), message.size() - 1) << message;  // one line
  EXPECT_NE(message.find("0 errors, 1 stopped at a limit (first: seed 201: the data supports"), std::string::npos)
      << message;
  const std::string rows = slurp(csv);
  EXPECT_NE(rows.find("\n201,"), std::string::npos) << rows;
  EXPECT_NE(rows.find("\"limit: the data supports"), std::string::npos) << rows;
  EXPECT_EQ(rows.find("error:"), std::string::npos) << rows;
  std::filesystem::remove_all(dir);
}

}  // namespace test_olc_sweep_limits
