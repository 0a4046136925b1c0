// olc_check --algorithms end to end: the JSON table on the bundled examples
// (values derived by hand in tests/solvers/test_algorithms.cpp and
// docs/algorithms.md), and the options' errors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_tool.hpp"

namespace test_olc_check_algorithms {
namespace {

using olc::test_support::Run;
using olc::test_support::slurp;

Run run_olc_check(const std::string& args) {
  return olc::test_support::run_tool(OLC_CHECK_BINARY, args, "olc_check_algorithms");
}

std::string example(const std::string& name) { return std::string(OLC_SOURCE_DIR) + "/examples/" + name; }

const nlohmann::json& algorithm(const nlohmann::json& report, const std::string& name) {
  for (const auto& a : report["algorithms"])
    if (a["name"] == name) return a;
  throw std::runtime_error("no algorithm " + name);
}

}  // namespace

TEST(OlcCheckAlgorithms, JsonTableOnTheExample) {
  auto run = run_olc_check("--algorithms --json " + example("algorithms_dqc_wins.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["format"], "olc-algorithms/1");
  EXPECT_EQ(report["algorithms"].size(), 6u);
  const auto& x_qc = algorithm(report, "QC")["states"]["X"];
  EXPECT_EQ(x_qc["nominal"], "18/25");
  EXPECT_EQ(x_qc["true"], "9/20");
  EXPECT_EQ(x_qc["gap"], "9/20");
  EXPECT_EQ(x_qc["policy"][0]["chunk"], (nlohmann::json{"u", "g"}));
  const auto& x_dqc = algorithm(report, "DQC")["states"]["X"];
  EXPECT_EQ(x_dqc["true"], "9/10");
  EXPECT_EQ(x_dqc["gap"], "0");
  EXPECT_EQ(algorithm(report, "NS")["states"]["X"]["true"], "27/40");
}

TEST(OlcCheckAlgorithms, FiniteNListsTheLaw) {
  auto run = run_olc_check("--algorithms --json --kappa-d 9/10 --kappa-b 0.7 --best-of 2 " +
                           example("algorithms_dqc_wins.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto x = algorithm(nlohmann::json::parse(run.out), "DQC")["states"]["X"];
  EXPECT_EQ(x["nominal"], "387/560");
  EXPECT_EQ(x["true"], "3861/5120");
  EXPECT_EQ(x["policy"][0]["probability"], "3/4");
}

TEST(OlcCheckAlgorithms, AnAlgorithmThatDoesNotExistIsListed) {
  auto run = run_olc_check("--algorithms --json --h-a 2 --n-step 1 " + example("algorithms_dqc_wins.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto report = nlohmann::json::parse(run.out);
  const auto& qc_ns = algorithm(report, "QC-NS");
  EXPECT_NE(qc_ns["not_evaluated"].get<std::string>().find("n >= h_a"), std::string::npos);
}

TEST(OlcCheckAlgorithms, BadOptionsExitTwoPrintingNothing) {
  for (const char* options : {"--algorithms --h-a 3", "--algorithms --kappa-d 0", "--algorithms --kappa-b 3/2",
                              "--algorithms --best-of 0", "--kappa-d 1/2"}) {
    auto run = run_olc_check(std::string(options) + " " + example("algorithms_dqc_wins.json"));
    EXPECT_EQ(run.exit_code, 2) << options;
    EXPECT_EQ(run.out, "") << options;
    EXPECT_NE(run.err, "") << options;
  }
}

TEST(OlcCheckAlgorithms, ReadableTableAndFloatingModes) {
  auto run = run_olc_check("--algorithms " + example("algorithms_dqc_loses.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("DQC-naive"), std::string::npos);
  EXPECT_NE(run.out.find("QC-NS"), std::string::npos);
  auto floating = run_olc_check("--algorithms --json --scalar double " + example("algorithms_dqc_loses.json"));
  ASSERT_EQ(floating.exit_code, 0) << floating.err;
  auto x = algorithm(nlohmann::json::parse(floating.out), "QC")["states"]["X"];
  EXPECT_NEAR(x["true"].get<double>(), 0.9, 1e-12);
}

// The readings where the paper is silent, on the instances derived by hand
// in tests/solvers/test_algorithms.cpp: each option selects its reading and
// the JSON names the other's values where they differ.
TEST(OlcCheckAlgorithms, ReadingsAndTheOtherReading) {
  const std::string dir = std::string(OLC_SOURCE_DIR) + "/tests/solvers/instances/";
  for (const std::string reading : {"lower", "upper"}) {
    auto run =
        run_olc_check("--algorithms --json --kappa-b 1/2 --quantile-tie " + reading + " " + dir + "quantile_tie.json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["parameters"]["quantile_tie"], reading);
    const auto& qc = algorithm(report, "QC");
    const bool lower = reading == "lower";
    EXPECT_EQ(qc["states"]["X"]["nominal"], lower ? "0" : "1/2");
    EXPECT_EQ(qc["states"]["X"]["true"], lower ? "1/4" : "1/2");
    ASSERT_EQ(qc["other_readings"].size(), 1u);
    EXPECT_EQ(qc["other_readings"][0]["option"], lower ? "--quantile-tie upper" : "--quantile-tie lower");
    EXPECT_EQ(qc["other_readings"][0]["states"]["X"]["nominal"], lower ? "1/2" : "0");
    EXPECT_EQ(qc["other_readings"][0]["states"]["X"]["true"], lower ? "1/2" : "1/4");
  }
  for (const std::string reading : {"chunk", "action"}) {
    auto run = run_olc_check("--algorithms --json --uncovered " + reading + " " + dir + "uncovered_completion.json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["parameters"]["uncovered"], reading);
    const auto& qc = algorithm(report, "QC");
    const bool chunk = reading == "chunk";
    EXPECT_EQ(qc["states"]["X"]["true"]["lo"], "1/4");
    EXPECT_EQ(qc["states"]["X"]["true"]["hi"], chunk ? "5/16" : "4/15");
    ASSERT_EQ(qc["other_readings"].size(), 1u);
    EXPECT_EQ(qc["other_readings"][0]["option"], chunk ? "--uncovered action" : "--uncovered chunk");
    EXPECT_EQ(qc["other_readings"][0]["states"]["X"]["true"]["hi"], chunk ? "4/15" : "5/16");
    EXPECT_TRUE(algorithm(report, "DQC")["other_readings"].empty());  // h_a = 1: one action either way
  }
  // The bundled examples need neither: nothing to report.
  auto run = run_olc_check("--algorithms --json " + example("algorithms_dqc_wins.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const auto& a : nlohmann::json::parse(run.out)["algorithms"])
    if (a.contains("other_readings")) EXPECT_TRUE(a["other_readings"].empty()) << a["name"];
  for (const char* bad : {"--algorithms --quantile-tie middle", "--uncovered half", "--quantile-tie upper"}) {
    auto bad_run = run_olc_check(std::string(bad) + " " + example("algorithms_dqc_wins.json"));
    EXPECT_EQ(bad_run.exit_code, 2) << bad;
    EXPECT_EQ(bad_run.out, "") << bad;
    EXPECT_EQ(std::count(bad_run.err.begin(), bad_run.err.end(), '\n'), 1) << bad_run.err;
  }
}

}  // namespace test_olc_check_algorithms
