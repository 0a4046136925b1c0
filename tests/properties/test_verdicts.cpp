// Verdicts that respect the arithmetic and the results' hypotheses
// (docs/verdicts.md): each class of false "VIOLATED" the panel once gave has
// an instance here, with its hypotheses computed by the product; and the
// floating scalars never contradict the exact verdicts on random instances
// of every data representation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

#include "constructions/thm_bcvbiastight.hpp"
#include "mdp/json_io.hpp"
#include "properties/analysis.hpp"
#include "support/representations.hpp"

using namespace olc;

namespace test_verdicts {
namespace {

template <class S>
const ResultRow<S>& row(const Analysis<S>& a, const std::string& label) {
  if (const auto* r = find_row(a, label)) return *r;
  throw std::runtime_error("no panel row " + label);
}

template <class S>
Truth hypothesis_named(const ResultRow<S>& r, const std::string& prefix) {
  for (const auto& h : r.hypotheses)
    if (h.name.rfind(prefix, 0) == 0) return h.holds;
  throw std::runtime_error("no hypothesis '" + prefix + "' in " + r.label);
}

}  // namespace

// The comparison itself: exact equality is "holds" in exact mode, a
// difference inside the error bound is undecided in the floating modes.
TEST(Verdicts, ComparisonsRespectTheErrorBound) {
  EXPECT_EQ(at_most(Rational(1, 3), Rational(1, 3), Rational(0)), Truth::yes);
  EXPECT_EQ(at_most(Rational(1, 3) + Rational(1, 1000000), Rational(1, 3), Rational(0)), Truth::no);
  EXPECT_EQ(at_most(0.3 + 1e-17, 0.3, 1e-15), Truth::undecided);
  EXPECT_EQ(at_most(0.3 + 1e-14, 0.3, 1e-15), Truth::no);
  EXPECT_EQ(at_most(0.3 - 1e-14, 0.3, 1e-15), Truth::yes);
  EXPECT_EQ(is_zero(1e-17, 1e-15), Truth::undecided);
  EXPECT_EQ(is_zero(Rational(0), Rational(0)), Truth::yes);
  Check<double> c;
  c.bound = 1.0;
  c.actual = {0.5, 1.0 + 1e-3};  // an interval over uncovered choices straddling the bound
  EXPECT_EQ(decide(c, Truth::yes), Verdict::holds_for_some_choices);
  c.actual = {1.0 + 1e-3, 2.0};
  EXPECT_EQ(decide(c, Truth::yes), Verdict::violated);
  EXPECT_EQ(decide(c, Truth::undecided), Verdict::undecided);
  EXPECT_EQ(decide(c, Truth::no), Verdict::out_of_scope);
  c.bound_error = 1e-2;  // the same excess inside the error bound
  EXPECT_EQ(decide(c, Truth::yes), Verdict::undecided);
}

// Class 1, floating modes: on the tight construction of thm:bcvbiastight the
// exact gap equals the bound, so rounding alone would decide a bare
// comparison. The floating panels must be holds or undecided (never
// violated), and the exact re-check gives the exact verdict.
TEST(Verdicts, FloatingModesNeverCallAnExactTieViolated) {
  for (int h : {2, 3})
    for (const Rational& delta : {Rational(1, 4), Rational(1, 3)}) {
      const Rational gamma(9, 10);
      auto exact = constructions::thm_bcvbiastight<Rational>({h, true}, gamma, delta);
      auto e = analyse_instance(exact);
      const auto& exact_row = row(e, "thm:bcvbias");
      ASSERT_EQ(exact_row.hypotheses_hold, Truth::yes);
      ASSERT_EQ(exact_row.main().actual.hi, exact_row.main().bound) << "the construction attains the bound";
      ASSERT_EQ(exact_row.verdict, Verdict::holds);
      auto check_floating = [&](const auto& instance) {
        auto f = analyse_instance(instance);
        const auto& r = row(f, "thm:bcvbias");
        EXPECT_TRUE(r.verdict == Verdict::holds || r.verdict == Verdict::undecided) << verdict_key(r.verdict);
        EXPECT_GT(r.main().bound_error + r.main().actual_error, 0) << "a floating comparison carries its error";
        EXPECT_FALSE(any_violated(f.theorems));
        recheck_exactly(f, exact, {});
        EXPECT_EQ(row(f, "thm:bcvbias").verdict, Verdict::holds);
      };
      check_floating(convert_instance<double>(exact));
      Mpfr::default_precision(50);
      check_floating(convert_instance<Mpfr>(exact));
    }
}

// Class 1, hypotheses: D°'s strong eps_h is exactly 0 (open-loop data is
// strongly open-loop consistent by definition); in the floating modes it is
// "0 within rounding" (undecided) or 0, never "does not hold".
TEST(Verdicts, AZeroConstantIsNeverRoundedIntoAFailedHypothesis) {
  int seen = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    auto exact = test::random_instance_of(test::Representation::flagged_mix, seed);
    auto e = analyse_instance(exact);
    const auto& exact_row = row(e, "thm:ssf-bound");
    ASSERT_EQ(hypothesis_named(exact_row, "D° strongly"), Truth::yes);
    auto f = analyse_instance(convert_instance<double>(exact));
    EXPECT_NE(hypothesis_named(row(f, "thm:ssf-bound"), "D° strongly"), Truth::no) << "seed " << seed;
    ++seen;
  }
  EXPECT_EQ(seen, 40);
}

// Class 2: D* that is not collected by an optimal policy. A deterministic
// MDP (every eps_h is 0, so thm:suboptact's bound is 0) whose D = D* plays the
// worse action: V* - V+_ac > 0, but the result claims nothing.
TEST(Verdicts, NonOptimalDStarPutsTheChunkedResultsOutOfScope) {
  auto instance = read_instance_string(R"({"gamma": "1/2", "h": 2, "states": ["P", "Q"], "actions": ["stay", "go"],
    "transitions": {"P": {"stay": {"P": 1}, "go": {"Q": 1}}, "Q": {"stay": {"Q": 1}, "go": {"P": 1}}},
    "rewards": {"P": {"stay": 1}},
    "data": {"components": [{"weight": 1, "start": {"P": "1/2", "Q": "1/2"},
             "policy": {"P": {"go": 1}, "Q": {"go": 1}}}]},
    "data_star": {"components": [{"weight": 1, "start": {"P": "1/2", "Q": "1/2"},
                  "policy": {"P": {"go": 1}, "Q": {"go": 1}}}]}})");
  auto a = analyse_instance(instance);
  EXPECT_EQ(a.olc.strong_eps, 0);
  EXPECT_EQ(a.data_star_optimal.optimal, Truth::no);
  for (const char* label : {"thm:suboptact", "thm:suboptdqc", "thm:compare"}) {
    const auto& r = row(a, label);
    EXPECT_EQ(hypothesis_named(r, "D* (data_star) is collected by an optimal policy"), Truth::no) << label;
    EXPECT_EQ(r.verdict, Verdict::out_of_scope) << label;
  }
  // The gap is really there: V*(P) = 1/(1 - gamma) = 2, while (go, go) earns 0 forever: V+_ac(P) = 0.
  EXPECT_EQ(a.optimal.V[0], 2);
  EXPECT_EQ(a.v_plus_ac.lo[0], 0);
  const auto& suboptact = row(a, "thm:suboptact").main();
  EXPECT_GT(suboptact.actual.lo, suboptact.bound);
  EXPECT_FALSE(any_violated(a.theorems));
}

// Class 3: recorded segments whose next states do not follow T (from A the
// data only ever sees B, while T(A, u) = {B: 1/2, C: 1/2}). At h = 1
// thm:ddyn-con's bound is 0 and the weak eps_h is 1/2, but the data was not
// collected in the MDP (assumption:data fails by TV 1/2).
TEST(Verdicts, EmpiricalDataThatDoesNotFollowTIsOutOfScope) {
  auto instance = read_instance_string(R"({"gamma": "3/4", "h": 1, "states": ["A", "B", "C"], "actions": ["u"],
    "transitions": {"A": {"u": {"B": "1/2", "C": "1/2"}}, "B": {"u": {"A": 1}}, "C": {"u": {"A": 1}}},
    "rewards": {"B": {"u": 1}},
    "data": {"segments": [{"states": ["A", "B"], "actions": ["u"]}, {"states": ["B", "A"], "actions": ["u"]},
                          {"states": ["C", "A"], "actions": ["u"]}]}})");
  auto a = analyse_instance(instance);
  EXPECT_TRUE(a.dynamics.empirical);
  EXPECT_EQ(a.dynamics.tv, Rational(1, 2));
  EXPECT_EQ(a.olc.weak_eps, Rational(1, 2));
  const auto& ddyn = row(a, "thm:ddyn-con");
  EXPECT_EQ(ddyn.main().bound, 0);
  EXPECT_EQ(hypothesis_named(ddyn, "D obeys the dynamics"), Truth::no);
  EXPECT_EQ(ddyn.verdict, Verdict::out_of_scope);
  EXPECT_FALSE(any_violated(a.theorems));
  // The same segments re-weighted to T's law (A -> B and A -> C equally) obey it.
  auto lawful = read_instance_string(R"({"gamma": "3/4", "h": 1, "states": ["A", "B", "C"], "actions": ["u"],
    "transitions": {"A": {"u": {"B": "1/2", "C": "1/2"}}, "B": {"u": {"A": 1}}, "C": {"u": {"A": 1}}},
    "data": {"segments": [{"states": ["A", "B"], "actions": ["u"]}, {"states": ["A", "C"], "actions": ["u"]},
                          {"states": ["B", "A"], "actions": ["u"]}, {"states": ["C", "A"], "actions": ["u"]}]}})");
  auto b = analyse_instance(lawful);
  EXPECT_EQ(b.dynamics.tv, 0);
  EXPECT_EQ(hypothesis_named(row(b, "thm:ddyn-con"), "D obeys the dynamics"), Truth::yes);
}

// Class 4: thm:suboptdqc's corrected scope is supp(P_D*(s_t)), not supp(P_D).
// Deterministic T (every eps_h = 0, bound 0). D's step-indexed behaviour plays
// (p, y) from X but z first from W; D* (optimal) starts at X and G only.
// pi-bullet goes X -p-> W, where pi+_ac(W) starts with z: V*(X) - V-bullet(X)
// = gamma > 0, while every state on the path is a start state of D (pi-bullet
// is defined along the whole path) and W is not one of D*. The statement as
// printed is false here; the corrected one does not apply.
TEST(Verdicts, ClosedLoopExecutionLeavingDStarIsOutsideTheCorrectedScope) {
  auto instance = read_instance_string(R"({"gamma": "1/2", "h": 2, "states": ["X", "W", "G", "Z"],
    "actions": ["p", "y", "z", "g"],
    "transitions": {"X": {"p": {"W": 1}}, "W": {"y": {"G": 1}, "z": {"Z": 1}}, "G": {"g": {"G": 1}},
                    "Z": {"g": {"Z": 1}}},
    "rewards": {"W": {"y": 1}},
    "data": {"components": [{"weight": 1, "start": {"X": "1/4", "W": "1/4", "G": "1/4", "Z": "1/4"},
             "policy_steps": [{"X": {"p": 1}, "W": {"z": 1}, "G": {"g": 1}, "Z": {"g": 1}},
                              {"X": {"p": 1}, "W": {"y": 1}, "G": {"g": 1}, "Z": {"g": 1}}]}]},
    "data_star": {"components": [{"weight": 1, "start": {"X": "1/2", "G": "1/2"},
                  "policy": {"X": {"p": 1}, "W": {"y": 1}, "G": {"g": 1}}}]}})");
  auto a = analyse_instance(instance);
  const int X = 0, W = 1;
  EXPECT_EQ(a.olc.strong_eps, 0);
  EXPECT_EQ(a.olc_star.strong_eps, 0);
  EXPECT_EQ(a.data_star_optimal.optimal, Truth::yes);
  EXPECT_FALSE(a.chunk_support_gap.has_value());
  EXPECT_TRUE(a.v_bullet.uncovered.empty()) << "pi-bullet is defined wherever execution goes";
  EXPECT_EQ(a.optimal.V[X] - a.v_bullet.lo[X], Rational(1, 2));
  EXPECT_EQ(a.v_bullet.lo[X], a.v_bullet.hi[X]);
  EXPECT_EQ(first_actions(a.fixed_point.best).at(W), std::vector<int>{2});  // z
  const auto& dqc = row(a, "thm:suboptdqc");
  EXPECT_EQ(hypothesis_named(dqc, "closed-loop execution of pi-bullet"), Truth::no);
  EXPECT_EQ(dqc.verdict, Verdict::out_of_scope);
  EXPECT_EQ(row(a, "thm:suboptact").verdict, Verdict::holds);  // V+_ac = V* on supp(P_D*(s_t))
  EXPECT_FALSE(any_violated(a.theorems));
}

// Class 5: Open-loop Data Mix needs ONE beta. D* (flagged optimal) starts at
// P and Q equally, D° (open loop) only at P... and at Q with another share, so
// beta(s) = P(D* | s_t = s) differs between P and Q: D is not alpha-open-loop
// mixed in the paper's sense with this decomposition.
TEST(Verdicts, OpenLoopMixNeedsOneBeta) {
  const std::string mdp = R"("gamma": "1/2", "h": 2, "states": ["P", "Q"], "actions": ["a", "b"],
    "transitions": {"P": {"a": {"Q": 1}, "b": {"P": 1}}, "Q": {"a": {"P": 1}, "b": {"Q": 1}}},
    "rewards": {"P": {"a": 1}, "Q": {"a": 1}}, )";
  auto varying = read_instance_string("{" + mdp + R"("data": {"components": [
      {"weight": "1/2", "start": {"P": "1/2", "Q": "1/2"}, "optimal": true, "policy": {"P": {"a": 1}, "Q": {"a": 1}}},
      {"weight": "1/2", "start": {"P": "3/4", "Q": "1/4"}, "open_loop": true,
       "chunks": {"P": [{"actions": ["b", "b"], "p": 1}], "Q": [{"actions": ["b", "b"], "p": 1}]}}]}})");
  auto a = analyse_instance(varying);
  const auto& ssf = row(a, "thm:ssf-bound");
  EXPECT_EQ(hypothesis_named(ssf, "D* (the components flagged optimal)"), Truth::yes);
  EXPECT_EQ(hypothesis_named(ssf, "D° strongly"), Truth::yes);
  EXPECT_EQ(a.open_loop_mix.beta_low, Rational(2, 5));   // P: (1/4) / (1/4 + 3/8)
  EXPECT_EQ(a.open_loop_mix.beta_high, Rational(2, 3));  // Q: (1/4) / (1/4 + 1/8)
  EXPECT_EQ(hypothesis_named(ssf, "one beta"), Truth::no);
  EXPECT_EQ(ssf.verdict, Verdict::out_of_scope);
  // The same components with equal start distributions: one beta = 1/2.
  auto constant = read_instance_string("{" + mdp + R"("data": {"components": [
      {"weight": "1/2", "start": {"P": "1/2", "Q": "1/2"}, "optimal": true, "policy": {"P": {"a": 1}, "Q": {"a": 1}}},
      {"weight": "1/2", "start": {"P": "1/2", "Q": "1/2"}, "open_loop": true,
       "chunks": {"P": [{"actions": ["b", "b"], "p": 1}], "Q": [{"actions": ["b", "b"], "p": 1}]}}]}})");
  auto b = analyse_instance(constant);
  EXPECT_EQ(hypothesis_named(row(b, "thm:ssf-bound"), "one beta"), Truth::yes);
  EXPECT_EQ(b.open_loop_mix.beta, Rational(1, 2));
}

// The scalars agree: on random instances of every data representation, the
// double and MPFR panels (without the exact re-check) give each row the exact
// verdict or "undecided", and each hypothesis the exact answer or
// "undecided"; so no instance whose exact panel has no violation gets one.
// OLC_AGREEMENT_SEEDS raises the sample (the closing figures used 500).
TEST(Verdicts, FloatingScalarsNeverContradictTheExactPanel) {
  int seeds = 8;
  if (const char* env = std::getenv("OLC_AGREEMENT_SEEDS")) seeds = std::max(seeds, std::atoi(env));
  std::map<std::string, int> in_scope, undecided;
  for (auto kind : test::all_representations()) {
    const std::string name = test::representation_name(kind);
    for (int seed = 0; seed < seeds; ++seed) {
      Instance<Rational> exact;
      Analysis<Rational> e;
      try {
        exact = test::random_instance_of(kind, static_cast<std::uint64_t>(seed));
        e = analyse_instance(exact);
      } catch (const InputError&) {
        continue;  // e.g. episodes whose windows are not closed: rejected in every scalar
      }
      ++in_scope[name];
      auto compare = [&](const auto& f, const char* scalar) {
        ASSERT_EQ(f.theorems.size(), e.theorems.size());
        for (std::size_t i = 0; i < e.theorems.size(); ++i) {
          const auto& x = e.theorems[i];
          const auto& y = f.theorems[i];
          ASSERT_EQ(x.label, y.label);
          if (y.verdict == Verdict::undecided) ++undecided[name];
          EXPECT_TRUE(y.verdict == x.verdict || y.verdict == Verdict::undecided)
              << name << " seed " << seed << " " << scalar << " " << x.label << ": exact " << verdict_key(x.verdict)
              << ", floating " << verdict_key(y.verdict);
          ASSERT_EQ(x.hypotheses.size(), y.hypotheses.size());
          for (std::size_t k = 0; k < x.hypotheses.size(); ++k)
            EXPECT_TRUE(y.hypotheses[k].holds == x.hypotheses[k].holds || y.hypotheses[k].holds == Truth::undecided)
                << name << " seed " << seed << " " << scalar << " " << x.label << ": " << x.hypotheses[k].name;
        }
      };
      compare(analyse_instance(convert_instance<double>(exact)), "double");
      Mpfr::default_precision(50);
      compare(analyse_instance(convert_instance<Mpfr>(exact)), "mpfr");
    }
    EXPECT_GE(in_scope[name], seeds / 2) << name << ": too few instances analysed";
  }
  for (const auto& [name, count] : in_scope)
    std::cout << "[agreement] " << name << ": " << count << " instances, " << undecided[name]
              << " floating rows undecided\n";
}

}  // namespace test_verdicts

// The panel under each reading of uncovered states, on
// tests/solvers/instances/uncovered_completion.json (V_ac derived by hand in
// tests/solvers/test_algorithms.cpp: [1/8, 5/32] with whole chunks, [1/8,
// 4/31] with single actions; Vhat_ac(X) = 1/4). thm:bcvbias's actual
// |V_ac - Vhat_ac| is [1/4 - 5/32, 1/4 - 1/8] = [3/32, 1/8] or [15/124, 1/8];
// each reading's row notes the other's.
TEST(Verdicts, TheOtherReadingOfUncoveredStatesIsNoted) {
  const auto instance =
      read_instance_file(std::string(OLC_SOURCE_DIR) + "/tests/solvers/instances/uncovered_completion.json");
  AnalysisOptions options;
  for (Completion c : {Completion::chunk, Completion::action}) {
    SCOPED_TRACE(completion_name(c));
    options.uncovered = c;
    const auto a = analyse_instance(instance, options);
    const auto* row = find_row(a, "thm:bcvbias");
    ASSERT_NE(row, nullptr);
    const bool chunk = c == Completion::chunk;
    EXPECT_EQ(row->checks.front().actual.lo, chunk ? Rational(3, 32) : Rational(15, 124));
    EXPECT_EQ(row->checks.front().actual.hi, Rational(1, 8));
    EXPECT_NE(row->note.find(chunk ? "with --uncovered action" : "with --uncovered chunk"), std::string::npos)
        << row->note;
    EXPECT_NE(row->note.find(chunk ? "15/124" : "3/32"), std::string::npos) << row->note;
    EXPECT_EQ(a.uncovered, c);
    ASSERT_TRUE(a.other_uncovered.count("V_ac"));
    EXPECT_EQ(a.other_uncovered.at("V_ac").hi[0], chunk ? Rational(4, 31) : Rational(5, 32));
  }
  // The bundled thm:bcvbiastight: the readings differ at the uncovered states
  // themselves (X1, ...), not at X0, where its rows are checked: no note.
  const auto bundled = read_instance_file(std::string(OLC_SOURCE_DIR) + "/examples/thm_bcvbiastight.json");
  const auto b = analyse_instance(bundled);
  EXPECT_TRUE(b.other_uncovered.count("V_ac"));
  for (const auto& row : b.theorems) EXPECT_EQ(row.note.find("--uncovered"), std::string::npos) << row.label;
}
