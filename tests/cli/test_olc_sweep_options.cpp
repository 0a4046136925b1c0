// olc_sweep's option parsing end to end: counts that would wrap, grids too
// large, write failures; each ends as one line on stderr with its exit status.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace test_olc_sweep_options {
namespace {

struct Run {
  int exit_code;
  std::string out, err;
  double seconds;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path scratch() {
  auto dir = std::filesystem::temp_directory_path() / ("olc_sweep_options_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// `redirect` replaces the capture of standard output (e.g. "> /dev/full").
Run run_sweep(const std::string& args, const std::string& redirect = "") {
  const auto dir = scratch();
  // Built by appending: GCC 12 warns falsely (-Warray-bounds) on a chain of
  // + over temporaries here.
  std::string command = OLC_SWEEP_BINARY;
  command += " -q ";
  command += args;
  command += " ";
  if (redirect.empty())
    command += "> ", command += (dir / "out").string();
  else
    command += redirect;
  command += " 2> ";
  command += (dir / "err").string();
  std::filesystem::remove(dir / "out");
  auto start = std::chrono::steady_clock::now();
  int status = std::system(command.c_str());
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {WEXITSTATUS(status), slurp(dir / "out"), slurp(dir / "err"), seconds};
}

// Exit `code`, one line on stderr naming `problem`, no CSV.
void expect_refused(const Run& run, int code, const std::string& problem) {
  EXPECT_EQ(run.exit_code, code) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find(problem), std::string::npos) << run.err;
  ASSERT_FALSE(run.err.empty());
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "not one line: " << run.err;
}

}  // namespace

TEST(OlcSweepOptions, CountsAndSeedsNeverWrap) {
  expect_refused(run_sweep("thm:suboptact --random 2 --seed 18446744073709551615"), 2, "--seed '18446744073709551615'");
  expect_refused(run_sweep("thm:suboptact --random 2 --seed -1"), 2, "--seed '-1'");
  // The last seed must fit the CSV's signed 64-bit seed column.
  expect_refused(run_sweep("thm:suboptact --random 2 --seed 9223372036854775807"), 2, "the seeds must stay at most");
  expect_refused(run_sweep("thm:suboptact --random -5"), 2, "--random '-5'");
  expect_refused(run_sweep("thm:suboptact --random 99999999999999999999"), 2, "--random");
  expect_refused(run_sweep("thm:suboptact --random 1000001"), 2, "more than --max-rows 1000000");
  expect_refused(run_sweep("thm:suboptact --random 2 --states 1:99999999999"), 2, "--states '1:99999999999'");
  expect_refused(run_sweep("thm:suboptact --random 2 --states 3000:3000 --actions 3000"), 2, "state-action pairs");
  // The largest seed that fits still runs.
  auto run = run_sweep("thm:suboptact --random 1 --seed 9223372036854775807");
  EXPECT_NE(run.exit_code, 2) << run.err;
  EXPECT_NE(run.out.find("\n9223372036854775807,"), std::string::npos) << run.out;
}

TEST(OlcSweepOptions, AGridTooLargeIsRefusedBeforeWork) {
  // 999 x 99 x 1001 x 2 (flip) points, each axis within its own cap of 100000 values.
  auto run = run_sweep("thm:bcvbiastight --grid h=2:1000:1 gamma=1/100:99/100:1/100 delta=0:1:1/1000");
  expect_refused(run, 2, "the grid has 197999802 points");
  EXPECT_LT(run.seconds, 30);
  expect_refused(run_sweep("thm:bcvbiastight --max-rows 10 --grid h=2,3 gamma=1/2 delta=0:1/2:1/20"), 2,
                 "more than --max-rows 10");
}

TEST(OlcSweepOptions, WriteFailuresExitOne) {
  expect_refused(run_sweep("thm:bcvbiastight --grid h=2 gamma=1/2 delta=1/4 -o /dev/full"), 1,
                 "cannot write /dev/full: No space left on device");
  auto run = run_sweep("thm:bcvbiastight --grid h=2 gamma=1/2 delta=1/4", "> /dev/full");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("cannot write standard output"), std::string::npos) << run.err;
  run = run_sweep("--list", "> /dev/full");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("cannot write standard output"), std::string::npos) << run.err;
}

TEST(OlcSweepOptions, ReplotInputsAreCheckedAsFilesThenAsCsv) {
  const auto dir = scratch();
  expect_refused(run_sweep("thm:bcvbiastight --replot " + dir.string()), 1, "is a directory");
  expect_refused(run_sweep("thm:bcvbiastight --replot " + (dir / "absent.csv").string()), 1, "cannot read");
  std::ofstream(dir / "bad.csv") << "a,b\n\"unterminated\n";
  expect_refused(run_sweep("thm:bcvbiastight --replot " + (dir / "bad.csv").string()), 2, "CSV: ");
}

TEST(OlcSweepOptions, CommandLineErrorsAreOneLine) {
  expect_refused(run_sweep("--no-such-option"), 2, "--no-such-option");
  // A newline in a value is escaped in the message.
  expect_refused(run_sweep("thm:bcvbiastight --grid \"$(printf 'h=x\\ny')\""), 2, "'x\\ny' is not a number");
}

}  // namespace test_olc_sweep_options
