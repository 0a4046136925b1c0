// The importers on hand-written fixtures (tests/import/fixtures) and on a
// FrozenLake table this test writes itself; every expected value is derived
// by hand or by a value iteration written here, not by the code under test.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mdp/distributions.hpp"
#include "mdp/import_behaviour.hpp"
#include "mdp/import_gymnasium.hpp"
#include "mdp/import_mdptoolbox.hpp"
#include "mdp/import_prism.hpp"
#include "mdp/json_io.hpp"
#include "properties/admissible.hpp"
#include "solvers/optimal.hpp"

using namespace olc;

namespace test_import {
namespace {

const Rational half(1, 2);

std::string fixture_path(const std::string& name) {
  return std::string(OLC_SOURCE_DIR) + "/tests/import/fixtures/" + name;
}
std::string fixture(const std::string& name) { return read_text_file(fixture_path(name)); }
NamedText named(const std::string& name) { return {name, fixture(name)}; }

int state(const Mdp<Rational>& mdp, const std::string& name) {
  int s = find_by_name_or_index(mdp.state_names, name);
  EXPECT_GE(s, 0) << name;
  return s;
}
int action(const Mdp<Rational>& mdp, const std::string& name) {
  for (int a = 0; a < mdp.num_actions(); ++a)
    if (mdp.action_names[static_cast<std::size_t>(a)] == name) return a;
  ADD_FAILURE() << "no action " << name;
  return 0;
}
Rational T(const Mdp<Rational>& mdp, const std::string& s, const std::string& a, const std::string& y) {
  return mdp.transition_probability(state(mdp, s), action(mdp, a), state(mdp, y));
}
Rational r(const Mdp<Rational>& mdp, const std::string& s, const std::string& a) {
  return mdp.reward(state(mdp, s), action(mdp, a));
}
bool available(const Mdp<Rational>& mdp, const std::string& s, const std::string& a) {
  return mdp.available(state(mdp, s), action(mdp, a));
}
void expect_values(const Mdp<Rational>& mdp, const std::vector<Rational>& expected) {
  auto V = optimal_values(mdp).V;
  ASSERT_EQ(V.size(), expected.size());
  for (std::size_t s = 0; s < V.size(); ++s) EXPECT_EQ(V[s], expected[s]) << "V*(" << mdp.state_names[s] << ")";
}

template <class F>
InputError error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "");
}
#define EXPECT_ERROR(call, where, words)                                           \
  do {                                                                             \
    auto e_ = error_of([&] { call; });                                             \
    EXPECT_EQ(e_.path, where) << e_.what();                                        \
    EXPECT_NE(std::string(e_.what()).find(words), std::string::npos) << e_.what(); \
  } while (0)

// Same states (in order), same action names, and the same T and r at every
// (state, action name): action order may differ.
void expect_same_mdp(const Mdp<Rational>& a, const Mdp<Rational>& b) {
  ASSERT_EQ(a.state_names, b.state_names);
  auto sorted = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  ASSERT_EQ(sorted(a.action_names), sorted(b.action_names));
  EXPECT_EQ(a.gamma, b.gamma);
  for (int s = 0; s < a.num_states(); ++s)
    for (int u = 0; u < a.num_actions(); ++u) {
      int v = action(b, a.action_names[static_cast<std::size_t>(u)]);
      ASSERT_EQ(a.available(s, u), b.available(s, v)) << s << " " << u;
      EXPECT_EQ(a.reward(s, u), b.reward(s, v)) << s << " " << u;
      for (int y = 0; y < a.num_states(); ++y)
        EXPECT_EQ(a.transition_probability(s, u, y), b.transition_probability(s, v, y)) << s << " " << u << " " << y;
    }
}

}  // namespace

// --- the number rule --------------------------------------------------------

TEST(NumberRule, SimplestFractionWithinTheSnap) {
  EXPECT_EQ(simplest_within(*parse_rational("0.3333333333333333"), Rational(1, 1000000000000)), Rational(1, 3));
  EXPECT_EQ(simplest_within(*parse_rational("3.333333333333333148e-01"), Rational(1, 1000000000000)), Rational(1, 3));
  EXPECT_EQ(simplest_within(*parse_rational("0.1"), Rational(1, 1000000000000)), Rational(1, 10));
  EXPECT_EQ(simplest_within(*parse_rational("0.14285714285714285"), Rational(1, 1000000000000)), Rational(1, 7));
  EXPECT_EQ(simplest_within(Rational(5, 2), Rational(1, 10)), Rational(5, 2));
  EXPECT_EQ(simplest_within(Rational(7, 3), Rational(1, 2)), Rational(2));
}

TEST(NumberRule, PrintedFloatsBecomeTheFractionsTheyPrint) {
  NumberRules rules;
  auto row = [](std::vector<std::string> texts) {
    std::vector<WrittenNumber> out;
    for (const auto& t : texts) out.push_back(*parse_written_number(t));
    return out;
  };
  auto third = exact_distribution(row({"0.3333333333333333", "0.3333333333333333", "0.3333333333333333"}), rules, "x");
  EXPECT_EQ(third, (std::vector<Rational>{Rational(1, 3), Rational(1, 3), Rational(1, 3)}));
  // Sums to exactly 1 as written but means thirds: snapped.
  EXPECT_EQ(exact_distribution(row({"0.3333333333333333", "0.3333333333333334", "0.3333333333333333"}), rules, "x"),
            (std::vector<Rational>{Rational(1, 3), Rational(1, 3), Rational(1, 3)}));
  EXPECT_EQ(exact_distribution(row({"0.1", "0.2", "0.7"}), rules, "x"),
            (std::vector<Rational>{Rational(1, 10), Rational(1, 5), Rational(7, 10)}));
  // Fractions are exact by intent: never snapped.
  EXPECT_EQ(exact_distribution(row({"1/1000000007", "1000000006/1000000007"}), rules, "x"),
            (std::vector<Rational>{Rational(1, 1000000007), Rational(1000000006, 1000000007)}));
  // Within 1e-9 of 1 but no snap helps: renormalised exactly.
  auto renormalised = exact_distribution(row({"0.5", "0.4999999999"}), rules, "x");
  Rational sum = Rational(1, 2) + Rational(4999999999, 10000000000);
  EXPECT_EQ(renormalised, (std::vector<Rational>{Rational(1, 2) / sum, Rational(4999999999, 10000000000) / sum}));
  // --snap 0: as written, renormalised.
  NumberRules exact{Rational(0), Rational(1, 1000000000)};
  Rational w = *parse_rational("0.3333333333333333");
  EXPECT_EQ(exact_distribution(row({"0.3333333333333333", "0.6666666666666666"}), exact, "x")[0],
            w / (w + *parse_rational("0.6666666666666666")));
  EXPECT_ERROR(exact_distribution(row({"0.5", "0.49"}), rules, "where"), "where", "sum to 99/100");
  EXPECT_ERROR(exact_distribution(row({"-0.5", "1.5"}), rules, "where"), "where", "negative");
}

// --- Gymnasium --------------------------------------------------------------

// 2 is entered with terminated = true: absorbing with reward 0 whatever P says.
// gamma = 1/2: V*(2) = 0; V*(1) = max(2, gamma V*(0)) = 2;
// V*(0) = max(gamma V*(1), 1/2 + gamma V*(0) / 2) = max(1, 2/3) = 1.
TEST(Gymnasium, TerminalStatesBecomeAbsorbing) {
  auto m = import_gymnasium(fixture("gym_terminal.json"), "gym_terminal.json", half).mdp;
  EXPECT_EQ(m.state_names, (std::vector<std::string>{"0", "1", "2"}));
  EXPECT_EQ(T(m, "0", "1", "2"), half);
  EXPECT_EQ(r(m, "0", "1"), half);  // 1/2 * 1 + 1/2 * 0
  EXPECT_EQ(r(m, "1", "0"), 2);
  for (const char* a : {"0", "1"}) {
    EXPECT_EQ(T(m, "2", a, "2"), 1);
    EXPECT_EQ(r(m, "2", a), 0);
  }
  expect_values(m, {Rational(1), Rational(2), Rational(0)});
}

// r(0,0) = 4/4 - 2/4 - 1/2 = 0 with the two entries to 1 merged (T = 1/2);
// r(1,1) = 3/4 * 10 - 1/4 * 6 = 6. gamma = 1/2, optimal 0 -> action 0,
// 1 -> action 1: V0 = (V0 + V1)/4, V1 = 6 + (3 V0 + V1)/8, so V0 = 8/3, V1 = 8.
TEST(Gymnasium, RewardsFoldedByExpectationAndDuplicatesMerged) {
  auto m = import_gymnasium(fixture("gym_rewards.json"), "gym_rewards.json", half).mdp;
  EXPECT_EQ(T(m, "0", "0", "1"), half);
  EXPECT_EQ(T(m, "0", "0", "0"), half);
  EXPECT_EQ(m.next(0, 0).size(), 2u);
  EXPECT_EQ(r(m, "0", "0"), 0);
  EXPECT_EQ(r(m, "1", "1"), 6);
  EXPECT_EQ(r(m, "1", "0"), -3);
  expect_values(m, {Rational(8, 3), Rational(8)});
}

// Action 1 is unavailable at 0 (empty list) and 1 (absent), 2 at 1, 0 at 2.
// gamma = 1/2: V0 = 1 + V1/2, V1 = V0/2, V2 = 1 + (V2 + V0)/4:
// V0 = 4/3, V1 = 2/3, V2 = 16/9 (alternatives: V2/2 = 8/9 at 0, V0/2 at 2).
TEST(Gymnasium, AbsentAndEmptyActionsAreUnavailable) {
  auto m = import_gymnasium(fixture("gym_unavailable.json"), "gym_unavailable.json", half).mdp;
  EXPECT_FALSE(available(m, "0", "1"));
  EXPECT_FALSE(available(m, "1", "1"));
  EXPECT_FALSE(available(m, "1", "2"));
  EXPECT_FALSE(available(m, "2", "0"));
  EXPECT_TRUE(available(m, "2", "1"));
  expect_values(m, {Rational(4, 3), Rational(2, 3), Rational(16, 9)});
}

TEST(Gymnasium, BadTablesNameTheEntry) {
  EXPECT_ERROR(import_gymnasium(R"({"0": {"0": [[0.5, 0, 0, false], [0.4, 0, 0, false]]}})", "t.json", half),
               "t.json: P.0.0", "sum to 9/10");
  EXPECT_ERROR(import_gymnasium(R"({"0": {"0": [[1.0, 7, 0, false]]}})", "t.json", half), "t.json: P.0.0[0]",
               "no entry in P");
  EXPECT_ERROR(
      import_gymnasium(R"({"0": {"0": [[0.5, 1, 0, true], [0.5, 1, 0, false]]}, "1": {"0": [[1, 1, 0, false]]}})",
                       "t.json", half),
      "t.json: P.0.0[1]", "terminated = false");
  EXPECT_ERROR(import_gymnasium(R"({"0": {"0": [[1.0, 0, "x", false]]}})", "t.json", half), "t.json: P.0.0[0]",
               "reward \"x\" is not a finite number");
  EXPECT_ERROR(import_gymnasium("{\"0\": {\n\"0\": [[1.0, 0, 0, false]]", "t.json", half), "t.json",
               "malformed JSON at line 2");
  EXPECT_ERROR(import_gymnasium(R"({"0": {"0": []}})", "t.json", half), "t.json: P.0", "no action");
}

// The behaviour policy {0: uniform, 1: action 0}; 2 is terminal and not in
// the table (it plays the lowest action). From every state, or from 1 only:
// 1 -> 2 -> 2, so the starts are {1, 2}, 1/2 each.
TEST(GymnasiumBehaviour, PolicyTableStartedWhereItReaches) {
  auto model = import_gymnasium(fixture("gym_terminal.json"), "gym_terminal.json", half);
  DataOptions options;
  auto all = with_policy(model, fixture("gym_terminal_policy.json"), "policy.json", options);
  auto starts = start_distribution(all.data);
  EXPECT_EQ(starts, (std::map<int, Rational>{{0, Rational(1, 3)}, {1, Rational(1, 3)}, {2, Rational(1, 3)}}));
  const auto& b = std::get<MarkovBehaviour<Rational>>(all.data.components[0].behaviour);
  EXPECT_EQ(b.steps[0].at_state[2], (ActionDistribution<Rational>{{0, Rational(1)}}));
  EXPECT_NO_THROW(check_imported(all));
  options.initial = {"1"};
  auto from_one = with_policy(model, fixture("gym_terminal_policy.json"), "policy.json", options);
  EXPECT_EQ(start_distribution(from_one.data), (std::map<int, Rational>{{1, half}, {2, half}}));
  EXPECT_ERROR(with_policy(model, R"({"0": {"2": 1}})", "p.json", options), "p.json: 0.2", "unknown action '2'");
  options.initial = {};
  EXPECT_ERROR(with_policy(model, R"({"1": {"0": 1}})", "p.json", options), "p.json", "says nothing at state '0'");
  auto gym = import_gymnasium(fixture("gym_unavailable.json"), "gym_unavailable.json", half);
  EXPECT_ERROR(with_policy(gym, R"({"1": {"1": 1}})", "p.json", options), "p.json: 1.1", "unavailable at state '1'");
}

// h = 2. Episode 1: 0 -0-> 1 -0-> 2, padded at terminal 2 with two steps:
// windows from 0, 1, 2. Episode 2 (step tuples): 0 -1-> 0 -1-> 2, padded:
// windows from 0, 0, 2. Starts 0: 3/6, 1: 1/6, 2: 2/6.
TEST(GymnasiumBehaviour, EpisodesPaddedAtTerminalStates) {
  auto model = import_gymnasium(fixture("gym_terminal.json"), "gym_terminal.json", half);
  DataOptions options;
  options.h = 2;
  auto instance = with_episodes(model, fixture("gym_terminal_episodes.json"), "episodes.json", options);
  EXPECT_EQ(start_distribution(instance.data),
            (std::map<int, Rational>{{0, Rational(1, 2)}, {1, Rational(1, 6)}, {2, Rational(1, 3)}}));
  EXPECT_NO_THROW(check_imported(instance));
  EXPECT_ERROR(with_episodes(model, R"([{"states": [0, 2], "actions": [0]}])", "e.json", options),
               "e.json: [0].actions[0]", "does not allow");
  EXPECT_ERROR(with_episodes(model, R"([[[0, 0, 0, 1], [0, 1, 0, 0]]])", "e.json", options), "e.json: [0][1][0]",
               "previous step ended in '1'");
}

// --- FrozenLake 4x4 ---------------------------------------------------------

namespace {

const char* frozen_lake[] = {"SFFF", "FHFH", "FFFH", "HFFG"};

// (row, col) after moving in direction a (0 left, 1 down, 2 right, 3 up), as Gymnasium's inc().
std::pair<int, int> move(int row, int col, int a) {
  if (a == 0) col = std::max(col - 1, 0);
  if (a == 1) row = std::min(row + 1, 3);
  if (a == 2) col = std::min(col + 1, 3);
  if (a == 3) row = std::max(row - 1, 0);
  return {row, col};
}
bool ends(int row, int col) { return frozen_lake[row][col] == 'H' || frozen_lake[row][col] == 'G'; }

// env.P of the slippery FrozenLake as json.dumps prints it: the intended
// direction and both perpendicular ones, each 1/3 (printed 0.3333333333333333).
std::string frozen_lake_table() {
  std::ostringstream out;
  out << "{";
  for (int s = 0; s < 16; ++s) {
    int row = s / 4, col = s % 4;
    out << (s ? ", " : "") << "\"" << s << "\": {";
    for (int a = 0; a < 4; ++a) {
      out << (a ? ", " : "") << "\"" << a << "\": [";
      if (ends(row, col)) {
        out << "[1.0, " << s << ", 0, true]";
      } else {
        int i = 0;
        for (int b : {(a + 3) % 4, a, (a + 1) % 4}) {
          auto [r2, c2] = move(row, col, b);
          out << (i++ ? ", " : "") << "[0.3333333333333333, " << r2 * 4 + c2 << ", "
              << (frozen_lake[r2][c2] == 'G' ? "1.0" : "0.0") << ", " << (ends(r2, c2) ? "true" : "false") << "]";
        }
      }
      out << "]";
    }
    out << "}";
  }
  return out.str() + "}";
}

// Value iteration on the map itself, in double.
std::vector<double> frozen_lake_values(double gamma) {
  std::vector<double> V(16, 0.0);
  for (int sweep = 0; sweep < 10000; ++sweep) {
    std::vector<double> next(16, 0.0);
    double change = 0;
    for (int s = 0; s < 16; ++s) {
      int row = s / 4, col = s % 4;
      if (ends(row, col)) continue;
      double best = -1;
      for (int a = 0; a < 4; ++a) {
        double q = 0;
        for (int b : {(a + 3) % 4, a, (a + 1) % 4}) {
          auto [r2, c2] = move(row, col, b);
          q += (frozen_lake[r2][c2] == 'G' ? 1.0 : 0.0) + gamma * (ends(r2, c2) ? 0.0 : V[r2 * 4 + c2]);
        }
        best = std::max(best, q / 3);
      }
      next[s] = best;
      change = std::max(change, std::fabs(best - V[s]));
    }
    V = next;
    if (change < 1e-15) break;
  }
  return V;
}

}  // namespace

TEST(FrozenLake, SlipperyFourByFourHasItsKnownValues) {
  auto model = import_gymnasium(frozen_lake_table(), "frozen_lake.json", Rational(9, 10));
  const auto& m = model.mdp;
  ASSERT_EQ(m.num_states(), 16);
  // Corner 0, action left: left and up stay (2/3), down goes to 4.
  EXPECT_EQ(T(m, "0", "0", "0"), Rational(2, 3));
  EXPECT_EQ(T(m, "0", "0", "4"), Rational(1, 3));
  // Next to the goal: any move that can slip into 15 earns 1/3.
  EXPECT_EQ(r(m, "14", "2"), Rational(1, 3));
  EXPECT_EQ(r(m, "14", "0"), 0);
  for (int hole : {5, 7, 11, 12, 15})
    for (int a = 0; a < 4; ++a) EXPECT_EQ(m.transition_probability(hole, a, hole), 1);
  auto V = optimal_values(m).V;
  auto reference = frozen_lake_values(0.9);
  for (int s = 0; s < 16; ++s) EXPECT_NEAR(to_double(V[static_cast<std::size_t>(s)]), reference[s], 1e-12) << s;
  // The values usually quoted for gamma = 0.9 (start 0.0689, next to the goal 0.6390).
  EXPECT_NEAR(to_double(V[0]), 0.0689, 5e-5);
  EXPECT_NEAR(to_double(V[14]), 0.6390, 5e-5);
  // And exactly: V* satisfies the Bellman optimality equation of the map's own
  // exact model (thirds), whose unique fixed point it therefore is.
  for (int s = 0; s < 16; ++s) {
    int row = s / 4, col = s % 4;
    Rational best = ends(row, col) ? Rational(0) : Rational(-1);
    if (!ends(row, col))
      for (int a = 0; a < 4; ++a) {
        Rational q(0);
        for (int b : {(a + 3) % 4, a, (a + 1) % 4}) {
          auto [r2, c2] = move(row, col, b);
          q += Rational(1, 3) *
               ((frozen_lake[r2][c2] == 'G' ? Rational(1) : Rational(0)) +
                Rational(9, 10) * (ends(r2, c2) ? Rational(0) : V[static_cast<std::size_t>(r2 * 4 + c2)]));
        }
        best = std::max(best, q);
      }
    EXPECT_EQ(V[static_cast<std::size_t>(s)], best) << s;
  }
  auto instance = with_uniform_behaviour(model, {2, 0, {"0"}, {}});
  EXPECT_NO_THROW(check_imported(instance));
  EXPECT_EQ(start_distribution(instance.data).size(), 16u);  // the uniform policy reaches every state from 0
}

// --- pymdptoolbox -----------------------------------------------------------

// State 2 absorbing; gamma = 1/2: V2 = 0, V1 = max(3, -1 + (V0 + V1)/4) = 3,
// V0 = max(V1 / 2, 1 + V0 / 2) = max(3/2, 2) = 2.
TEST(Mdptoolbox, TerminalStateFromJson) {
  auto m = import_mdptoolbox_json(fixture("mdptoolbox_terminal.json"), "t.json", half).mdp;
  EXPECT_EQ(m.state_names, (std::vector<std::string>{"0", "1", "2"}));
  EXPECT_EQ(T(m, "1", "1", "0"), half);
  EXPECT_EQ(r(m, "1", "1"), -1);
  expect_values(m, {Rational(2), Rational(3), Rational(0)});
}

// R[A][S][S']: r(low, wait) = 4/2 - 2/2 = 1, r(high, wait) = -1,
// r(low, work) = 1/2, r(high, work) = 8/4 = 2. gamma = 1/2, wait at low and
// work at high: V0 = 1 + (V0 + V1)/4, V1 = 2 + (V0 + 3 V1)/8: V0 = 18/7, V1 = 26/7.
TEST(Mdptoolbox, RewardsPerTransitionAndNames) {
  auto m = import_mdptoolbox_json(fixture("mdptoolbox_rewards.json"), "r.json", half).mdp;
  EXPECT_EQ(m.state_names, (std::vector<std::string>{"low", "high"}));
  EXPECT_EQ(r(m, "low", "wait"), 1);
  EXPECT_EQ(r(m, "high", "wait"), -1);
  EXPECT_EQ(r(m, "low", "work"), half);
  EXPECT_EQ(r(m, "high", "work"), 2);
  expect_values(m, {Rational(18, 7), Rational(26, 7)});
}

// All-zero rows: action 1 unavailable at 0, action 2 at 1. gamma = 1/2:
// V1 = 5 + V1/2 = 10, V0 = max(1 + V1/2, 2 + V0/2) = max(6, 4) = 6.
TEST(Mdptoolbox, ZeroRowsAreUnavailable) {
  auto m = import_mdptoolbox_json(fixture("mdptoolbox_unavailable.json"), "u.json", half).mdp;
  EXPECT_FALSE(available(m, "0", "1"));
  EXPECT_FALSE(available(m, "1", "2"));
  EXPECT_TRUE(available(m, "1", "1"));
  expect_values(m, {Rational(6), Rational(10)});
}

// numpy.savetxt thirds become exact: gamma = 1/2, V2 = 0, V1 = 1 + V1/2 = 2,
// V0 = 3 + (V0 + 2)/6, so V0 = 4 exactly.
TEST(Mdptoolbox, CsvMatricesOnePerAction) {
  auto m =
      import_mdptoolbox_csv({named("mdptoolbox_P0.csv"), named("mdptoolbox_P1.csv")}, {named("mdptoolbox_R.csv")}, half)
          .mdp;
  EXPECT_EQ(T(m, "0", "0", "1"), Rational(1, 3));
  EXPECT_EQ(r(m, "1", "0"), -1);
  expect_values(m, {Rational(4), Rational(2), Rational(0)});
  // R as one S x S matrix per action: r(s, a) = sum_s' P R.
  auto per_transition =
      import_mdptoolbox_csv({named("mdptoolbox_P0.csv"), named("mdptoolbox_P1.csv")},
                            {{"R0.csv", "3,6,9\n0,0,2\n0,0,0\n"}, {"R1.csv", "1,0,0\n0,-4,0\n0,0,0\n"}}, half)
          .mdp;
  EXPECT_EQ(r(per_transition, "0", "0"), 6);
  EXPECT_EQ(r(per_transition, "1", "1"), -4);
}

TEST(Mdptoolbox, BadArraysNameTheField) {
  EXPECT_ERROR(import_mdptoolbox_csv({{"P0.csv", "1,0\n0,abc\n"}}, {}, half), "P0.csv: line 2, field 2",
               "\"abc\" is not a finite number");
  EXPECT_ERROR(import_mdptoolbox_csv({{"P0.csv", "0.5,0.4\n0,1\n"}}, {}, half),
               "P0.csv: line 1, field 1 (row 0 of P[0])", "sum to 9/10");
  EXPECT_ERROR(import_mdptoolbox_csv({{"P0.csv", "1,0\n0,1,0\n"}}, {}, half), "P0.csv: line 2, field 1",
               "every P[a] is S x S");
  EXPECT_ERROR(import_mdptoolbox_json(R"({"P": [[[1, 0], [0, 1]]], "R": [[1, 2, 3]]})", "m.json", half), "m.json: R",
               "R has 1 rows");
  EXPECT_ERROR(import_mdptoolbox_json(R"({"P": [[[0, 0], [0, 1]]], "R": [[0], [0]]})", "m.json", half), "m.json: P",
               "state 0 has no available action");
  EXPECT_ERROR(
      import_mdptoolbox_json(R"({"P": [[[1, 0], [0, 1]], [[0, 0], [0, 1]]], "R": [[0, 2], [0, 0]]})", "m.json", half),
      "m.json: R[0][1]", "unavailable there");
}

// --- PRISM ------------------------------------------------------------------

// Rewards from .srew (per state): r(0, .) = 1, r(1, go) = 6; 2 has an
// unlabelled self-loop (action "0"). gamma = 1/2: V2 = 0, V1 = 6,
// V0 = max(1 + (6 + 0)/4, 1 + V0/2) = max(5/2, 2) = 5/2.
TEST(Prism, TerminalStateAndStateRewards) {
  auto model = import_prism(
      {named("prism_terminal.tra"), {}, named("prism_terminal.lab"), named("prism_terminal.srew"), {}}, half);
  const auto& m = model.mdp;
  EXPECT_EQ(m.action_names, (std::vector<std::string>{"go", "stay", "0"}));
  EXPECT_EQ(model.initial, (std::vector<int>{0}));
  EXPECT_TRUE(is_absorbing(m, 2));
  EXPECT_EQ(r(m, "0", "stay"), 1);
  expect_values(m, {Rational(5, 2), Rational(6), Rational(0)});
}

// r = state reward + transition reward: r(0, a) = 3, r(0, b) = -1,
// r(1, a) = -2 + 5/2 = 1/2; b is unavailable at 1. gamma = 1/2, a at 0:
// V1 = 1/2 + V0/2, V0 = 3 + (V0 + 3 V1)/8: V0 = 51/11, V1 = 31/11.
TEST(Prism, StateAndTransitionRewardsOutsideZeroOne) {
  auto m =
      import_prism({named("prism_rewards.tra"), {}, {}, named("prism_rewards.srew"), named("prism_rewards.trew")}, half)
          .mdp;
  EXPECT_EQ(r(m, "0", "a"), 3);
  EXPECT_EQ(r(m, "0", "b"), -1);
  EXPECT_EQ(r(m, "1", "a"), half);
  EXPECT_FALSE(available(m, "1", "b"));
  expect_values(m, {Rational(51, 11), Rational(31, 11)});
}

// Names from the .sta, per-state action sets, printed thirds, init {0, 2}.
// gamma = 1/2: V(0,1) = 1 + V(0,1)/2 = 2 (east), V(0,0) = V(0,1)/2 = 1
// (north), V(1,0) = -1/2 + V(0,0)/6 + V(1,0)/3 = -1/2.
TEST(Prism, StateNamesLabelsAndUnavailableActions) {
  auto model = import_prism({named("prism_unavailable.tra"),
                             named("prism_unavailable.sta"),
                             named("prism_unavailable.lab"),
                             named("prism_unavailable.srew"),
                             {}},
                            half);
  const auto& m = model.mdp;
  EXPECT_EQ(m.state_names, (std::vector<std::string>{"0,0", "0,1", "1,0"}));
  EXPECT_EQ(m.action_names, (std::vector<std::string>{"north", "east", "south", "west"}));
  EXPECT_EQ(model.initial, (std::vector<int>{0, 2}));
  EXPECT_FALSE(available(m, "1,0", "east"));
  EXPECT_FALSE(available(m, "0,0", "south"));
  EXPECT_EQ(T(m, "1,0", "west", "0,0"), Rational(1, 3));
  expect_values(m, {Rational(1), Rational(2), Rational(-1, 2)});
}

// Storm's dialect: "mdp" first, MRMC labels, a header-less .srew.
// gamma = 1/2: V1 = 2 + V1/2 = 4, V0 = max((7 V0 + 12)/20, 2) = 2.
TEST(Prism, StormDialect) {
  auto model = import_prism({named("storm_mdp.tra"), {}, named("storm_mdp.lab"), named("storm_mdp.srew"), {}}, half);
  EXPECT_EQ(model.initial, (std::vector<int>{0}));
  EXPECT_EQ(T(model.mdp, "0", "0", "1"), Rational(3, 10));
  expect_values(model.mdp, {Rational(2), Rational(4)});
}

TEST(Prism, BadFilesNameTheLine) {
  EXPECT_ERROR(import_prism({{"m.tra", "2 2 2\n0 0 1 1 a\n1 0 0 1 a\n0 1 0 1\n"}}, half), "m.tra: line 1",
               "the header says 2 choices and 2 transitions; the file has 3 and 3");
  EXPECT_ERROR(import_prism({{"m.tra", "2 1 1\n0 0 2 1\n"}}, half), "m.tra: line 2, field 3", "out of range");
  EXPECT_ERROR(import_prism({{"m.tra", "1 1 2\n0 0 0 0.5\n0 0 0 0.4\n"}}, half), "m.tra: line 2 (choice 0 of state 0)",
               "sum to 9/10");
  EXPECT_ERROR(import_prism({{"m.tra", "1 1 1\n0 0 0 1 a b c\n"}}, half), "m.tra: line 2", "got 7 fields");
  EXPECT_ERROR(import_prism({{"m.tra", "2 4\n0 1 1\n"}}, half), "m.tra: line 1", "Markov chain header");
  EXPECT_ERROR(import_prism({{"m.tra", "1 1 1\n0 0 0 1\n"}, {}, {}, {}, NamedText{"m.trew", "1 1 1\n0 0 1 5\n"}}, half),
               "m.trew: line 2, field 3", "out of range");
  EXPECT_ERROR(
      import_prism({{"m.tra", "1 1 1\n0 0 0 1\n"}, {}, NamedText{"m.lab", "x=\"init\"\n0: 0\n"}, {}, {}}, half),
      "m.lab: line 1, field 1", "label index \"x\" is not a whole number");
  EXPECT_ERROR(import_prism({{"m.tra", "1 1 1\n0 0 0 1\n"}, {}, {}, NamedText{"m.srew", "0 5\n"}, {}}, half),
               "m.srew: line 1, field 1", "differs from the .tra");
}

// A choice reward per successor is folded by expectation too.
TEST(Prism, TransitionRewardsPerSuccessorFoldByExpectation) {
  auto m = import_prism({{"m.tra", "2 2 3\n0 0 0 0.5\n0 0 1 0.5\n1 0 1 1\n"},
                         {},
                         {},
                         {},
                         NamedText{"m.trew", "2 2 2\n0 0 0 4\n0 0 1 -2\n"}},
                        half)
               .mdp;
  EXPECT_EQ(r(m, "0", "0"), 1);
}

// write_prism then import_prism gives the same MDP back.
TEST(PrismExport, RoundTrips) {
  auto check = [](const Mdp<Rational>& mdp, const std::vector<int>& initial) {
    auto text = write_prism(mdp, initial);
    PrismFiles files{{"x.tra", text.tra}, {}, NamedText{"x.lab", text.lab}, {}, {}};
    if (!text.sta.empty()) files.sta = NamedText{"x.sta", text.sta};
    if (!text.trew.empty()) files.trew = NamedText{"x.trew", text.trew};
    auto back = import_prism(files, mdp.gamma, NumberRules{Rational(0), Rational(0)});
    expect_same_mdp(mdp, back.mdp);
    EXPECT_EQ(back.initial, initial);
  };
  check(import_gymnasium(frozen_lake_table(), "f.json", Rational(9, 10)).mdp, {0});
  check(import_gymnasium(fixture("gym_rewards.json"), "r.json", half).mdp, {0, 1});
  check(import_gymnasium(fixture("gym_unavailable.json"), "u.json", half).mdp, {1});
  check(import_prism({named("prism_unavailable.tra"), named("prism_unavailable.sta"), {}, {}, {}}, half).mdp, {0});
  auto fork = read_instance_file(std::string(OLC_SOURCE_DIR) + "/examples/segments.json");
  check(fork.mdp, {0});
  // A hand-checked export: state names A, B, C need a .sta; 0.25 stays a decimal, 1/3 a fraction.
  auto m = make_mdp<Rational>({"A", "B"}, {"go"}, half);
  set_transition(m, 0, 0, 1, Rational(1, 3));
  set_transition(m, 0, 0, 0, Rational(2, 3));
  set_transition(m, 1, 0, 1, Rational(1));
  set_reward(m, 1, 0, Rational(-1, 4));
  auto text = write_prism(m, {0});
  EXPECT_EQ(text.tra, "2 2 3\n0 0 0 2/3 go\n0 0 1 1/3 go\n1 0 1 1 go\n");
  EXPECT_EQ(text.sta, "(v0)\n0:(A)\n1:(B)\n");
  EXPECT_EQ(text.trew, "2 2 1\n1 0 1 -0.25\n");
  EXPECT_EQ(text.lab, "0=\"init\" 1=\"deadlock\"\n0: 0\n");
  check(m, {0});
  auto spaced = make_mdp<Rational>({"a b"}, {"go"}, half);
  set_transition(spaced, 0, 0, 0, Rational(1));
  EXPECT_THROW(write_prism(spaced, {0}), std::invalid_argument);
}

// --- olc_import -------------------------------------------------------------

namespace {

struct Run {
  int exit_code;
  std::string out, err;
};

Run run_import(const std::string& args) {
  auto dir = std::filesystem::temp_directory_path() / ("olc_import_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string command =
      std::string(OLC_IMPORT_BINARY) + " " + args + " > " + (dir / "out").string() + " 2> " + (dir / "err").string();
  int status = std::system(command.c_str());
  return {WEXITSTATUS(status), read_text_file((dir / "out").string()), read_text_file((dir / "err").string())};
}

}  // namespace

TEST(OlcImport, WritesAnInstanceOlcCheckReads) {
  auto run = run_import("gymnasium " + fixture_path("gym_terminal.json") + " --gamma 0.5 --h 2 --episodes " +
                        fixture_path("gym_terminal_episodes.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto instance = read_instance_string(run.out);
  EXPECT_EQ(instance.mdp.gamma, half);
  EXPECT_EQ(instance.h, 2);
  EXPECT_EQ(start_distribution(instance.data).at(1), Rational(1, 6));
  // Standard input and output.
  auto piped = run_import("mdptoolbox - --gamma 1/2 -o - < " + fixture_path("mdptoolbox_unavailable.json"));
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  expect_values(read_instance_string(piped.out).mdp, {Rational(6), Rational(10)});
}

TEST(OlcImport, ExportsPrism) {
  auto prefix = (std::filesystem::temp_directory_path() / ("olc_import_prism_" + std::to_string(::getpid()))).string();
  auto run = run_import("olc " + std::string(OLC_SOURCE_DIR) + "/examples/segments.json --export-prism " + prefix);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  auto back = run_import("prism " + prefix + ".tra " + prefix + ".sta " + prefix + ".lab " + prefix +
                         ".trew --gamma 9/10 --h 2");
  ASSERT_EQ(back.exit_code, 0) << back.err;
  auto fork = read_instance_file(std::string(OLC_SOURCE_DIR) + "/examples/segments.json");
  expect_same_mdp(fork.mdp, read_instance_string(back.out).mdp);
}

TEST(OlcImport, BadInputIsOneLineExitTwo) {
  auto file =
      (std::filesystem::temp_directory_path() / ("olc_import_bad_" + std::to_string(::getpid()) + ".tra")).string();
  std::ofstream(file) << "2 1 1\n0 0 5 1\n";
  auto run = run_import("prism " + file + " --gamma 0.5");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "olc_import: " + file + ": line 2, field 3: state 5 is out of range (the model has 2 states, 0..1)\n");
  auto no_gamma = run_import("gymnasium " + fixture_path("gym_terminal.json"));
  EXPECT_EQ(no_gamma.exit_code, 2);
  EXPECT_NE(no_gamma.err.find("--gamma: is required"), std::string::npos) << no_gamma.err;
  auto missing = run_import("gymnasium /nonexistent.json --gamma 0.5");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "olc_import: /nonexistent.json: cannot open file\n");
  EXPECT_EQ(run_import("vowpal x --gamma 0.5").exit_code, 2);
}

TEST(OlcImport, HelpDocumentsEveryOption) {
  auto run = run_import("--help");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* option : {"gymnasium", "mdptoolbox", "prism", "--output", "--gamma", "--h", "--n", "--behaviour",
                             "--episodes", "--init", "--rewards", "--snap", "--export-prism", "--no-check"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

}  // namespace test_import
