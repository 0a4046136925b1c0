// The analysis of the states the data reaches (mdp/reachable.hpp,
// analyse_reached): padding an instance with states the data never reaches
// changes no value at the original states and no row of the theorem panel.
#include <gtest/gtest.h>

#include <chrono>
#include <random>

#include "mdp/json_io.hpp"
#include "properties/analysis.hpp"
#include "support/random_instances.hpp"

using namespace olc;

namespace test_reachable {
namespace {

// `instance` with `extra` more states "<prefix>0", ...: the original states keep
// their transitions (so none leads to a new state); `fill(mdp, first)` sets
// the new states' transitions and rewards (first: the index of "<prefix>0").
template <class Fill>
Instance<Rational> padded(const Instance<Rational>& instance, int extra, Fill fill, const std::string& prefix = "pad") {
  const auto& mdp = instance.mdp;
  const int n = mdp.num_states();
  auto names = mdp.state_names;
  for (int i = 0; i < extra; ++i) names.push_back(prefix + std::to_string(i));
  Instance<Rational> out = instance;
  out.mdp = make_mdp<Rational>(names, mdp.action_names, mdp.gamma);
  if (!mdp.terminal.empty()) {
    out.mdp.terminal = mdp.terminal;
    out.mdp.terminal.resize(names.size(), 0);
  }
  for (int s = 0; s < n; ++s)
    for (int a = 0; a < mdp.num_actions(); ++a) {
      set_reward(out.mdp, s, a, mdp.reward(s, a));
      for (const auto& t : mdp.next(s, a)) set_transition(out.mdp, s, a, t.next, t.probability);
    }
  // Behaviours indexed by state say nothing at the new states.
  for (auto& c : out.data.components) {
    if (auto* m = std::get_if<MarkovBehaviour<Rational>>(&c.behaviour))
      for (auto& step : m->steps) step.at_state.resize(names.size());
    if (auto* o = std::get_if<OpenLoopBehaviour<Rational>>(&c.behaviour)) o->chunks_at.resize(names.size());
  }
  fill(out.mdp, n);
  return out;
}

// The reference closure: the data's states (every start state, every state
// of a segment), then repeated relaxation over every state, action and
// successor until nothing changes.
std::vector<int> brute_force_closure(const Instance<Rational>& instance) {
  const auto& mdp = instance.mdp;
  std::vector<char> in(static_cast<std::size_t>(mdp.num_states()), 0);
  for (const auto* data : {&instance.data, instance.data_star ? &*instance.data_star : nullptr}) {
    if (!data) continue;
    for (const auto& c : data->components) {
      for (const auto& [s, p] : c.start) in[static_cast<std::size_t>(s)] = 1;
      if (const auto* e = std::get_if<EmpiricalBehaviour<Rational>>(&c.behaviour))
        for (const auto& segment : e->segments)
          for (int s : segment.states) in[static_cast<std::size_t>(s)] = 1;
    }
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (int s = 0; s < mdp.num_states(); ++s)
      for (int a = 0; a < mdp.num_actions() && in[static_cast<std::size_t>(s)]; ++a)
        for (const auto& t : mdp.next(s, a))
          if (t.probability > 0 && !in[static_cast<std::size_t>(t.next)])
            in[static_cast<std::size_t>(t.next)] = 1, changed = true;
  }
  std::vector<int> out;
  for (int s = 0; s < mdp.num_states(); ++s)
    if (in[static_cast<std::size_t>(s)]) out.push_back(s);
  return out;
}

template <class Map>
auto value_at(const Map& m, int s) {
  auto it = m.find(s);
  return it == m.end() ? std::optional<typename Map::mapped_type>() : std::optional(it->second);
}

// Every per-state quantity of `r` at the whole instance's state `s` equals
// that of `e` (an analysis of an instance with the same names) at `t`.
void expect_same_at_state(const ReachedAnalysis<Rational>& r, int s, const Analysis<Rational>& e, int t) {
  const auto& a = r.analysis;
  const int u = r.analysed(s);
  ASSERT_GE(u, 0);
  const auto U = static_cast<std::size_t>(u), T = static_cast<std::size_t>(t);
  const auto& mdp = a.instance->mdp;
  SCOPED_TRACE("state " + mdp.state_names[U]);
  EXPECT_EQ(mdp.state_names[U], e.instance->mdp.state_names[T]);
  EXPECT_EQ(a.optimal.V[U], e.optimal.V[T]);
  for (int b = 0; b < mdp.num_actions(); ++b)
    EXPECT_EQ(a.optimal.Q[mdp.index(u, b)], e.optimal.Q[e.instance->mdp.index(t, b)]);
  EXPECT_EQ(a.optimal.greedy[U], e.optimal.greedy[T]);
  EXPECT_EQ(value_at(a.vhat_ac, u), value_at(e.vhat_ac, t));
  using Executed = const ExecutedValue<Rational>*;
  const std::pair<Executed, Executed> executed[] = {{&a.v_ac, &e.v_ac},
                                                    {&a.v_plus_ac, &e.v_plus_ac},
                                                    {&a.v_bullet, &e.v_bullet},
                                                    {&a.v_plus_n, &e.v_plus_n},
                                                    {&a.v_tilde_ac, &e.v_tilde_ac}};
  for (const auto& [x, y] : executed) {
    ASSERT_EQ(x->lo.empty(), y->lo.empty());
    if (x->lo.empty()) continue;
    EXPECT_EQ(x->lo[U], y->lo[T]);
    EXPECT_EQ(x->hi[U], y->hi[T]);
  }
  EXPECT_EQ(value_at(a.fixed_point.V, u), value_at(e.fixed_point.V, t));
  EXPECT_EQ(value_at(a.fixed_point.best, u), value_at(e.fixed_point.best, t));
  EXPECT_EQ(value_at(a.nstep.V, u), value_at(e.nstep.V, t));
  ASSERT_EQ(a.v_star_ac.V.empty(), e.v_star_ac.V.empty());
  if (!a.v_star_ac.V.empty()) {
    EXPECT_EQ(a.v_star_ac.V[U], e.v_star_ac.V[T]);
  }
  EXPECT_EQ(a.shortcuts.per_state[U], e.shortcuts.per_state[T]);
  const auto x = value_at(a.olc.per_state, u), y = value_at(e.olc.per_state, t);
  ASSERT_EQ(x.has_value(), y.has_value());
  if (x) {
    EXPECT_EQ(x->weak_eps, y->weak_eps);
    EXPECT_EQ(x->weak_step, y->weak_step);
    EXPECT_EQ(x->strong_eps, y->strong_eps);
    EXPECT_EQ(x->strong_step, y->strong_step);
    EXPECT_EQ(x->strong_chunk, y->strong_chunk);
  }
}

// Every row of the panel: verdict, hypotheses, and each check's bound,
// actual and witness (by name: the two instances number states apart).
void expect_same_panel(const Analysis<Rational>& a, const Analysis<Rational>& e) {
  EXPECT_EQ(a.not_evaluated, e.not_evaluated);
  EXPECT_EQ(a.determinism.eps, e.determinism.eps);
  EXPECT_EQ(a.shortcuts.theta, e.shortcuts.theta);
  ASSERT_EQ(a.theorems.size(), e.theorems.size());
  auto name = [](const Analysis<Rational>& x, int s) {
    return s < 0 ? std::string("-") : x.instance->mdp.state_names[static_cast<std::size_t>(s)];
  };
  for (std::size_t i = 0; i < a.theorems.size(); ++i) {
    const auto &x = a.theorems[i], &y = e.theorems[i];
    SCOPED_TRACE(x.label);
    EXPECT_EQ(x.label, y.label);
    EXPECT_EQ(x.verdict, y.verdict);
    EXPECT_EQ(x.hypotheses_hold, y.hypotheses_hold);
    EXPECT_EQ(x.not_evaluated, y.not_evaluated);
    EXPECT_EQ(x.note, y.note);
    ASSERT_EQ(x.hypotheses.size(), y.hypotheses.size());
    for (std::size_t j = 0; j < x.hypotheses.size(); ++j) {
      EXPECT_EQ(x.hypotheses[j].holds, y.hypotheses[j].holds);
      EXPECT_EQ(x.hypotheses[j].constant, y.hypotheses[j].constant);
      EXPECT_EQ(x.hypotheses[j].witness, y.hypotheses[j].witness);
    }
    ASSERT_EQ(x.checks.size(), y.checks.size());
    for (std::size_t j = 0; j < x.checks.size(); ++j) {
      EXPECT_EQ(x.checks[j].bound, y.checks[j].bound);
      EXPECT_EQ(x.checks[j].actual.lo, y.checks[j].actual.lo);
      EXPECT_EQ(x.checks[j].actual.hi, y.checks[j].actual.hi);
      EXPECT_EQ(x.checks[j].verdict, y.checks[j].verdict);
      EXPECT_EQ(name(a, x.checks[j].witness), name(e, y.checks[j].witness));
    }
  }
}

// Random padding: transitions among the new states and into the original
// ones, rewards in [-1, 2] (outside the paper's [0, 1], so that a reward
// scale taken over the new states would change every bound).
auto random_padding(std::mt19937_64& rng) {
  return [&rng](Mdp<Rational>& mdp, int first) {
    for (int s = first; s < mdp.num_states(); ++s)
      for (int a = 0; a < mdp.num_actions(); ++a) {
        for (const auto& [t, p] : test::random_distribution(rng, test::range(mdp.num_states()), 6))
          set_transition(mdp, s, a, t, p);
        set_reward(mdp, s, a, Rational(std::uniform_int_distribution<int>(-4, 8)(rng), 4));
      }
  };
}

}  // namespace

// (b) The closure against the brute-force one on sparse random MDPs (1 or 2
// successors per available action, some actions unavailable) whose data
// start at 1 or 2 states, with an explicit segment in half of them.
TEST(Reachable, ClosureIsTheBruteForceOne) {
  int proper = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    const int S = uniform(3, 12), A = uniform(1, 3);
    std::vector<std::string> states, actions;
    for (int s = 0; s < S; ++s) states.push_back("s" + std::to_string(s));
    for (int a = 0; a < A; ++a) actions.push_back("a" + std::to_string(a));
    Instance<Rational> instance;
    instance.mdp = make_mdp<Rational>(states, actions, Rational(1, 2));
    for (int s = 0; s < S; ++s)
      for (int a = 0; a < A; ++a)
        if (uniform(0, 2) != 0)
          for (const auto& [t, p] : test::random_distribution(rng, test::range(S), 2))
            set_transition(instance.mdp, s, a, t, p);
    Component<Rational> c;
    c.weight = 1;
    for (int i = uniform(1, 2); i > 0; --i) c.start[uniform(0, S - 1)] = 1;
    EmpiricalBehaviour<Rational> e;
    if (seed % 2 == 0) e.segments.push_back({{c.start.begin()->first, uniform(0, S - 1)}, {0}, Rational(1)});
    c.behaviour = e;
    instance.data.components.push_back(c);
    const auto closure = brute_force_closure(instance);
    EXPECT_EQ(data_closure(instance), closure) << "seed " << seed;
    if (closure.size() > c.start.size() + 1 && static_cast<int>(closure.size()) < S) ++proper;
  }
  // Closures that follow transitions and still leave states out.
  EXPECT_GE(proper, 50);
}

// (a) and (b): random instances padded with 1 to 4 states; half of them
// already have 1 to 3 states the data never reaches ("hidden", padded the
// same way), so that the closure is a proper subset of the original states.
TEST(Reachable, PaddingChangesNoValueAndNoPanelRow) {
  int compared = 0, whole_closure = 0, partial_closure = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed * 7919);
    auto original = test::random_instance(seed);
    if (seed % 2 == 0)
      original = padded(original, std::uniform_int_distribution<int>(1, 3)(rng), random_padding(rng), "hidden");
    const int n = original.mdp.num_states();
    const int extra = std::uniform_int_distribution<int>(1, 4)(rng);
    const auto pad = padded(original, extra, random_padding(rng));
    const auto closure = brute_force_closure(pad);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_EQ(data_closure(pad), closure);
    ASSERT_EQ(data_closure(original), brute_force_closure(original));
    for (int s : closure) ASSERT_LT(s, n) << "a new state reached";
    // Today's analysis of the original: every state, reached or not.
    const auto today = analyse_instance(original);
    const auto r = analyse_reached(pad, data_closure(pad));
    EXPECT_EQ(r.not_reached(), pad.mdp.num_states() - static_cast<int>(closure.size()));
    for (int s : closure) expect_same_at_state(r, s, today, s);
    // The panel is today's where the data reaches every original state; else
    // that of the reached analysis of the original (MDP-wide constants such
    // as theta_h are then the closure's: docs/report-format.md).
    if (static_cast<int>(closure.size()) == n) {
      expect_same_panel(r.analysis, today);
      ++whole_closure;
    } else {
      expect_same_panel(r.analysis, analyse_reached(original, data_closure(original)).analysis);
      ++partial_closure;
    }
    ++compared;
  }
  EXPECT_EQ(compared, 60);
  EXPECT_GE(whole_closure, 25);
  EXPECT_GE(partial_closure, 25);
}

namespace {

// segments.json with a cycle of `length` new states, one action (u), rewards
// 1/7 and 1/3 in turn: none of its states is reached from the data.
Instance<Rational> segments_with_cycle(int length) {
  const auto original = read_instance_file(std::string(OLC_SOURCE_DIR) + "/examples/segments.json");
  return padded(original, length, [length](Mdp<Rational>& mdp, int first) {
    for (int i = 0; i < length; ++i) {
      set_transition(mdp, first + i, 0, first + (i + 1) % length, Rational(1));
      set_reward(mdp, first + i, 0, i % 2 ? Rational(1, 3) : Rational(1, 7));
    }
  });
}

}  // namespace

// (c) The cycle of 300 unreached states costs nothing in exact mode. Its
// whole analysis took 72 s (olc_check --scalar exact, before the analysis was
// restricted to the closure); the reached analysis measured 2 to 7 ms here
// (2 cores at load 4). The bound, 5 s, is far below the old cost and far above
// the new one even under the sanitizers or a loaded CI machine.
TEST(Reachable, ThreeHundredUnreachedStatesCostNothing) {
  const auto pad = segments_with_cycle(300);
  const auto start = std::chrono::steady_clock::now();
  const auto r = analyse_reached(pad, data_closure(pad));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.not_reached(), 300);
  EXPECT_EQ(r.analysis.instance->mdp.num_states(), 3);
  EXPECT_LT(seconds, 5.0);
  const auto original = read_instance_file(std::string(OLC_SOURCE_DIR) + "/examples/segments.json");
  const auto today = analyse_instance(original);
  for (int s = 0; s < 3; ++s) expect_same_at_state(r, s, today, s);
  expect_same_panel(r.analysis, today);
}

// (d) Every state analysed (--all-states): the cycle's values exist, and are
// the closed form V(pad_i) = (r_i + gamma r_{i+1}) / (1 - gamma^2) of an even
// cycle with rewards 1/7, 1/3 in turn; the original states are as before.
TEST(Reachable, AllStatesAnalysesTheUnreachedStatesToo) {
  const auto pad = segments_with_cycle(6);
  const auto r = analyse_reached(pad, std::nullopt);
  EXPECT_TRUE(r.every_state());
  EXPECT_EQ(r.not_reached(), 0);
  EXPECT_EQ(r.analysis.instance, &pad);
  const Rational gamma = pad.mdp.gamma, even = Rational(1, 7), odd = Rational(1, 3);
  for (int i = 0; i < 6; ++i) {
    const auto& [here, next] = i % 2 ? std::pair{odd, even} : std::pair{even, odd};
    EXPECT_EQ(r.analysis.optimal.V[static_cast<std::size_t>(3 + i)], (here + gamma * next) / (1 - gamma * gamma));
  }
  const auto every = analyse_reached(pad, brute_force_closure(pad));
  EXPECT_EQ(every.not_reached(), 6);
  const auto whole = analyse_reached(pad, std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8});
  EXPECT_TRUE(whole.every_state());
  for (int s = 0; s < 3; ++s) expect_same_at_state(every, s, r.analysis, s);
}

}  // namespace test_reachable
