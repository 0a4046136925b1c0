// olc_sweep --instance FILE --vary ...: the algorithms over a grid of the
// user's instance (reports/algorithm_sweep.hpp), end to end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/sweep.hpp"
#include "support/run_tool.hpp"

namespace test_olc_sweep_algorithms {
namespace {

using olc::test_support::Run;
using olc::test_support::slurp;

std::filesystem::path scratch() { return olc::test_support::scratch("olc_sweep_algorithms"); }

Run run_olc_sweep(const std::string& args) {
  auto dir = scratch();
  std::string command =
      std::string(OLC_SWEEP_BINARY) + " " + args + " > " + (dir / "out").string() + " 2> " + (dir / "err").string();
  int status = std::system(command.c_str());
  return {WEXITSTATUS(status), slurp(dir / "out"), slurp(dir / "err")};
}

const std::string wins = std::string(OLC_SOURCE_DIR) + "/examples/algorithms_dqc_wins.json";

}  // namespace

// h = 1: every algorithm is one-step Q-learning (QC's chunk is one action),
// so QC's true value is OS's, 9/10 at X, expected 1/4 (9/10 + 1 + 1 + 3/4)
// = 73/80 under P_D(s_t) (uniform on X, Y, Z, W). h = 2: the values of
// docs/algorithms.md, QC 9/20 at X: 1/4 (9/20 + 1 + 1 + 3/4) = 16/20 = 4/5.
TEST(OlcSweepAlgorithms, ValuesPerPointOnTheExample) {
  auto run = run_olc_sweep("--instance " + wins + " --vary h=1:2 h_a=1,2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto table = olc::reports::parse_csv(run.out);
  ASSERT_EQ(table.rows.size(), 3u);  // (h, h_a) = (1, 1), (2, 1), (2, 2); (1, 2) skipped
  auto cell = [&](std::size_t row, const std::string& column) {
    return table.rows[row][static_cast<std::size_t>(table.column(column))];
  };
  EXPECT_EQ(cell(0, "h"), "1");
  EXPECT_EQ(cell(0, "QC_true_lo"), "73/80");
  EXPECT_EQ(cell(0, "OS_true_lo"), "73/80");
  EXPECT_EQ(cell(1, "h"), "2");
  EXPECT_EQ(cell(1, "QC_true_lo"), "4/5");
  EXPECT_EQ(cell(1, "DQC_true_lo"), "73/80");
  EXPECT_EQ(cell(1, "strong_eps"), "3/10");
  EXPECT_EQ(cell(1, "theta_L"), "9/10");
  EXPECT_EQ(cell(2, "h_a"), "2");
  EXPECT_EQ(cell(2, "DQC_true_lo"), "4/5");  // h_a = h: DQC is QC
}

TEST(OlcSweepAlgorithms, PlotBesideTheCsv) {
  const auto csv = (scratch() / "algorithms.csv").string();
  auto run = run_olc_sweep("--instance " + wins + " --vary h=1:3 -o " + csv + " --plot");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string base = csv.substr(0, csv.size() - 4);
  EXPECT_TRUE(std::filesystem::exists(base + ".svg"));
  EXPECT_NE(slurp(base + ".gp").find("DQC-naive"), std::string::npos);
}

TEST(OlcSweepAlgorithms, BadVaryExitsTwo) {
  for (const char* vary : {"h=0:2", "kappa_d=0", "N=0", "gamma=1/2", "h=2:1", "kappa_b=1:2"}) {
    auto run = run_olc_sweep("--instance " + wins + " --vary " + vary);
    EXPECT_EQ(run.exit_code, 2) << vary << ": " << run.err;
    EXPECT_EQ(run.out, "") << vary;
  }
  EXPECT_EQ(run_olc_sweep("--vary h=1:2").exit_code, 2);  // --vary without --instance
}

// tests/solvers/instances/quantile_tie.json at kappa_b = 1/2 (derived in
// tests/solvers/test_algorithms.cpp): QC's nominal V(X) = V(Y) = 0 with the
// lower end, 1/2 and 1 with the upper, expected under P_D(s_t) (1/2 each):
// 0 and 3/4; true values 1/4, 1 or 1/2, 1: expected 5/8 or 3/4. At kappa_b =
// 3/5 there is no tie and no note.
TEST(OlcSweepAlgorithms, TheOtherQuantileEndIsInTheNote) {
  const std::string tie = std::string(OLC_SOURCE_DIR) + "/tests/solvers/instances/quantile_tie.json";
  for (const std::string reading : {"lower", "upper"}) {
    auto run = run_olc_sweep("--instance " + tie + " --vary kappa_b=1/2,3/5 --quantile-tie " + reading);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    auto table = olc::reports::parse_csv(run.out);
    ASSERT_EQ(table.rows.size(), 2u);
    auto cell = [&](std::size_t row, const std::string& column) {
      return table.rows[row][static_cast<std::size_t>(table.column(column))];
    };
    const bool lower = reading == "lower";
    EXPECT_EQ(cell(0, "QC_nominal"), lower ? "0" : "3/4");
    EXPECT_EQ(cell(0, "QC_true_lo"), lower ? "5/8" : "3/4");
    const std::string other = lower ? "QC with --quantile-tie upper: nominal 3/4, true 3/4"
                                    : "QC with --quantile-tie lower: nominal 0, true 5/8";
    EXPECT_NE(cell(0, "note").find(other), std::string::npos) << cell(0, "note");
    EXPECT_EQ(cell(1, "note").find("--quantile-tie"), std::string::npos) << cell(1, "note");
  }
  for (const char* bad : {"--quantile-tie middle", "--uncovered half", "--quantile-tie upper --random 3"}) {
    auto run = run_olc_sweep(std::string("--instance ") + tie + " " + bad);
    EXPECT_EQ(run.exit_code, 2) << bad;
  }
  auto no_instance = run_olc_sweep("--uncovered action");
  EXPECT_EQ(no_instance.exit_code, 2);
  EXPECT_NE(no_instance.err.find("--uncovered need --instance"), std::string::npos) << no_instance.err;
}

}  // namespace test_olc_sweep_algorithms
