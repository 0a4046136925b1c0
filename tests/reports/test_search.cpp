// olc_search end to end: a short search per result; the written instance is
// read back and analysed exactly (the theorem panel, properties/analysis.hpp)
// and by the olc_check binary, and both must give the search's exact numbers,
// with every hypothesis holding exactly. A ratio above 1 with the hypotheses
// holding would be a counterexample to the paper: the test fails and prints it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "constructions/thm_lottery.hpp"
#include "constructions/thm_optvartight.hpp"
#include "mdp/json_io.hpp"
#include "properties/analysis.hpp"
#include "reports/search.hpp"
#include "support/optvar_checks.hpp"

extern char** environ;

#include "support/run_tool.hpp"

namespace test_search {
namespace {

using namespace olc;
using json = nlohmann::json;

using olc::test_support::Run;
using olc::test_support::slurp;

std::filesystem::path scratch() { return olc::test_support::scratch("olc_search_test"); }

Run run(const std::string& binary, const std::string& args, const std::string& tag) {
  const auto dir = scratch();
  const auto out = dir / (tag + ".out"), err = dir / (tag + ".err");
  const std::string command = binary + " " + args + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(command.c_str());
  return {WEXITSTATUS(status), slurp(out), slurp(err)};
}

std::string stem(std::string label) {
  for (char& c : label)
    if (c == ':' || c == '-') c = '_';
  return label;
}

// A number as olc_search writes it ("p/q") or as olc-report/2 does ({"value": "p/q", ...}).
Rational rational(const json& j) {
  auto x = parse_rational(j.is_object() ? j.at("value").get<std::string>() : j.get<std::string>());
  if (!x) throw std::runtime_error("not a number: " + j.dump());
  return *x;
}

// olc_check's "actual": {lo, hi} (olc-report/2), or one number.
std::pair<Rational, Rational> actual_range(const json& j) {
  if (j.is_object()) return {rational(j["lo"]), rational(j["hi"])};
  return {rational(j), rational(j)};
}

class SearchFinds : public testing::TestWithParam<std::string> {};

TEST_P(SearchFinds, ExactReevaluationIsWhatOlcCheckReports) {
  const std::string label = GetParam();
  const auto file = scratch() / (stem(label) + ".json");
  // 300 evaluations at 3 states, 2 actions, h = 2 (one to ten seconds; a minute
  // under the sanitizers): a count, not a time, so that a slow machine
  // searches as far as a fast one (the budget is only a backstop).
  // D* from every state for the results that fail otherwise (SearchCounterexamples below).
  const bool strong =
      label == "corollary:vb" || label == "thm:suboptact" || label == "thm:suboptdqc" || label == "thm:compare";
  const auto search = run(OLC_SEARCH_BINARY,
                          label +
                              " --states 3 --actions 2 --h 2 --budget 600 --max-evaluations 300 --restarts 2 --seed 7 "
                              "--quiet --json -o " +
                              file.string() + (strong ? " --star-everywhere" : ""),
                          stem(label) + "_search");
  ASSERT_TRUE(search.exit_code == 0 || search.exit_code == 3) << search.err;
  const json summary = json::parse(search.out);
  // Random/search tests say how many instances were in scope.
  EXPECT_GE(summary["in_scope"].get<long long>(), 50) << search.out;
  EXPECT_GE(summary["exact_evaluations"].get<int>(), 1);
  const Rational bound = rational(summary["bound"]), lo = rational(summary["actual_lo"]),
                 hi = rational(summary["actual_hi"]);
  const bool lower = summary["lower_bound"].get<bool>();

  // The same library call olc_check makes, on the file as written.
  const auto instance = read_instance_file(file.string());
  const auto a = analyse_instance(instance);
  const auto* row = find_row(a, label);
  ASSERT_NE(row, nullptr);
  for (const auto& h : row->hypotheses) EXPECT_EQ(h.holds, Truth::yes) << h.name << ": " << h.witness;
  ASSERT_FALSE(row->checks.empty());
  EXPECT_EQ(row->main().bound, bound);
  EXPECT_EQ(row->main().actual.lo, lo);
  EXPECT_EQ(row->main().actual.hi, hi);
  EXPECT_EQ(row->main().lower_bound, lower);
  // The ratio the search reports is the one of those numbers, at the end of
  // the interval every choice attains (docs/search.md): the lower end for an
  // upper bound, the upper end for a lower bound.
  const Rational actual = lower ? hi : lo;
  ASSERT_FALSE(summary["ratio"].is_null()) << "the ratio is undefined: bound " << to_text(bound);
  const Rational ratio = rational(summary["ratio"]);
  EXPECT_EQ(ratio, lower ? bound / actual : actual / bound);
  EXPECT_LE(ratio, 1) << "COUNTEREXAMPLE to " << label << ": hypotheses hold exactly, actual " << to_text(actual)
                      << " vs bound " << to_text(bound) << "; instance " << file;
  EXPECT_EQ(search.exit_code, ratio > 1 ? 3 : 0);

  // The olc_check binary on the written file.
  const auto check = run(OLC_CHECK_BINARY, "--json " + file.string(), stem(label) + "_check");
  ASSERT_TRUE(check.exit_code == 0 || check.exit_code == 3) << check.err;
  const json report = json::parse(check.out);
  const json& t = report["theorems"][label];
  EXPECT_EQ(t["hypotheses_hold"], "holds");
  ASSERT_FALSE(t["checks"].empty());
  const json& main_check = t["checks"][0];  // olc-report/2: the row's first inequality
  EXPECT_EQ(rational(main_check["bound"]), bound);
  const auto [check_lo, check_hi] = actual_range(main_check["actual"]);
  EXPECT_EQ(check_lo, lo);
  EXPECT_EQ(check_hi, hi);
  EXPECT_EQ(t["verdict"], summary["verdict"]);
}

INSTANTIATE_TEST_SUITE_P(Results, SearchFinds,
                         testing::Values("thm:bcvbias", "corollary:vb", "thm:suboptact", "thm:suboptdqc", "thm:compare",
                                         "thm:optvar", "thm:ssf-bound", "thm:ddyn-con"),
                         [](const testing::TestParamInfo<std::string>& info) { return stem(info.param); });

// Exit 2, one line on stderr naming the problem, nothing written.
void expect_refused(const std::string& args, const std::string& problem) {
  const auto file = scratch() / "refused.json";
  std::filesystem::remove(file);
  const auto r = run(OLC_SEARCH_BINARY, args + " -o " + file.string(), "refused");
  EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(SearchCli, BadOptionsAreOneLineAndExitTwo) {
  expect_refused("thm:nosuch", "no search family for 'thm:nosuch'");
  expect_refused("thm:bcvbias --gamma 1", "--gamma must lie in [0, 1)");
  expect_refused("thm:bcvbias --gamma x", "'x' is not an exact number");
  expect_refused("thm:bcvbias --states 0", "--states");
  expect_refused("thm:bcvbias --budget 0", "--budget");
  expect_refused("thm:bcvbias --representation cycling", "'cycling' is not one of");
  expect_refused("thm:bcvbias --objective max", "'max' is not one of");
  expect_refused("thm:compare --h 1", "n = h > 1");
  expect_refused("thm:bcvbias --restarts abc", "--restarts");
  expect_refused("thm:bcvbias --max-evaluations -1", "--max-evaluations");
  expect_refused("thm:bcvbias --seed -1", "--seed");
}

// Under --max-evaluations alone a seed follows one path: two runs write the
// same instance and count the same evaluations, whatever the machine's load
// (and a different seed, on this family, another instance).
TEST(SearchCli, EvaluationCapMakesTheSearchReproducible) {
  const auto dir = scratch();
  auto search = [&](const std::string& seed, const std::string& tag) {
    const auto file = dir / (tag + ".json");
    const auto r = run(OLC_SEARCH_BINARY,
                       "thm:ddyn-con --budget 600 --max-evaluations 120 --restarts 2 --seed " + seed +
                           " --quiet --json -o " + file.string(),
                       tag);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const json summary = json::parse(r.out);
    EXPECT_EQ(summary["evaluations"].get<long long>(), 120);
    EXPECT_EQ(summary["max_evaluations"].get<long long>(), 120);
    return slurp(file);
  };
  const std::string first = search("11", "cap_a"), second = search("11", "cap_b"), other = search("12", "cap_c");
  EXPECT_FALSE(first.empty());
  EXPECT_EQ(first, second);
  EXPECT_NE(first, other);
}

// The trace holds the best double objective over time: non-decreasing.
TEST(SearchCli, TraceIsNonDecreasing) {
  const auto dir = scratch();
  const auto r = run(OLC_SEARCH_BINARY,
                     "thm:ddyn-con --budget 1 --restarts 1 --quiet -o " + (dir / "trace.json").string() + " --trace " +
                         (dir / "trace.csv").string(),
                     "trace");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(slurp(dir / "trace.csv"));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "seconds,evaluations,in_scope,restart,best");
  int rows = 0;
  double previous = -1e300;
  while (std::getline(lines, line)) {
    const double best = std::stod(line.substr(line.rfind(',') + 1));
    EXPECT_GE(best, previous) << line;
    previous = best;
    ++rows;
  }
  EXPECT_GE(rows, 1);
}

// Ctrl-C stops the search and the best so far is still re-evaluated and written.
TEST(SearchCli, InterruptKeepsTheBestSoFar) {
  const auto dir = scratch();
  const auto file = dir / "interrupted.json";
  std::filesystem::remove(file);
  const std::string out = (dir / "interrupted.out").string();
  std::vector<std::string> args{OLC_SEARCH_BINARY, "thm:bcvbias", "--budget", "600",
                                "--quiet",         "--json",      "-o",       file.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const auto start = std::chrono::steady_clock::now();
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_LT(seconds, 60) << "the exact re-evaluation after Ctrl-C took too long";
  const json summary = json::parse(slurp(out));
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  EXPECT_GE(summary["in_scope"].get<long long>(), 1);
  const auto instance = read_instance_file(file.string());
  const auto a = analyse_instance(instance);
  EXPECT_EQ(find_row(a, "thm:bcvbias")->main().bound, rational(summary["bound"]));
}

// Found by olc_search (reports/search/index.md): with D* started from a
// searched distribution, corollary:vb, thm:suboptact and thm:compare are
// violated with every hypothesis holding exactly. In each, D*'s own segments
// reach a state s_{t+h} outside supp(P_D*(s_t)), where the proofs' recursion
// needs the bound again: the statements need supp(P_D*(s_t)) closed under
// D*'s segments (reports/errata.md), the hypothesis the panel adds.
TEST(SearchCounterexamples, FailWhenDStarIsNotClosed) {
  for (const auto& [file, label] : {std::pair<std::string, std::string>{"corollary_vb.json", "corollary:vb"},
                                    {"thm_suboptact_open_start.json", "thm:suboptact"},
                                    {"thm_compare_open_start.json", "thm:compare"}}) {
    SCOPED_TRACE(file);
    const auto instance = read_instance_file(std::string(OLC_SOURCE_DIR) + "/reports/search/" + file);
    const auto a = analyse_instance(instance);
    const auto* row = find_row(a, label);
    ASSERT_NE(row, nullptr);
    // The printed hypotheses all hold, and every choice breaks the bound: the
    // statement as printed is false. The panel checks the corrected statement,
    // whose closure hypothesis fails here, so the row is out of scope.
    int closure_hypotheses = 0;
    for (const auto& h : row->hypotheses) {
      if (h.name.find("s_{t+h} of D*'s segments") != std::string::npos) {
        ++closure_hypotheses;
        EXPECT_EQ(h.holds, Truth::no);
        EXPECT_FALSE(h.witness.empty());
      } else {
        EXPECT_EQ(h.holds, Truth::yes) << h.name;
      }
    }
    EXPECT_EQ(closure_hypotheses, 1);
    EXPECT_EQ(row->verdict, Verdict::out_of_scope);
    ASSERT_FALSE(row->checks.empty());
    const auto& check = row->checks.front();
    if (check.lower_bound)
      EXPECT_LT(check.actual.hi, check.bound) << "thm:compare's lower bound holds for some choice";
    else
      EXPECT_GT(check.actual.lo, check.bound) << "some choice meets the printed bound";
    ASSERT_TRUE(instance.data_star.has_value());
    const auto support = support_states(*instance.data_star);
    bool leaves = false;
    for (int s : support) {
      const auto m = data_marginals(instance.mdp, *instance.data_star, s, instance.h);
      for (const auto& [next, p] : m.state.back())
        if (p != 0 && std::find(support.begin(), support.end(), next) == support.end()) leaves = true;
    }
    EXPECT_TRUE(leaves) << "D*'s segments stay in supp(P_D*(s_t)): the violation has another cause";
  }
}

// corollary:vb's counterexample per reading of the state s0 that D*'s
// segments reach but D* never starts from (reports/errata/corollary_vb.md):
// with whole chunks there every completion breaks the printed bound; with a
// single action there some completion meets it (the gap's lower end is below
// the bound), so the violation rests on what the undefined cloned policy does
// at s0. The row notes the other reading either way. thm:suboptact's and
// thm:compare's counterexamples do not depend on it (V+_ac reaches no free
// state there).
TEST(SearchCounterexamples, CorollaryVbPerReadingOfTheUncoveredState) {
  const auto instance = read_instance_file(std::string(OLC_SOURCE_DIR) + "/reports/search/corollary_vb.json");
  const int s1 = 1;
  AnalysisOptions chunk_options, action_options;
  action_options.uncovered = Completion::action;
  const auto chunk = analyse_instance(instance, chunk_options);
  const auto action = analyse_instance(instance, action_options);
  const auto& by_chunk = find_row(chunk, "corollary:vb")->checks.front();
  const auto& by_action = find_row(action, "corollary:vb")->checks.front();
  EXPECT_EQ(by_chunk.bound, by_action.bound);
  EXPECT_GT(by_chunk.actual.lo, by_chunk.bound);    // every whole-chunk completion breaks it
  EXPECT_LT(by_action.actual.lo, by_action.bound);  // some single-action completion meets it
  EXPECT_GT(by_action.actual.hi, by_action.bound);  // and some breaks it
  EXPECT_EQ(by_chunk.witness, s1);
  // V~_ac itself, and the other reading kept beside it.
  ASSERT_TRUE(chunk.other_uncovered.count("V~_ac"));
  EXPECT_EQ(chunk.other_uncovered.at("V~_ac").lo, action.v_tilde_ac.lo);
  EXPECT_EQ(chunk.other_uncovered.at("V~_ac").hi, action.v_tilde_ac.hi);
  EXPECT_NE(find_row(chunk, "corollary:vb")->note.find("--uncovered action"), std::string::npos);
  EXPECT_NE(find_row(action, "corollary:vb")->note.find("--uncovered chunk"), std::string::npos);
  // A single action is outside the open-loop class V*_ac optimises over: the
  // first inequality V~_ac <= V*_ac fails for some such completion at s1.
  EXPECT_GT(action.v_tilde_ac.hi[s1], action.v_star_ac.V[s1]);
  EXPECT_LE(chunk.v_tilde_ac.hi[s1], chunk.v_star_ac.V[s1]);
  for (const char* file : {"thm_suboptact_open_start.json", "thm_compare_open_start.json"}) {
    const auto other = read_instance_file(std::string(OLC_SOURCE_DIR) + "/reports/search/" + file);
    EXPECT_FALSE(analyse_instance(other, action_options).other_uncovered.count("V+_ac")) << file;
  }
}

// thm:optvar's min(thL, thG) term, with the coverage the correction adds
// (reports/errata/thm_optvar.md, item 2): one exact instance for a reader to
// check by hand, kept as reports/errata/thm_optvar_counterexample.json. h = 2,
// gamma = 1/2, thL = 1/4, thG = thL (1 - gamma^h)/8, slack thG/10, delta2 = gamma^h/1000.
TEST(Errata, OptvarCoveredCounterexampleIsTheBundledFile) {
  const Rational g(1, 2), thL(1, 4), G = g * g, thG = thL * (1 - G) / 8;
  const auto instance =
      constructions::thm_optvartight(constructions::optvar_covered_counterexample(2, g, thL, thG, thG / 10, G / 1000));
  const std::string path = std::string(OLC_SOURCE_DIR) + "/reports/errata/thm_optvar_counterexample.json";
  if (std::getenv("OLC_WRITE_ERRATA_FILES")) std::ofstream(path) << write_instance_json(instance) << "\n";
  EXPECT_EQ(slurp(path), write_instance_json(instance) + "\n") << "regenerate with OLC_WRITE_ERRATA_FILES=1 " << path;
  const auto m = test::measure_optvar(read_instance_file(path));
  EXPECT_EQ(m.theta_local, thL);
  EXPECT_EQ(m.theta_global, thG);
  EXPECT_TRUE(m.covered()) << m.hypotheses.coverage.witness;
  const int X = 0;
  ASSERT_TRUE(m.bullet.exact_at(X));
  const Rational gap = m.opt.V[X] - m.bullet.lo[X];
  EXPECT_GT(gap, m.stated);
  EXPECT_LE(gap, m.corrected);
  std::cout << "[thm:optvar] gap " << to_text(gap) << " (" << to_double(gap) << "), stated bound " << to_text(m.stated)
            << " (" << to_double(m.stated) << "), corrected " << to_text(m.corrected) << " (" << to_double(m.corrected)
            << ")\n";
}

// thm:lottery, l. 1736-1746: the matrix printed as P_D(s_{t+1}, a_t | s_t = A)
// is P_D(s_{t+1}, a_{t+1} | A), the state-action marginal at h' = 1 that
// def:olc compares (a_t for a_{t+1}); with a_t its (C, 0) entry would be
// theta (1 - delta), not 0. On the figure's MDP (constructions/thm_lottery.hpp, as drawn).
TEST(Errata, LotteryMarginalIsOfTheNextAction) {
  const Rational gamma(9, 10), eps(1, 4), c(1, 4), theta = 2 * eps, delta(1, 2);
  const auto instance = constructions::thm_lottery<Rational>({2, false}, gamma, eps, c);
  constexpr int A = 0, B = 1, C = 2;
  const auto m = data_marginals(instance.mdp, instance.data, A, 2);
  auto at = [](const auto& d, int s, int a) {
    auto it = d.find({s, a});
    return it == d.end() ? Rational(0) : it->second;
  };
  // The printed entries [theta delta, 0; 0, 1 - theta delta], read at (s_{t+1}, a_{t+1}).
  EXPECT_EQ(at(m.state_action[1], B, 0), theta * delta);
  EXPECT_EQ(at(m.state_action[1], B, 1), 0);
  EXPECT_EQ(at(m.state_action[1], C, 0), 0);
  EXPECT_EQ(at(m.state_action[1], C, 1), 1 - theta * delta);
  // Read at (s_{t+1}, a_t): a_t = 0 has probability theta at A and leads to C w.p. 1 - delta.
  Rational c_after_zero(0);
  for (const auto& [a, p] :
       std::get<MarkovBehaviour<Rational>>(instance.data.components[0].behaviour).at_step(0).at_state[A])
    if (a == 0) c_after_zero = p * instance.mdp.transition_probability(A, 0, C);
  EXPECT_EQ(c_after_zero, theta * (1 - delta));
  EXPECT_NE(c_after_zero, 0);
}

// thm:lottery, l. 1717-1719: R(A, (0, 1)) and R(A, (1, 1)), printed 2 c gamma,
// are gamma c~ (c~ = c + 1/2) at h = 2: the data's chunk (0, 1) at A goes through
// C (its B branch plays 0), A --0--> C pays 0, C --1--> E pays c~; (1, 1) likewise
// (for h > 2 E's reward c~ adds gamma^2 c~ + ... + gamma^{h-1} c~).
// Read off Qhat+_ac = R + gamma^h Vhat+_ac(E), Vhat+_ac(E) = c~/(1-gamma).
TEST(Errata, LotteryChunkRewards) {
  for (int h : {2, 3})
    for (const Rational& gamma : {Rational(1, 2), Rational(9, 10)}) {
      const Rational eps(1, 4), c(1, 4), c_tilde = c + Rational(1, 2);
      const auto instance = constructions::thm_lottery<Rational>({h, false}, gamma, eps, c);
      const auto fp = chunked_fixed_point(instance.mdp, instance.data, h);
      constexpr int A = 0, E = 4;
      std::vector<int> zero_one(static_cast<std::size_t>(h), 0), one_one(static_cast<std::size_t>(h), 0);
      zero_one[1] = 1, one_one[0] = one_one[1] = 1;
      ASSERT_EQ(fp.V.at(E), c_tilde / (1 - gamma));
      for (const auto& chunk : {zero_one, one_one}) {
        const Rational reward = qhat_by_chunk(fp, A).at(chunk) - power(gamma, h) * fp.V.at(E);
        // gamma c~ + ... + gamma^{h-1} c~: gamma c~ at h = 2 (E pays c~ after the chunk's second step).
        EXPECT_EQ(reward, c_tilde * (gamma - power(gamma, h)) / (1 - gamma));
        if (h == 2) {
          EXPECT_EQ(reward, gamma * c_tilde);
        }
        EXPECT_NE(reward, 2 * c * gamma);
      }
    }
}

// Proof of thm:suboptact, l. 1897: the s_{t+h} term is 2 eps gamma^h/(1-gamma)
// (a value gap is at most 1/(1-gamma)), printed 2 eps gamma^h; only with it is
// l. 1898's 2 eps gamma/(1-gamma) the sum. Proof of thm:suboptactight, l. 2334:
// the recursion is x = 2 eps (gamma - gamma^h)/(1-gamma) + 2 eps gamma^h/(1-gamma)
// + gamma^h (1-2 eps) x (a "+" printed as a product), whose solution is l. 2335.
TEST(Errata, SuboptactProofAlgebra) {
  for (const Rational& gamma : {Rational(1, 2), Rational(9, 10)})
    for (const Rational& eps : {Rational(1, 10), Rational(1, 4)})
      for (int h : {2, 3, 5}) {
        const Rational G = power(gamma, h), first = 2 * eps * gamma / (1 - gamma);
        EXPECT_EQ(2 * eps * G / (1 - gamma) + 2 * (gamma - G) * eps / (1 - gamma), first);
        EXPECT_NE(2 * eps * G + 2 * (gamma - G) * eps / (1 - gamma), first);
        const Rational x = 2 * eps * gamma / ((1 - gamma) * (1 - (1 - 2 * eps) * G));  // l. 2335
        EXPECT_EQ(x, 2 * eps * (gamma - G) / (1 - gamma) + 2 * eps * G / (1 - gamma) + G * (1 - 2 * eps) * x);
        EXPECT_NE(x, 2 * eps * (gamma - G) / (1 - gamma) + 2 * eps * G / (1 - gamma) * G * (1 - 2 * eps) * x);
      }
}

}  // namespace

}  // namespace test_search
