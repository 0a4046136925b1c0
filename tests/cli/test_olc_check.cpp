// olc_check end to end: exit codes, messages, and the JSON report.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "constructions/thm_lottery.hpp"
#include "mdp/json_io.hpp"
#include "properties/bounds.hpp"
#include "support/instances.hpp"
#include "support/run_tool.hpp"

namespace test_olc_check {
namespace {

using olc::test_support::Run;
using olc::test_support::slurp;

Run run_olc_check(const std::string& args) {
  return olc::test_support::run_tool(OLC_CHECK_BINARY, args, "olc_check_test");
}

Run run_on_text(const std::string& text, const std::string& options = "") {
  auto file = std::filesystem::temp_directory_path() / ("olc_check_input_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << text;
  return run_olc_check(options + " " + file.string());
}

// A bad input: exit 2, nothing on stdout, the path and the problem on stderr.
void expect_rejected(const std::string& text, const std::string& path, const std::string& problem) {
  auto run = run_on_text(text);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_EQ(run.out, "") << "printed something despite the error";
  EXPECT_NE(run.err.find(path + ": "), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(problem), std::string::npos) << run.err;
}

std::string fork_with_policy(const std::string& policy) {
  return olc::test::fork_mdp(R"({"components": [{"weight": 1, "start": {"A": 1}, "policy": )" + policy + "}]}");
}

std::string one_state(const std::string& gamma, const std::string& h, const std::string& reward) {
  return R"({"gamma": )" + gamma + R"(, "h": )" + h + R"(, "states": ["s"], "actions": ["a"],
      "transitions": {"s": {"a": {"s": 1}}}, "rewards": {"s": {"a": )" +
         reward + R"(}},
      "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": {"s": {"a": 1}}}]}})";
}

// olc-report/2 (docs/report-format.md): a point's exact text, and an
// interval's ends, which must agree for a value with no free choice.
std::string value_of(const nlohmann::json& point) { return point.at("value").get<std::string>(); }
std::string point_of(const nlohmann::json& interval) {
  EXPECT_EQ(interval.at("lo"), interval.at("hi")) << interval;
  return value_of(interval.at("lo"));
}

}  // namespace

TEST(OlcCheckJson, ForkReportsExactEps) {
  auto run = run_on_text(olc::test::fork_mdp(olc::test::fork_components), "--json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["format"], "olc-report/2");
  EXPECT_EQ(value_of(report["weak_eps"]), "1/2");
  EXPECT_EQ(report["weak_eps"]["decimal"], 0.5);
  EXPECT_EQ(value_of(report["strong_eps"]), "1/2");
  EXPECT_EQ(value_of(report["per_state"]["A"]["weak_eps"]), "1/2");
  EXPECT_EQ(value_of(report["per_state"]["A"]["strong_eps"]), "1/2");
}

// The same shape in every scalar: a double's value is its 17-digit text.
TEST(OlcCheckJson, DoubleModeKeepsTheShape) {
  auto run = run_on_text(olc::test::fork_mdp(olc::test::fork_components), "--json --scalar double");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(value_of(report["weak_eps"]), "0.5");
  EXPECT_DOUBLE_EQ(report["weak_eps"]["decimal"].get<double>(), 0.5);
  EXPECT_TRUE(report["digits"].is_null());
  auto mpfr = run_on_text(olc::test::fork_mdp(olc::test::fork_components), "--json --scalar mpfr");
  ASSERT_EQ(mpfr.exit_code, 0) << mpfr.err;
  auto mpfr_report = nlohmann::json::parse(mpfr.out);
  EXPECT_EQ(mpfr_report["digits"], 50);
  EXPECT_DOUBLE_EQ(mpfr_report["weak_eps"]["decimal"].get<double>(), 0.5);
}

TEST(OlcCheckText, ReadableReportNamesTheWitness) {
  auto run = run_on_text(olc::test::fork_mdp(olc::test::fork_components));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("weak   eps_h = 0.5   attained at s_t = A, h' = 1"), std::string::npos) << run.out;
}

// The verdict line comes first; values are decimals of --exact-digits
// digits with a short p/q beside them. V*(A) = 225/76 on the fork
// (segments example, by hand) = 2.96052631...
TEST(OlcCheckText, VerdictFirstAndDecimals) {
  const auto fork = olc::test::fork_mdp(olc::test::fork_components);
  auto run = run_on_text(fork);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto first_line = run.out.substr(0, run.out.find('\n'));
  const auto summary = nlohmann::json::parse(run_on_text(fork, "--json").out)["summary"];
  EXPECT_EQ(first_line.substr(first_line.find(": ") + 2), summary["line"]) << first_line;
  EXPECT_NE(first_line.find(std::to_string(summary["counts"]["holds"].get<int>()) + " hold"), std::string::npos);
  EXPECT_NE(run.out.find("V* = 2.9605263 (225/76)"), std::string::npos) << run.out;
  auto three = run_on_text(fork, "--exact-digits 3");
  EXPECT_NE(three.out.find("V* = 2.96 (225/76)"), std::string::npos) << three.out;
  // A long p/q is left out and its rounded decimal marked ~, unless --full.
  const std::string gamma = "\"0.123456789123456789\"";
  auto long_fraction = run_on_text(one_state(gamma, "1", "0"));
  ASSERT_EQ(long_fraction.exit_code, 0) << long_fraction.err;
  EXPECT_NE(long_fraction.out.find("gamma = ~0.12345679\n"), std::string::npos) << long_fraction.out;
  auto full = run_on_text(one_state(gamma, "1", "0"), "--full");
  EXPECT_NE(full.out.find("gamma = 0.12345679 (123456789123456789/1000000000000000000)\n"), std::string::npos)
      << full.out;
}

// Ties of pi+_ac: from t (absorbing, reward 0) all 2^6 chunks of the uniform
// data tie; from s the 2^5 that start with a (reward 1/2, then t).
TEST(OlcCheckText, TiesAreCountedUnlessAsked) {
  const std::string text = R"({"gamma": "1/2", "h": 6, "states": ["s", "t"], "actions": ["a", "b"],
    "transitions": {"s": {"a": {"t": 1}, "b": {"t": 1}}, "t": {"a": {"t": 1}, "b": {"t": 1}}},
    "rewards": {"s": {"a": "1/2"}},
    "data": {"components": [{"weight": 1, "start": {"s": "1/2", "t": "1/2"},
             "policy": {"s": {"a": "1/2", "b": "1/2"}, "t": {"a": "1/2", "b": "1/2"}}}]}})";
  auto line_of = [](const std::string& out, const std::string& state) {
    const auto at = out.find("  " + state + ":\n");
    const auto pi = out.find("pi+_ac = ", at);
    return out.substr(pi, out.find('\n', pi) - pi);
  };
  auto count = [](const std::string& line, const std::string& what) {
    std::size_t n = 0;
    for (auto at = line.find(what); at != std::string::npos; at = line.find(what, at + 1)) ++n;
    return n;
  };
  auto run = run_on_text(text);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(line_of(run.out, "t").find("64 tied chunks, e.g. "), std::string::npos) << run.out;
  EXPECT_NE(line_of(run.out, "s").find("32 tied chunks, e.g. (a, "), std::string::npos) << run.out;
  EXPECT_EQ(count(line_of(run.out, "t"), " | "), 2u) << line_of(run.out, "t");  // three shown
  auto all = run_on_text(text, "--all-ties");
  EXPECT_EQ(count(line_of(all.out, "t"), " | "), 63u) << line_of(all.out, "t");
  EXPECT_EQ(count(line_of(all.out, "s"), "(b"), 0u) << line_of(all.out, "s");
  // The JSON lists every tie whatever the options.
  auto json = run_on_text(text, "--json");
  EXPECT_EQ(nlohmann::json::parse(json.out)["per_state"]["t"]["pi_plus_ac"].size(), 64u);
}

TEST(OlcCheckText, StatesSelectsAndChecksNames) {
  const auto fork = olc::test::fork_mdp(olc::test::fork_components);
  auto run = run_on_text(fork, "--states C,B");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out.find("  A:\n"), std::string::npos) << run.out;
  const auto c = run.out.find("  C:\n"), b = run.out.find("  B:\n");
  ASSERT_NE(c, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_LT(c, b);  // in the order asked
  EXPECT_NE(run.out.find("(--states: 2 of 3)"), std::string::npos);
  auto unknown = run_on_text(fork, "--states B,Q");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.out, "");
  EXPECT_NE(unknown.err.find("--states: unknown state 'Q'"), std::string::npos) << unknown.err;
}

// A state no state of the data reaches (Z, reward 1/2 forever): not
// analysed by default, every key of its per_state entry null; --all-states
// analyses it, V*(Z) = (1/2) / (1 - 9/10) = 5, and changes nothing at A.
TEST(OlcCheckJson, UnreachedStatesAreNullUnlessAllStates) {
  const std::string instance = R"({"format": "olc-mdp/1", "gamma": "9/10", "h": 2,
      "states": ["A", "B", "C", "Z"], "actions": ["u", "v"],
      "transitions": {"A": {"u": {"B": "1/2", "C": "1/2"}, "v": {"B": "1/2", "C": "1/2"}},
                      "B": {"u": {"A": 1}, "v": {"A": 1}}, "C": {"u": {"A": 1}, "v": {"A": 1}},
                      "Z": {"u": {"Z": 1}}},
      "rewards": {"B": {"u": 1}, "C": {"u": "0.25"}, "Z": {"u": "1/2"}},
      "data": {"segments": [{"states": ["A", "B", "A"], "actions": ["u", "u"], "weight": 1},
                            {"states": ["A", "C", "A"], "actions": ["v", "v"], "weight": 1}]}})";
  auto reached = run_on_text(instance, "--json");
  ASSERT_EQ(reached.exit_code, 0) << reached.err;
  auto report = nlohmann::json::parse(reached.out);
  EXPECT_EQ(report["all_states"], false);
  EXPECT_EQ(report["num_states"], 4);
  const auto& z = report["per_state"]["Z"];
  EXPECT_EQ(z["reached"], false);
  EXPECT_EQ(report["per_state"]["A"]["reached"], true);
  ASSERT_EQ(z.size(), report["per_state"]["A"].size());
  for (const auto& [key, value] : report["per_state"]["A"].items()) {
    ASSERT_TRUE(z.contains(key)) << key;
    EXPECT_EQ(z[key].is_null(), key != "reached") << key;
  }
  auto every = run_on_text(instance, "--json --all-states");
  ASSERT_EQ(every.exit_code, 0) << every.err;
  auto all = nlohmann::json::parse(every.out);
  EXPECT_EQ(all["all_states"], true);
  EXPECT_EQ(all["per_state"]["Z"]["reached"], true);
  EXPECT_EQ(value_of(all["per_state"]["Z"]["V_star"]), "5");
  for (const char* state : {"A", "B", "C"}) EXPECT_EQ(all["per_state"][state], report["per_state"][state]) << state;
  EXPECT_EQ(all["theorems"], report["theorems"]);
  auto text = run_on_text(instance);
  EXPECT_NE(text.out.find("1 state(s) not reachable from the data"), std::string::npos) << text.out;
  auto named = run_on_text(instance, "--states Z,A");
  EXPECT_NE(named.out.find("Z: not reachable from the data, not analysed"), std::string::npos) << named.out;
  EXPECT_NE(named.out.find("  A:\n"), std::string::npos) << named.out;
}

TEST(OlcCheckHelp, DocumentsEveryOption) {
  auto run = run_olc_check("--help");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* option : {"--scalar",
                             "--digits",
                             "--max-chunks",
                             "--no-chunks",
                             "--json",
                             "--no-exact-recheck",
                             "--exact-digits",
                             "--full",
                             "--all-ties",
                             "--all-states",
                             "--states",
                             "--progress",
                             "--quiet",
                             "--timeout",
                             "--from",
                             "--gamma",
                             "--behaviour",
                             "--episodes",
                             "--init",
                             "--rewards",
                             "--snap",
                             "--max-input-bytes",
                             "--max-depth",
                             "--max-number-digits",
                             "--max-exponent",
                             "--max-h",
                             "--max-n",
                             "--max-states",
                             "--max-actions",
                             "--max-state-actions",
                             "--max-transitions",
                             "--max-data-entries"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

TEST(OlcCheckErrors, BadCommandLine) {
  EXPECT_EQ(run_olc_check("--scalar quad x.json").exit_code, 2);
  EXPECT_EQ(run_olc_check("").exit_code, 2);
  auto missing = run_olc_check("/nonexistent/file.json");
  EXPECT_EQ(missing.exit_code, 1);  // I/O, not bad input
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos);
  auto directory = run_olc_check(std::string(OLC_SOURCE_DIR) + "/examples");
  EXPECT_EQ(directory.exit_code, 1);
  EXPECT_NE(directory.err.find("is a directory"), std::string::npos) << directory.err;
  for (const char* bad : {"--max-chunks -1", "--max-chunks 18446744073709551616", "--max-chunks 0", "--max-memory abc",
                          "--max-memory -1", "--scalar quad", "--no-such-option"}) {
    auto run = run_olc_check(std::string(bad) + " x.json");
    EXPECT_EQ(run.exit_code, 2) << bad;
    // One line naming the tool, the option's problem and where to look.
    EXPECT_EQ(run.err.rfind("olc_check: ", 0), 0u) << bad << ": " << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << bad << ": not one line: " << run.err;
    EXPECT_NE(run.err.find("(see --help)"), std::string::npos) << bad << ": " << run.err;
  }
}

// Standard input as "-", limits as flags, and a report that cannot be written.
TEST(OlcCheckErrors, StandardInputLimitsAndWriteFailures) {
  auto file = std::filesystem::temp_directory_path() / ("olc_check_stdin_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << olc::test::fork_mdp(olc::test::fork_components);
  auto dir = std::filesystem::temp_directory_path();
  auto err = dir / ("olc_check_stdin_err_" + std::to_string(::getpid()));
  auto out = dir / ("olc_check_stdin_out_" + std::to_string(::getpid()));
  auto shell = [&](const std::string& args) {
    std::string command = std::string(OLC_CHECK_BINARY) + " " + args + " < " + file.string() + " > " + out.string() +
                          " 2> " + err.string();
    return WEXITSTATUS(std::system(command.c_str()));
  };
  ASSERT_EQ(shell("--json -"), 0) << slurp(err);
  EXPECT_EQ(value_of(nlohmann::json::parse(slurp(out))["weak_eps"]), "1/2");
  EXPECT_EQ(shell("--max-input-bytes 100 -"), 2);
  EXPECT_NE(slurp(err).find("--max-input-bytes"), std::string::npos) << slurp(err);
  EXPECT_EQ(shell("--max-h 1 -"), 2);  // the fork has h = 2
  std::string command = std::string(OLC_CHECK_BINARY) + " " + file.string() + " > /dev/full 2> " + err.string();
  EXPECT_EQ(WEXITSTATUS(std::system(command.c_str())), 1);
  EXPECT_NE(slurp(err).find("cannot write"), std::string::npos) << slurp(err);
}

TEST(OlcCheckErrors, MalformedJson) { expect_rejected("{\"gamma\": 0.5,,}", "$", "malformed JSON at line 1"); }

TEST(OlcCheckErrors, UnknownStateName) {
  expect_rejected(fork_with_policy(R"({"Q": {"u": 1}})"), "data.components[0].policy.Q", "unknown state 'Q'");
}

TEST(OlcCheckErrors, UnknownActionName) {
  expect_rejected(fork_with_policy(R"({"A": {"w": 1}})"), "data.components[0].policy.A.w", "unknown action 'w'");
}

TEST(OlcCheckErrors, NegativeProbability) {
  expect_rejected(fork_with_policy(R"({"A": {"u": -1, "v": 2}})"), "data.components[0].policy.A.u", "is negative");
}

TEST(OlcCheckErrors, ProbabilitiesNotSummingToOne) {
  expect_rejected(fork_with_policy(R"({"A": {"u": "1/2", "v": "1/3"}, "B": {"u": 1}, "C": {"u": 1}})"),
                  "data.components[0].policy.A", "sum to 5/6");
}

TEST(OlcCheckErrors, DoubleModeToleranceIsStated) {
  std::string text = fork_with_policy(R"({"A": {"u": 0.5, "v": 0.49}, "B": {"u": 1}, "C": {"u": 1}})");
  auto run = run_on_text(text, "--scalar double");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("tolerance 1e-09"), std::string::npos) << run.err;
}

TEST(OlcCheckErrors, RewardNotFinite) {
  expect_rejected(one_state("0.5", "1", "\"nan\""), "rewards.s.a", "not a finite number");
}

TEST(OlcCheckErrors, GammaOutsideRange) {
  expect_rejected(one_state("1", "1", "0"), "gamma", "gamma must be in [0, 1)");
}

TEST(OlcCheckErrors, ChunkLengthBelowOne) { expect_rejected(one_state("0.5", "0", "0"), "h", "at least 1"); }

TEST(OlcCheckErrors, PolicySilentAtAReachedState) {
  expect_rejected(fork_with_policy(R"({"A": {"u": 1}, "B": {"u": 1}})"), "data.components[0].policy.C",
                  "no action distribution at state 'C'");
}

TEST(OlcCheckErrors, PolicyUsingAnUnavailableAction) {
  std::string text = R"({"gamma": 0.5, "h": 1, "states": ["s", "t"], "actions": ["a", "b"],
    "transitions": {"s": {"a": {"t": 1}}, "t": {"a": {"s": 1}, "b": {"t": 1}}},
    "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": {"s": {"b": 1}}}]}})";
  expect_rejected(text, "data.components[0].policy.s.b", "unavailable at state 's'");
}

TEST(OlcCheckErrors, SegmentStepImpossibleUnderT) {
  expect_rejected(olc::test::fork_mdp(R"({"segments": [{"states": ["A", "A", "A"], "actions": ["u", "u"]}]})"),
                  "data.segments[0].actions[0]", "probability 0 under T");
}

TEST(OlcCheckErrors, EpisodeShorterThanH) {
  expect_rejected(olc::test::fork_mdp(R"({"episodes": [{"states": ["A", "B"], "actions": ["u"]}]})"),
                  "data.episodes[0].actions", "at least 2 are needed");
}

TEST(OlcCheckErrors, SupportNotClosed) {
  // Segments from A end in A; the one from B ends in C, never a start state.
  expect_rejected(olc::test::fork_mdp(R"({"segments": [{"states": ["A", "B", "A"], "actions": ["u", "u"]},
                                                      {"states": ["B", "A", "C"], "actions": ["u", "u"]}]})"),
                  "data", "'C' (reached from 'B')");
}

// Not an input error but an undefined quantity: P°_D does not exist, so the
// OLC constants and V_ac (and every result needing them) are not evaluated,
// and the rest is computed.
TEST(OlcCheckNotEvaluated, OpenLoopExecutionHitsAnUnavailableAction) {
  // The data plays b only at t, but executed blind from s it may play b at u.
  std::string text = R"({"gamma": 0.5, "h": 2, "states": ["s", "t", "u"], "actions": ["a", "b"],
    "transitions": {"s": {"a": {"t": 0.5, "u": 0.5}}, "t": {"a": {"s": 1}, "b": {"s": 1}}, "u": {"a": {"s": 1}}},
    "data": {"components": [{"weight": 1, "start": {"s": 1},
             "policy": {"s": {"a": 1}, "t": {"b": 1}, "u": {"a": 1}}}]}})";
  auto run = run_on_text(text, "--json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto report = nlohmann::json::parse(run.out);
  ASSERT_TRUE(report["not_evaluated"].contains("olc"));
  EXPECT_NE(report["not_evaluated"]["olc"].get<std::string>().find("action 'b' is unavailable"), std::string::npos);
  EXPECT_TRUE(report["weak_eps"].is_null());
  EXPECT_EQ(report["theorems"]["thm:bcvbias"]["verdict"], "not_evaluated");
  EXPECT_EQ(value_of(report["per_state"]["s"]["V_star"]), "0");  // what does exist is computed
  EXPECT_FALSE(report["per_state"]["s"]["Vhat_ac"].is_null());
  // Qhat+_ac needs P_D alone: Vhat+_ac and V-bullet exist. Both chunks tie
  // (no reward), and (a, b) cannot be executed blind, so V+_ac does not.
  EXPECT_FALSE(report["not_evaluated"].contains("Vhat+_ac")) << report["not_evaluated"];
  EXPECT_FALSE(report["not_evaluated"].contains("V-bullet")) << report["not_evaluated"];
  EXPECT_TRUE(report["not_evaluated"].contains("V+_ac")) << report["not_evaluated"];
}

TEST(OlcCheckErrors, ChunkLimitNamesTheOption) {
  auto run = run_on_text(olc::test::fork_mdp(olc::test::fork_components), "--max-chunks 2");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find("--max-chunks 4"), std::string::npos) << run.err;
}

// Every bundled example: exit 0 and exact OLC values ("p/q" text) in JSON.
TEST(OlcCheckExamples, EveryBundledExamplePrintsExactValues) {
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(OLC_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".json") continue;
    ++seen;
    auto run = run_olc_check("--json " + entry.path().string());
    ASSERT_EQ(run.exit_code, 0) << entry.path() << "\n" << run.err;
    auto report = nlohmann::json::parse(run.out);
    for (const char* key : {"weak_eps", "strong_eps"}) {
      ASSERT_TRUE(report[key]["value"].is_string()) << entry.path() << " " << key;
      EXPECT_TRUE(olc::parse_rational(value_of(report[key]))) << entry.path() << " " << key;
    }
    EXPECT_TRUE(report.contains("theorems")) << entry.path();
  }
  EXPECT_GE(seen, 3);
}

TEST(OlcCheckExamples, SegmentsExampleMatchesTheHandComputedFork) {
  auto run = run_olc_check("--json " + std::string(OLC_SOURCE_DIR) + "/examples/segments.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(value_of(report["weak_eps"]), "1/2");
  EXPECT_EQ(value_of(report["per_state"]["A"]["V_star"]), "225/76");
  EXPECT_EQ(value_of(report["per_state"]["A"]["Vhat_ac"]), "45/19");
  EXPECT_EQ(point_of(report["per_state"]["A"]["V_ac"]), "225/152");
  EXPECT_EQ(value_of(report["per_state"]["A"]["V_bullet"]["lo"]), "0");  // B and C are uncovered
  EXPECT_EQ(report["uncovered_states"]["V_bullet"], (nlohmann::json{"B", "C"}));
}

// The data's properties in JSON, hand-computed on the fork (gamma = 9/10):
// T(.|A, a) is {B: 1/2, C: 1/2}, so T is 1/2-deterministic; for either first
// action Q*(A, a) - E_D[R_{t:t+2} + gamma^2 V*(s_{t+2}) | A, a]
// = (225/76)(19/100) - 9/20 = 9/80.
TEST(OlcCheckJson, DataPropertiesOfTheFork) {
  auto run = run_on_text(olc::test::fork_mdp(olc::test::fork_components), "--json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(value_of(report["eps_deterministic"]), "1/2");
  EXPECT_EQ(value_of(report["delta_n"]), "9/80");
  EXPECT_EQ(value_of(report["delta_tilde_n"]), "9/80");
  for (const char* key : {"theta_L", "theta_G", "shortcut_theta"}) EXPECT_FALSE(report[key].is_null()) << key;
  EXPECT_TRUE(report["alpha_mix"].is_null());  // no component is flagged optimal or open_loop
  for (const char* label : {"thm:bcvbias", "corollary:vb", "thm:suboptact", "thm:suboptdqc", "thm:compare",
                            "thm:optvar", "thm:ddyn-con", "thm:ssf-bound"}) {
    ASSERT_TRUE(report["theorems"].contains(label)) << label;
    EXPECT_EQ(report["theorems"][label]["label"], label);
    for (const char* field : {"hypotheses_hold", "checks", "holds"})
      EXPECT_TRUE(report["theorems"][label].contains(field)) << label << " " << field;
  }
}

// The floating modes on an exact tie: deterministic T, so D* (the default,
// an optimal policy) is weakly 0-OLC and corollary:vb's bound is 0, and
// V* - V~_ac is exactly 0. A bare floating comparison calls the rounding
// residue (1e-16 in double, 1e-50 in MPFR) a violation; the verdict must be
// holds or undecided, and the exact re-check decides it (holds).
TEST(OlcCheckVerdicts, FloatingModesNeverExitThreeOnAnExactTie) {
  for (const char* gamma : {"7/10", "5/7"}) {
    const std::string text = std::string(R"({"gamma": ")") + gamma + R"(", "h": 2, "states": ["A", "B", "C"],
      "actions": ["l", "r"],
      "transitions": {"A": {"l": {"B": 1}, "r": {"C": 1}}, "B": {"l": {"C": 1}, "r": {"A": 1}},
                      "C": {"l": {"A": 1}, "r": {"B": 1}}},
      "rewards": {"A": {"l": "1/3", "r": "1/7"}, "B": {"l": "2/3", "r": "1/9"}, "C": {"l": "1/5", "r": "3/7"}},
      "data": {"components": [{"weight": 1, "start": {"A": "1/3", "B": "1/3", "C": "1/3"},
               "policy": {"A": {"l": 1}, "B": {"l": 1}, "C": {"l": 1}}}]}})";
    auto exact = run_on_text(text, "--json");
    ASSERT_EQ(exact.exit_code, 0) << exact.err;
    auto exact_row = nlohmann::json::parse(exact.out)["theorems"]["corollary:vb"];
    ASSERT_EQ(value_of(exact_row["checks"][0]["bound"]), "0");
    ASSERT_EQ(point_of(exact_row["checks"][0]["actual"]), "0");
    ASSERT_EQ(exact_row["verdict"], "holds");
    for (const char* scalar : {"mpfr", "double"}) {
      auto plain = run_on_text(text, std::string("--json --no-exact-recheck --scalar ") + scalar);
      ASSERT_EQ(plain.exit_code, 0) << gamma << " " << scalar << "\n" << plain.err;
      const auto verdict = nlohmann::json::parse(plain.out)["theorems"]["corollary:vb"]["verdict"];
      EXPECT_TRUE(verdict == "holds" || verdict == "undecided") << gamma << " " << scalar << " " << verdict;
      auto rechecked = run_on_text(text, std::string("--json --scalar ") + scalar);
      ASSERT_EQ(rechecked.exit_code, 0) << gamma << " " << scalar << "\n" << rechecked.err;
      auto row = nlohmann::json::parse(rechecked.out)["theorems"]["corollary:vb"];
      EXPECT_EQ(row["verdict"], "holds") << gamma << " " << scalar;
      if (verdict == "undecided") {
        EXPECT_FALSE(row["recheck"].is_null()) << gamma << " " << scalar;
      }
    }
  }
}

// def:suboptdata-complete defines delta_n and delta~_n for every n >= 1. At
// n = 1 the loss Q*(s, a) - E_D[r + gamma V*(s') | s, a] is 0 for data that
// follows T; these segments see A -> B only while T(A, u) = {B, C} halves.
// By hand (gamma = 3/4): V*(A) = 6/7, V*(B) = 23/14, so the loss at (A, u)
// is 6/7 - (3/4)(23/14) = -3/8, and 0 at (B, u) and (C, u).
TEST(OlcCheckJson, DeltaNAtNEqualsOne) {
  auto run = run_on_text(R"({"gamma": "3/4", "h": 1, "states": ["A", "B", "C"], "actions": ["u"],
    "transitions": {"A": {"u": {"B": "1/2", "C": "1/2"}}, "B": {"u": {"A": 1}}, "C": {"u": {"A": 1}}},
    "rewards": {"B": {"u": 1}},
    "data": {"segments": [{"states": ["A", "B"], "actions": ["u"]}, {"states": ["B", "A"], "actions": ["u"]},
                          {"states": ["C", "A"], "actions": ["u"]}]}})",
                         "--json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["n"], 1);
  EXPECT_EQ(value_of(report["delta_n"]), "-3/8");
  EXPECT_EQ(value_of(report["delta_tilde_n"]), "0");
}

// D* need not be closed: the lottery construction with D* = pi* started at A
// alone (its chunk from A ends at E, which D* never starts from) is analysed,
// and thm:lottery's gap gamma c / (1 - gamma) is still attained at A.
TEST(OlcCheckNotEvaluated, DStarNeedNotBeClosed) {
  const olc::Rational gamma(9, 10), eps(1, 4), c(1, 4);
  auto instance = olc::constructions::thm_lottery<olc::Rational>({2, true}, gamma, eps, c);
  auto& start = instance.data_star->components[0].start;
  start.clear();
  start[0] = 1;  // A
  auto run = run_on_text(olc::write_instance_json(instance), "--json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto report = nlohmann::json::parse(run.out);
  EXPECT_TRUE(report["not_evaluated"].empty()) << report["not_evaluated"];
  auto lottery = report["theorems"]["thm:lottery"];
  EXPECT_EQ(lottery["checks"][0]["witness_state"], "A");
  EXPECT_EQ(point_of(lottery["checks"][0]["actual"]), olc::to_text(olc::bounds::lottery(gamma, c)));
  for (const char* label : {"corollary:vb", "thm:suboptact", "thm:suboptdqc"})
    EXPECT_NE(report["theorems"][label]["verdict"], "not_evaluated") << label;
}

// Terminal states end episodes: the bundled example's windows end in H or G,
// which no data starts from; they are covered by definition (value 0).
TEST(OlcCheckNotEvaluated, TerminalStatesCloseTheData) {
  auto run = run_olc_check("--json " + std::string(OLC_SOURCE_DIR) + "/examples/terminal.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto report = nlohmann::json::parse(run.out);
  for (const char* s : {"H", "G"}) {
    EXPECT_EQ(value_of(report["per_state"][s]["V_star"]), "0") << s;
    EXPECT_EQ(point_of(report["per_state"][s]["V_ac"]), "0") << s;
  }
  for (const auto& list : report["uncovered_states"])
    for (const auto& s : list) EXPECT_TRUE(s != "H" && s != "G") << s;
  // Without "terminal" the same file is rejected: the windows end where no data starts.
  auto j = nlohmann::json::parse(slurp(std::string(OLC_SOURCE_DIR) + "/examples/terminal.json"));
  j.erase("terminal");
  for (const char* s : {"H", "G"}) j["transitions"][s] = {{"right", {{s, 1}}}, {"down", {{s, 1}}}};
  auto rejected = run_on_text(j.dump());
  EXPECT_EQ(rejected.exit_code, 2);
  EXPECT_NE(rejected.err.find("\"terminal\""), std::string::npos) << rejected.err;
}

// Exact inputs a double cannot hold are input errors in double mode, naming
// the path (never an inf or nan in the output); exact and MPFR runs accept them.
TEST(OlcCheckErrors, ValuesADoubleCannotHold) {
  const std::string big = "1" + std::string(310, '0');  // 1e310
  auto huge_reward = one_state("\"1/2\"", "1", "\"" + big + "\"");
  auto run = run_on_text(huge_reward, "--scalar double");
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find("rewards.s.a: the value does not fit a double"), std::string::npos) << run.err;
  EXPECT_EQ(run_on_text(huge_reward, "--scalar mpfr").exit_code, 0);
  EXPECT_EQ(run_on_text(huge_reward).exit_code, 0);
  // A positive probability of 10^-400 underflows to 0.
  const std::string denominator = "1" + std::string(400, '0');
  std::string nines(400, '9');
  const std::string tiny = R"({"gamma": "1/2", "h": 1, "states": ["s", "t"], "actions": ["a"],
      "transitions": {"s": {"a": {"s": "1/)" +
                           denominator + R"(", "t": ")" + nines + "/" + denominator + R"("}},
                      "t": {"a": {"s": 1}}},
      "data": {"components": [{"weight": 1, "start": {"s": "1/2", "t": "1/2"}, "policy": {"s": {"a": 1}, "t": {"a": 1}}}]}})";
  auto under = run_on_text(tiny, "--scalar double");
  EXPECT_EQ(under.exit_code, 2);
  EXPECT_NE(under.err.find("transitions.s.a.s: the value is non-zero but underflows to 0"), std::string::npos)
      << under.err;
}

// --from reads the importers' formats directly (docs/importers.md), on the
// importers' hand-written fixtures. V* by hand, gamma = 1/2:
// gym_terminal (2 terminal): V*(2) = 0, V*(1) = max(2, V*(0)/2) = 2,
//   V*(0) = max(V*(1)/2, 1/2 + V*(0)/2) = 1;
// mdptoolbox_terminal (2 absorbing): V2 = 0, V1 = max(3, -1 + (V0 + V1)/4) = 3,
//   V0 = max(V1/2, 1 + V0/2) = 2;
// prism_terminal (.srew r(0, .) = 1, r(1, go) = 6): V2 = 0, V1 = 6,
//   V0 = max(1 + (6 + 0)/4, 1 + V0/2) = 5/2.
TEST(OlcCheckFrom, ImportFormatsAreAnalysedDirectly) {
  const std::string fixtures = std::string(OLC_SOURCE_DIR) + "/tests/import/fixtures/";
  struct Case {
    std::string args;
    std::vector<std::string> values;  // V* of states "0", "1", "2"
  };
  for (const Case& c :
       std::vector<Case>{{"--from gymnasium " + fixtures + "gym_terminal.json", {"1", "2", "0"}},
                         {"--from mdptoolbox " + fixtures + "mdptoolbox_terminal.json", {"2", "3", "0"}},
                         {"--from prism " + fixtures + "prism_terminal.tra " + fixtures + "prism_terminal.lab " +
                              fixtures + "prism_terminal.srew",
                          {"5/2", "6", "0"}}}) {
    auto run = run_olc_check("--json --gamma 1/2 " + c.args);
    ASSERT_EQ(run.exit_code, 0) << c.args << "\n" << run.err;
    auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(value_of(report["gamma"]), "1/2");
    for (std::size_t s = 0; s < c.values.size(); ++s)
      EXPECT_EQ(value_of(report["per_state"][std::to_string(s)]["V_star"]), c.values[s]) << c.args << " " << s;
  }
  // The behaviour options: a policy table, recorded episodes, h.
  for (const char* data : {"--behaviour gym_terminal_policy.json", "--episodes gym_terminal_episodes.json"}) {
    std::string option(data);
    const auto space = option.find(' ');
    auto run = run_olc_check("--json --gamma 1/2 --h 2 --from gymnasium " + option.substr(0, space + 1) + fixtures +
                             option.substr(space + 1) + " " + fixtures + "gym_terminal.json");
    ASSERT_EQ(run.exit_code, 0) << data << "\n" << run.err;
    EXPECT_EQ(nlohmann::json::parse(run.out)["h"], 2) << data;
  }
}

TEST(OlcCheckFrom, BadImportsAreOneLineExitTwo) {
  const std::string fixtures = std::string(OLC_SOURCE_DIR) + "/tests/import/fixtures/";
  auto no_gamma = run_olc_check("--from gymnasium " + fixtures + "gym_terminal.json");
  EXPECT_EQ(no_gamma.exit_code, 2);
  EXPECT_EQ(no_gamma.out, "");
  EXPECT_NE(no_gamma.err.find("--gamma: is required"), std::string::npos) << no_gamma.err;
  EXPECT_EQ(run_olc_check("--gamma 1/2 " + fixtures + "gym_terminal.json").exit_code, 2);  // --gamma needs --from
  auto two = run_olc_check(fixtures + "gym_terminal.json " + fixtures + "gym_rewards.json");
  EXPECT_EQ(two.exit_code, 2);
  EXPECT_NE(two.err.find("several files only with --from"), std::string::npos) << two.err;
  // A negative probability in a table: the importer's message names the file.
  auto bad =
      run_on_text(R"({"0": {"0": [[-1.0, 0, 0.0, false], [2.0, 0, 0.0, false]]}})", "--from gymnasium --gamma 1/2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.out, "");
  EXPECT_NE(bad.err.find("olc_check_input_"), std::string::npos) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

}  // namespace test_olc_check
