// Exact solves of semi-MDPs (solvers/semi_mdp.hpp): policy evaluation by
// strongly connected components against a dense Gaussian elimination written
// here, and the exact optimum by warm-started policy iteration against the
// Bellman optimality equation, on random models whose component structure is
// known by construction.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <random>
#include <string>

#include "solvers/semi_mdp.hpp"

using namespace olc;

namespace test_exact_solve {
namespace {

enum class Shape { acyclic_chain, self_loops, several_cycles, one_component, without_options };
constexpr Shape all_shapes[] = {Shape::acyclic_chain, Shape::self_loops, Shape::several_cycles, Shape::one_component,
                                Shape::without_options};

struct Generated {
  SemiMdp<Rational> model;
  int cycles = 0;  // blocks of several states made strongly connected under every choice
};

// States fall into consecutive blocks; each option of a state of a block
// goes around the block's ring (when the block has several states) and to
// random states of later blocks (of any block for one_component), so the
// components under any choice are at least the blocks' rings.
Generated random_model(Shape shape, std::mt19937_64& rng) {
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int n = uniform(2, 10);
  std::vector<int> block_start;
  if (shape == Shape::one_component) {
    block_start = {0};
  } else if (shape == Shape::several_cycles || shape == Shape::without_options) {
    for (int s = 0; s < n; s += uniform(2, 4)) block_start.push_back(s);
  } else {
    for (int s = 0; s < n; ++s) block_start.push_back(s);
  }
  block_start.push_back(n);
  const Rational gamma = uniform(0, 1) ? Rational(9, 10) : Rational(3, 4);
  Generated out;
  out.model.options.resize(static_cast<std::size_t>(n));
  for (std::size_t b = 0; b + 1 < block_start.size(); ++b) {
    const int begin = block_start[b], end = block_start[b + 1];
    out.cycles += end - begin >= 2;
    for (int s = begin; s < end; ++s) {
      if (shape == Shape::without_options && s != begin && uniform(0, 2) == 0) continue;
      auto& options = out.model.options[static_cast<std::size_t>(s)];
      const int count = uniform(1, 3);
      for (int k = 0; k < count; ++k) {
        std::vector<int> targets;
        if (end - begin >= 2) targets.push_back(s + 1 < end ? s + 1 : begin);  // the block's ring
        if (shape == Shape::self_loops) targets.push_back(s);
        const int lowest = shape == Shape::one_component ? 0 : end;
        for (int j = uniform(0, 2); j > 0 && lowest < n; --j) targets.push_back(uniform(lowest, n - 1));
        if (targets.empty()) targets.push_back(s);  // the last state of a chain: an absorbing loop
        std::vector<int> weight;
        int total = 0;
        for (std::size_t i = 0; i < targets.size(); ++i) weight.push_back(uniform(1, 5)), total += weight.back();
        Option<Rational> o{Rational(uniform(-10, 10), uniform(1, 7)), uniform(0, 3) ? gamma : gamma * gamma, {}};
        for (std::size_t i = 0; i < targets.size(); ++i) o.next.push_back({targets[i], Rational(weight[i], total)});
        options.push_back(std::move(o));
      }
      if (uniform(0, 2) == 0) options.push_back(options[static_cast<std::size_t>(uniform(0, count - 1))]);  // a tie
    }
  }
  // States of a without_options block that lost their options break its ring:
  // count only the blocks still cyclic.
  if (shape == Shape::without_options) {
    out.cycles = 0;
    for (std::size_t b = 0; b + 1 < block_start.size(); ++b) {
      bool ring = block_start[b + 1] - block_start[b] >= 2;
      for (int s = block_start[b]; s < block_start[b + 1]; ++s)
        ring = ring && !out.model.options[static_cast<std::size_t>(s)].empty();
      out.cycles += ring;
    }
  }
  return out;
}

// Reference: (I - d P) V = r over every state by Gauss-Jordan elimination in
// Rational with the first non-zero pivot; a state without options has V = 0.
std::vector<Rational> reference_evaluation(const SemiMdp<Rational>& model, const std::vector<int>& choice) {
  const std::size_t n = model.options.size();
  std::vector<std::vector<Rational>> a(n, std::vector<Rational>(n + 1, Rational(0)));
  for (std::size_t s = 0; s < n; ++s) {
    a[s][s] = 1;
    if (model.options[s].empty()) continue;
    const auto& o = model.options[s][static_cast<std::size_t>(choice[s])];
    a[s][n] = o.reward;
    for (const auto& [t, p] : o.next) a[s][static_cast<std::size_t>(t)] -= o.discount * p;
  }
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    while (a[pivot][c] == 0) ++pivot;  // non-singular for discounts below 1
    std::swap(a[pivot], a[c]);
    for (std::size_t r = 0; r < n; ++r) {
      if (r == c || a[r][c] == 0) continue;
      const Rational factor = a[r][c] / a[c][c];
      for (std::size_t k = c; k <= n; ++k) a[r][k] -= factor * a[c][k];
    }
  }
  std::vector<Rational> value(n);
  for (std::size_t s = 0; s < n; ++s) value[s] = a[s][n] / a[s][s];
  return value;
}

Rational backup(const Option<Rational>& o, const std::vector<Rational>& value) {
  Rational sum(0);
  for (const auto& [t, p] : o.next) sum += p * value[static_cast<std::size_t>(t)];
  return o.reward + o.discount * sum;
}

// Bellman optimality exactly at every state, and the choice the first option
// attaining the value.
void expect_optimal(const SemiMdp<Rational>& model, const SemiMdpSolution<Rational>& solution, bool maximize,
                    const std::string& where) {
  ASSERT_EQ(solution.value.size(), model.options.size()) << where;
  for (std::size_t s = 0; s < model.options.size(); ++s) {
    const auto& options = model.options[s];
    if (options.empty()) {
      EXPECT_EQ(solution.value[s], 0) << where << " state " << s;
      continue;
    }
    Rational best = backup(options[0], solution.value);
    for (const auto& o : options) {
      const Rational q = backup(o, solution.value);
      if (maximize ? q > best : q < best) best = q;
    }
    EXPECT_EQ(solution.value[s], best) << where << " state " << s;
    int first = -1;
    for (std::size_t o = 0; o < options.size() && first < 0; ++o)
      if (backup(options[o], solution.value) == best) first = static_cast<int>(o);
    EXPECT_EQ(solution.choice[s], first) << where << " state " << s;
  }
}

// The units of work the run control counts while one evaluation runs, in a
// stage of its own ("an exact evaluation", left current for the caller).
std::uint64_t units_of_one_evaluation(const SemiMdp<Rational>& model, const std::vector<int>& choice) {
  std::uint64_t done = 0;
  RunControl::Sink sink;
  sink.update = [&](const std::string&, std::uint64_t units, std::uint64_t) { done = units; };
  sink.interval = RunControl::Clock::duration::zero();
  run_control().set_sink(sink);
  run_control().begin("an exact evaluation");
  evaluate_choice(model, choice);
  run_control().set_sink({});
  return done;
}

}  // namespace

TEST(ExactSolve, ComponentsAreMutualReachabilitySinksFirst) {
  std::mt19937_64 rng(11);
  int in_scope = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 9)(rng);
    std::vector<std::vector<int>> arcs(static_cast<std::size_t>(n));
    std::vector<std::vector<char>> reach(static_cast<std::size_t>(n), std::vector<char>(static_cast<std::size_t>(n)));
    for (int s = 0; s < n; ++s) {
      reach[static_cast<std::size_t>(s)][static_cast<std::size_t>(s)] = 1;
      for (int t = 0; t < n; ++t)
        if (std::uniform_int_distribution<int>(0, 5)(rng) == 0) {
          arcs[static_cast<std::size_t>(s)].push_back(t);
          reach[static_cast<std::size_t>(s)][static_cast<std::size_t>(t)] = 1;
        }
    }
    for (int k = 0; k < n; ++k)  // Warshall's transitive closure
      for (int s = 0; s < n; ++s)
        for (int t = 0; t < n; ++t)
          if (reach[static_cast<std::size_t>(s)][static_cast<std::size_t>(k)] &&
              reach[static_cast<std::size_t>(k)][static_cast<std::size_t>(t)])
            reach[static_cast<std::size_t>(s)][static_cast<std::size_t>(t)] = 1;
    const auto components = detail::components_sinks_first(arcs);
    std::vector<int> component_of(static_cast<std::size_t>(n), -1);
    for (std::size_t c = 0; c < components.size(); ++c)
      for (int s : components[c]) {
        EXPECT_EQ(component_of[static_cast<std::size_t>(s)], -1) << "state " << s << " listed twice";
        component_of[static_cast<std::size_t>(s)] = static_cast<int>(c);
      }
    bool several = false;
    for (int s = 0; s < n; ++s)
      for (int t = 0; t < n; ++t) {
        const bool mutual = reach[static_cast<std::size_t>(s)][static_cast<std::size_t>(t)] &&
                            reach[static_cast<std::size_t>(t)][static_cast<std::size_t>(s)];
        EXPECT_EQ(component_of[static_cast<std::size_t>(s)] == component_of[static_cast<std::size_t>(t)], mutual)
            << "trial " << trial << " states " << s << ", " << t;
        several = several || (mutual && s != t);
      }
    for (int s = 0; s < n; ++s)  // an arc never leads to a later component
      for (int t : arcs[static_cast<std::size_t>(s)])
        EXPECT_LE(component_of[static_cast<std::size_t>(t)], component_of[static_cast<std::size_t>(s)]);
    in_scope += several && components.size() >= 2;
  }
  EXPECT_GE(in_scope, 40);  // graphs with a cycle and more than one component
}

// A chain deeper than any call stack: the search is iterative.
TEST(ExactSolve, ComponentsOfADeepChain) {
  const int n = 300000;  // a recursive search would need tens of MB of stack
  std::vector<std::vector<int>> arcs(static_cast<std::size_t>(n));
  for (int s = 0; s + 1 < n; ++s) arcs[static_cast<std::size_t>(s)] = {s + 1};
  const auto components = detail::components_sinks_first(arcs);
  ASSERT_EQ(components.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(components.front(), std::vector<int>{n - 1});
  EXPECT_EQ(components.back(), std::vector<int>{0});
}

TEST(ExactSolve, ComponentWiseEvaluationEqualsDenseElimination) {
  std::mt19937_64 rng(5);
  std::map<Shape, int> in_scope;
  int with_cycles = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Shape shape = all_shapes[trial % 5];
    const auto generated = random_model(shape, rng);
    const auto& model = generated.model;
    std::vector<int> choice(model.options.size(), 0);
    for (std::size_t s = 0; s < choice.size(); ++s)
      if (!model.options[s].empty())
        choice[s] = std::uniform_int_distribution<int>(0, static_cast<int>(model.options[s].size()) - 1)(rng);
    EXPECT_EQ(evaluate_choice(model, choice), reference_evaluation(model, choice)) << "trial " << trial;
    ++in_scope[shape];
    with_cycles += generated.cycles >= 2;
  }
  for (Shape shape : all_shapes) EXPECT_GE(in_scope[shape], 80);
  EXPECT_GE(with_cycles, 40);  // several multi-state components in one model
}

TEST(ExactSolve, OptimumSatisfiesBellmanExactlyWithFirstMaximiser) {
  std::mt19937_64 rng(17);
  std::map<Shape, int> in_scope;
  int ties = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Shape shape = all_shapes[trial % 5];
    const auto model = random_model(shape, rng).model;
    for (bool maximize : {true, false}) {
      const auto solution = solve_semi_mdp(model, maximize);
      const std::string where = "trial " + std::to_string(trial) + (maximize ? " max" : " min");
      expect_optimal(model, solution, maximize, where);
      // The values are those of the policy chosen, by the reference solve.
      EXPECT_EQ(solution.value, reference_evaluation(model, solution.choice)) << where;
      EXPECT_EQ(solution.method,
                "policy iteration, warm-started by value iteration in double, SCC-wise sparse elimination");
      for (std::size_t s = 0; s < model.options.size(); ++s)
        for (std::size_t o = 1; o < model.options[s].size(); ++o)
          ties += static_cast<int>(o) > solution.choice[s] &&
                  backup(model.options[s][o], solution.value) == solution.value[s];
    }
    ++in_scope[shape];
  }
  for (Shape shape : all_shapes) EXPECT_GE(in_scope[shape], 60);
  EXPECT_GE(ties, 100);  // a later option attains the value too: the first one must be chosen
}

// A number no double holds: no warm start, the same exact optimum.
TEST(ExactSolve, WithoutDoubleWarmStart) {
  std::mt19937_64 rng(23);
  Rational tiny(1);
  for (int i = 0; i < 400; ++i) tiny /= 10;  // 10^-400 underflows in a double
  int in_scope = 0;
  for (int trial = 0; trial < 50; ++trial) {
    auto model = random_model(all_shapes[trial % 5], rng).model;
    model.options[0].push_back(model.options[0][0]);
    model.options[0].back().reward = tiny;
    for (bool maximize : {true, false}) {
      const auto solution = solve_semi_mdp(model, maximize);
      expect_optimal(model, solution, maximize, "trial " + std::to_string(trial));
      EXPECT_EQ(solution.method, "policy iteration from the first options, SCC-wise sparse elimination");
      in_scope += 1;
    }
  }
  EXPECT_GE(in_scope, 100);
}

// 300 states, one action, a chain of 100 three-state cycles with self-loops:
// 100 components of 3. Measured 80 to 150 ms (Release, a loaded 2-core
// machine; the dense LU over all 300 states took 3.2 s); the bound is 10x
// the slowest.
TEST(ExactSolve, ChainOfCyclesOf300StatesIsFast) {
  const int n = 300;
  SemiMdp<Rational> model;
  model.options.resize(n);
  for (int s = 0; s < n; ++s) {
    const int ring = s % 3 == 2 ? s - 2 : s + 1;
    Option<Rational> o{Rational(s % 7, 4), Rational(9, 10), {{ring, Rational(1, 2)}, {s, Rational(1, 4)}}};
    if (s + 3 < n)
      o.next.push_back({s + 3, Rational(1, 4)});
    else
      o.next[1].second += Rational(1, 4);
    model.options[static_cast<std::size_t>(s)].push_back(std::move(o));
  }
  const auto start = std::chrono::steady_clock::now();
  const auto solution = solve_semi_mdp(model, true);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  expect_optimal(model, solution, true, "chain of cycles");
  EXPECT_LT(seconds, 1.5);
}

// The run control hears of every solved component, so --timeout stops a long
// exact evaluation between components, naming the stage that was running.
TEST(ExactSolve, EvaluationTicksPerComponentAndStopsAtTheDeadline) {
  const int n = 50;  // a chain: 50 components of one state
  SemiMdp<Rational> model;
  model.options.resize(n);
  for (int s = 0; s < n; ++s)
    model.options[static_cast<std::size_t>(s)].push_back(
        {Rational(1), Rational(1, 2), {{s + 1 < n ? s + 1 : s, Rational(1)}}});
  const std::vector<int> choice(n, 0);
  EXPECT_EQ(units_of_one_evaluation(model, choice), static_cast<std::uint64_t>(n));
  run_control().set_deadline(RunControl::Clock::now() - std::chrono::seconds(1));
  try {
    evaluate_choice(model, choice);
    ADD_FAILURE() << "no TimeoutError past the deadline";
  } catch (const TimeoutError& e) {
    EXPECT_EQ(e.stage, "an exact evaluation");
  }
  run_control().set_deadline(std::nullopt);
}

// MPFR (50 digits) and double evaluate by the same elimination without
// pivoting. Against the exact values of the same models: the models have at
// most 10 states, rewards |r| <= 10 and discounts >= 9/16, so values are
// below 10 / (1 - 9/10) = 100, and rounding the model and the elimination
// (growth factor <= 2 on a diagonally dominant system) moves them by at most
// about n u 100 / (1 - d)^2 ~ 10 * 1e-16 * 100 * 100 = 1e-11 in double and
// 1e-44 in MPFR: the tolerances 1e-9 and 1e-40 leave a factor 100 and 10^4.
TEST(ExactSolve, FloatingEvaluationByTheSameEliminationIsAccurate) {
  Mpfr::default_precision(50);
  std::mt19937_64 rng(31);
  int in_scope = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto model = random_model(all_shapes[trial % 5], rng).model;
    std::vector<int> choice(model.options.size(), 0);
    for (std::size_t s = 0; s < choice.size(); ++s)
      if (!model.options[s].empty())
        choice[s] = std::uniform_int_distribution<int>(0, static_cast<int>(model.options[s].size()) - 1)(rng);
    SemiMdp<Mpfr> in_mpfr;
    SemiMdp<double> in_double;
    in_mpfr.options.resize(model.options.size());
    in_double.options.resize(model.options.size());
    for (std::size_t s = 0; s < model.options.size(); ++s)
      for (const auto& o : model.options[s]) {
        Option<Mpfr> m{from_rational<Mpfr>(o.reward), from_rational<Mpfr>(o.discount), {}};
        Option<double> d{from_rational<double>(o.reward), from_rational<double>(o.discount), {}};
        for (const auto& [t, p] : o.next) {
          m.next.push_back({t, from_rational<Mpfr>(p)});
          d.next.push_back({t, from_rational<double>(p)});
        }
        in_mpfr.options[s].push_back(std::move(m));
        in_double.options[s].push_back(std::move(d));
      }
    const auto exact = reference_evaluation(model, choice);
    const auto mpfr = evaluate_choice(in_mpfr, choice);
    const auto dbl = evaluate_choice(in_double, choice);
    for (std::size_t s = 0; s < exact.size(); ++s) {
      EXPECT_LT(abs(mpfr[s] - from_rational<Mpfr>(exact[s])), Mpfr("1e-40")) << "trial " << trial << " state " << s;
      EXPECT_NEAR(dbl[s], from_rational<double>(exact[s]), 1e-9) << "trial " << trial << " state " << s;
    }
    ++in_scope;
  }
  EXPECT_EQ(in_scope, 200);
}

// One component of 2000 states: a ring s -> s+1 with a jump to the last
// state from everywhere. A dense LU would store 4 * 10^6 rationals; the
// elimination in the states' order fills one column (the last row's). The
// exact values satisfy V = r + d P V at every state, checked here. Measured
// 0.23 s (Release, a loaded 2-core machine); the bound leaves room for a
// sanitizer build.
TEST(ExactSolve, RingOf2000StatesIsOneComponentSolvedSparsely) {
  const int n = 2000;
  SemiMdp<Rational> model;
  model.options.resize(n);
  for (int s = 0; s < n; ++s)
    model.options[static_cast<std::size_t>(s)].push_back(
        {Rational(s % 5, 3), Rational(9, 10), {{(s + 1) % n, Rational(2, 3)}, {n - 1, Rational(1, 3)}}});
  for (int s = n - 1; s < n; ++s) model.options[static_cast<std::size_t>(s)][0].next = {{0, Rational(1)}};
  std::vector<std::vector<int>> arcs(n);
  for (int s = 0; s < n; ++s)
    for (const auto& [t, p] : model.options[static_cast<std::size_t>(s)][0].next)
      arcs[static_cast<std::size_t>(s)].push_back(t);
  ASSERT_EQ(detail::components_sinks_first(arcs).size(), 1u);  // one strongly connected component
  const std::vector<int> choice(n, 0);
  const auto start = std::chrono::steady_clock::now();
  const auto value = evaluate_choice(model, choice);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (int s = 0; s < n; ++s)
    ASSERT_EQ(value[static_cast<std::size_t>(s)], backup(model.options[static_cast<std::size_t>(s)][0], value))
        << "state " << s;
  EXPECT_LT(seconds, 8.0);
}

// Every eliminated row ticks the run control (and each component once more),
// so a long elimination inside one component shows progress and stops at
// the deadline; past linear_solve_memory() it stops with LinearSolveLimitError.
TEST(ExactSolve, EliminationTicksPerRowAndStopsAtItsMemoryLimit) {
  const int n = 50;  // a ring: one component of 50 states
  SemiMdp<Rational> model;
  model.options.resize(n);
  for (int s = 0; s < n; ++s)
    model.options[static_cast<std::size_t>(s)].push_back(
        {Rational(s, 7), Rational(9, 10), {{(s + 1) % n, Rational(1, 3)}, {(s + 7) % n, Rational(2, 3)}}});
  const std::vector<int> choice(n, 0);
  EXPECT_EQ(units_of_one_evaluation(model, choice), static_cast<std::uint64_t>(n + 1));  // 50 rows, one component
  const auto value = evaluate_choice(model, choice);
  ASSERT_EQ(linear_solve_memory(), default_linear_solve_memory);
  set_linear_solve_memory(4096);  // a few dozen rationals
  try {
    evaluate_choice(model, choice);
    ADD_FAILURE() << "no LinearSolveLimitError at a 4096-byte limit";
  } catch (const LinearSolveLimitError& e) {
    EXPECT_NE(std::string(e.what()).find("component of 50 states"), std::string::npos) << e.what();
  }
  set_linear_solve_memory(default_linear_solve_memory);
  EXPECT_EQ(evaluate_choice(model, choice), value);
}

}  // namespace test_exact_solve
