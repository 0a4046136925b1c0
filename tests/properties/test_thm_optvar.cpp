// thm:optvar: V* - V-bullet <= thL/(1-gamma) + (thG + gamma^h min(thL, thG))/((1-gamma)(1-gamma^h))
// on supp(P_D*(s_t)), for D a mixture of D* (collected by an optimal policy)
// and components with local variability <= thL, D with global variability
// <= thG. Every hypothesis is the module's (properties/results/thm_optvar.hpp),
// computed on each instance: D* = the components flagged optimal.
//
// Findings (reports/errata/thm_optvar.md), each kept as a test:
//  1. Without coverage the statement fails with thL = thG = 0: D* need not
//     start where D's segments end, and Vhat+_ac there can be anything.
//  2. min(thL, thG) is wrong: the proof's step Vhat+_ac - V* <= thG/(1-gamma^h)
//     is the reverse of what it proved (V* - Vhat+_ac <= thG/(1-gamma^h)). The
//     flower with local variability thL at X~ (not min) attains
//     (thL + thG)/((1-gamma)(1-gamma^h)) - sigma, above the stated bound when
//     thL > thG; with D* at every state an excess remains when thL > thG/(1-gamma^h).
//  3. What holds, and the random suite asserts where the kernel finds the
//     coverage: V* - V-bullet <= (thL + thG)/((1-gamma)(1-gamma^h)).
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "constructions/thm_optvartight.hpp"
#include "support/optvar_checks.hpp"
#include "support/optvar_random.hpp"

using namespace olc;

namespace test_thm_optvar {
namespace {

constexpr int X = 0;

Rational theta_top(const Rational& g, int h) { return (g - power(g, h)) / (4 * (1 - g)); }

void expect_hypotheses(const test::OptvarMeasure& m) {
  EXPECT_TRUE(m.rewards_unit);
  EXPECT_TRUE(m.star_optimal()) << m.hypotheses.star_optimal.witness;
  EXPECT_FALSE(m.star_support.empty());
}

// Finding 1. X --0 (r 1)--> W, X --1 (r 1)--> Z; W --0 (r 1)--> W, W --1 (r 0)--> W;
// Z --* (r 1/2)--> Z. D* (optimal: 0 at X and W) starts at X only; D1 starts at
// W and plays 1 there; D2 plays 1 at X and 0 at Z. Every component is
// deterministic in a deterministic MDP: thL = thG = 0. But Vhat+_ac(W) = 0
// (only D1 starts there), so pi+_ac(X) = (1, 0) and V*(X) - V-bullet(X) = gamma/(2(1-gamma)).
}  // namespace

TEST(ThmOptvar, FailsWithoutCoverageAtZeroVariability) {
  const Rational g(9, 10);
  Instance<Rational> instance;
  instance.h = instance.n = 2;
  auto& mdp = instance.mdp = make_mdp<Rational>({"X", "W", "Z"}, {"0", "1"}, g);
  set_transition(mdp, 0, 0, 1, Rational(1));
  set_transition(mdp, 0, 1, 2, Rational(1));
  set_transition(mdp, 1, 0, 1, Rational(1));
  set_transition(mdp, 1, 1, 1, Rational(1));
  set_transition(mdp, 2, 0, 2, Rational(1));
  set_transition(mdp, 2, 1, 2, Rational(1));
  set_reward(mdp, 0, 0, Rational(1));
  set_reward(mdp, 0, 1, Rational(1));
  set_reward(mdp, 1, 0, Rational(1));
  set_reward(mdp, 2, 0, Rational(1, 2));
  set_reward(mdp, 2, 1, Rational(1, 2));
  auto component = [&](const char* name, std::vector<int> starts, std::vector<std::pair<int, int>> plays, bool opt) {
    Component<Rational> c;
    c.name = name;
    c.json_path = "data.components[" + std::to_string(instance.data.components.size()) + "]";
    c.weight = Rational(1, 3);
    for (int s : starts) c.start[s] = Rational(1, static_cast<int>(starts.size()));
    c.optimal = opt;
    MarkovBehaviour<Rational> b;
    b.steps.resize(1);
    b.steps[0].at_state.resize(3);
    for (auto [s, a] : plays) b.steps[0].at_state[static_cast<std::size_t>(s)] = {{a, Rational(1)}};
    c.behaviour = b;
    instance.data.components.push_back(c);
  };
  component("D*", {0}, {{0, 0}, {1, 0}}, true);
  component("D1", {1}, {{1, 1}}, false);
  component("D2", {0, 2}, {{0, 1}, {2, 0}}, false);
  auto m = test::measure_optvar(instance);
  expect_hypotheses(m);
  EXPECT_EQ(m.theta_local, 0);
  EXPECT_EQ(m.theta_global, 0);
  EXPECT_EQ(m.star_support, std::vector<int>{X});
  EXPECT_TRUE(m.bullet.exact_at(X));
  EXPECT_EQ(m.opt.V[X] - m.bullet.lo[X], g / (2 * (1 - g)));
  EXPECT_GT(m.opt.V[X] - m.bullet.lo[X], m.stated);  // the stated bound is 0
  EXPECT_EQ(m.stated, 0);
  EXPECT_FALSE(m.covered()) << "W (reached by D*'s segments) and Z (by pi-bullet) are not starts of D*";
}

// Finding 2, literal hypotheses: the flower with theta_far = thL.
TEST(ThmOptvar, MinIsWrongFlowerAttainsThetaLocalPlusGlobal) {
  int violated = 0, above_simplified = 0;
  Rational worst_ratio(0);
  for (int h : {2, 3, 4, 6})
    for (const Rational& g : {Rational(1, 3), Rational(1, 2), Rational(3, 5)})
      for (const Rational& fg : {Rational(1, 8), Rational(1, 2)}) {
        constructions::OptvarTightParameters<Rational> p;
        p.h = h;
        p.gamma = g;
        p.theta_local = theta_top(g, h) / 2;
        p.theta_global = fg * p.theta_local;
        p.c = 0;
        // sigma below the excess G (thL - thG) / ((1-G)(1-gamma)) over the stated bound.
        const Rational G = power(g, h);
        p.sigma =
            std::min(p.theta_global / (1 - g) / 10, G * (p.theta_local - p.theta_global) / ((1 - G) * (1 - g)) / 2);
        p.theta_far = p.theta_local;
        auto m = test::measure_optvar(constructions::thm_optvartight(p));
        SCOPED_TRACE("h=" + std::to_string(h));
        expect_hypotheses(m);
        EXPECT_EQ(m.theta_local, p.theta_local);
        EXPECT_EQ(m.theta_global, p.theta_global);
        const Rational gap = m.opt.V[X] - m.bullet.lo[X];
        EXPECT_TRUE(m.bullet.exact_at(X));
        EXPECT_EQ(gap, m.corrected - p.sigma);
        EXPECT_GT(gap, m.stated);
        ++violated;
        worst_ratio = std::max(worst_ratio, gap / m.stated);
        // The theorem's simplified form thL H + 2 thG H Hbar.
        const Rational H = 1 / (1 - g), Hbar = 1 / (1 - G);
        if (gap > p.theta_local * H + 2 * p.theta_global * H * Hbar) ++above_simplified;
      }
  std::cout << "[thm:optvar] flower with theta_far = thL: " << violated
            << " instances above the stated bound, largest actual/stated " << to_double(worst_ratio) << "; "
            << above_simplified << " also above thL H + 2 thG H Hbar\n";
  EXPECT_GT(above_simplified, 0);
}

// Finding 2 with D* at every state (coverage holds): still above the stated
// bound when thL > thG/(1-gamma^h), and below the corrected one.
TEST(ThmOptvar, MinIsWrongEvenWithFullCoverage) {
  Rational worst_ratio(0);
  int n = 0;
  for (int h : {2, 3, 4, 6})
    for (const Rational& g : {Rational(1, 3), Rational(1, 2), Rational(3, 5)}) {
      const Rational thL = theta_top(g, h) / 2, thG = thL * (1 - power(g, h)) / 8;
      // The excess over the stated bound is G (thL - thG/(1-G)) - slack - O(delta2).
      const Rational G = power(g, h);
      auto in = constructions::optvar_covered_counterexample(h, g, thL, thG, std::min(thG / 10, G * thL / 8), G / 1000);
      auto m = test::measure_optvar(constructions::thm_optvartight(in));
      SCOPED_TRACE("h=" + std::to_string(h));
      expect_hypotheses(m);
      EXPECT_EQ(m.theta_local, thL);
      EXPECT_EQ(m.theta_global, thG);
      EXPECT_EQ(m.star_support.size(), 5u);
      EXPECT_TRUE(m.covered()) << m.hypotheses.coverage.witness;
      EXPECT_TRUE(m.bullet.exact_at(X));
      const Rational gap = m.opt.V[X] - m.bullet.lo[X];
      EXPECT_GT(gap, m.stated);
      EXPECT_LE(gap, m.corrected);
      worst_ratio = std::max(worst_ratio, gap / m.stated);
      ++n;
    }
  std::cout << "[thm:optvar] covered counterexamples: " << n << ", largest actual/stated " << to_double(worst_ratio)
            << "\n";
}

namespace {

struct Tally {
  int instances = 0, in_scope = 0, stated_violations = 0, uncovered = 0, uncovered_corrected_violations = 0;
  double ratio_corrected = 0, ratio_stated = 0;
};

// One random instance: hypotheses computed; the corrected bound asserted
// where the coverage holds.
void check_random(const Instance<Rational>& instance, Tally& t, const std::string& where) {
  auto m = test::measure_optvar(instance);
  ++t.instances;
  ASSERT_TRUE(m.star_optimal()) << where << ": " << m.hypotheses.star_optimal.witness;
  ASSERT_TRUE(m.rewards_unit);
  if (!m.in_scope()) {  // optimality and the rewards asserted: what fails is the coverage
    EXPECT_FALSE(m.covered()) << where;
    ++t.uncovered;
    if (m.worst_gap > m.corrected) ++t.uncovered_corrected_violations;
    return;
  }
  ++t.in_scope;
  EXPECT_LE(m.worst_gap, m.corrected) << where;
  if (m.worst_gap > m.stated) ++t.stated_violations;
  if (m.corrected > 0) t.ratio_corrected = std::max(t.ratio_corrected, to_double(m.worst_gap / m.corrected));
  if (m.stated > 0) t.ratio_stated = std::max(t.ratio_stated, to_double(m.worst_gap / m.stated));
}

}  // namespace

TEST(ThmOptvar, RandomInstances) {
  Tally t;
  for (std::uint64_t seed = 1; seed <= 1300; ++seed)
    check_random(test::optvar_random_instance(seed, seed % 10 != 0), t, "seed " + std::to_string(seed));
  std::cout << "[thm:optvar] random: " << t.instances << " instances, " << t.in_scope << " in scope ("
            << 100.0 * t.in_scope / t.instances
            << "%); corrected bound holds on all in scope, largest actual/corrected " << t.ratio_corrected
            << "; stated bound exceeded on " << t.stated_violations << ", largest actual/stated " << t.ratio_stated
            << "; without coverage " << t.uncovered << " (" << t.uncovered_corrected_violations
            << " above the corrected bound)\n";
  EXPECT_GE(t.in_scope, 1000);
}

// Local search: mutate rewards, transition rows and D*'s share, keep a
// mutation when the instance stays in scope and actual/corrected grows.
TEST(ThmOptvar, HillClimbCorrectedBound) {
  double best_overall = 0;
  int evaluations = 0, in_scope = 0, climbs = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed * 104729);
    auto instance = test::optvar_random_instance(seed + 5000, true);
    auto score = [&](const Instance<Rational>& in) -> std::optional<double> {
      ++evaluations;
      try {
        auto m = test::measure_optvar(in);
        if (!m.in_scope()) return std::nullopt;
        ++in_scope;
        EXPECT_LE(m.worst_gap, m.corrected) << "hill-climb seed " << seed;
        return m.corrected > 0 ? to_double(m.worst_gap / m.corrected) : 0.0;
      } catch (const ChunkLimitError&) {
        return std::nullopt;
      }
    };
    auto current = score(instance);
    if (!current) continue;
    ++climbs;
    for (int step = 0; step < 25; ++step) {
      auto next = instance;
      auto& mdp = next.mdp;
      const int s = std::uniform_int_distribution<int>(0, mdp.num_states() - 1)(rng);
      const int a = std::uniform_int_distribution<int>(0, mdp.num_actions() - 1)(rng);
      switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
        case 0:
          set_reward(mdp, s, a, Rational(std::uniform_int_distribution<int>(0, 4)(rng), 4));
          break;
        case 1:
          mdp.transitions[mdp.index(s, a)].clear();
          for (const auto& [y, p] : random::random_distribution(rng, random::range(mdp.num_states()), 6))
            set_transition(mdp, s, a, y, p);
          break;
        default:
          break;
      }
      test::set_random_star(next, rng, true, Rational(std::uniform_int_distribution<int>(1, 3)(rng), 4));
      auto v = score(next);
      if (v && *v >= *current) instance = std::move(next), current = v;
    }
    best_overall = std::max(best_overall, *current);
  }
  std::cout << "[thm:optvar] hill-climb: " << climbs << " climbs, " << in_scope << " of " << evaluations
            << " evaluations in scope, largest actual/corrected " << best_overall << "\n";
  ::testing::Test::RecordProperty("largest_ratio", std::to_string(best_overall));
  EXPECT_GE(climbs, 8);
  EXPECT_GE(in_scope, 100);
  EXPECT_LE(best_overall, 1.0);
}

// The tightness construction with its internals varied independently of the
// paper's formulas (and D* at every state, so that the coverage holds):
// whatever the kernel computes for thL, thG, the corrected bound holds.
TEST(ThmOptvar, PerturbedConstructionsRespectCorrectedBound) {
  int n = 0;
  double best = 0;
  for (int h : {2, 3, 4}) {
    const Rational g(1, 2);
    const Rational thL = theta_top(g, h) / 2, thG = thL / 4;
    auto base = constructions::optvar_covered_counterexample(h, g, thL, thG, thG / 10, Rational(1, 1000));
    for (const Rational& f : {Rational(1, 2), Rational(9, 10), Rational(11, 10), Rational(3, 2)})
      for (int which = 0; which < 8; ++which) {
        auto in = base;
        switch (which) {
          case 0:
            in.c1 *= f;
            break;
          case 1:
            in.c2 *= f;
            break;
          case 2:
            in.c3 *= f;
            break;
          case 3:
            in.c4 *= f;
            break;
          case 4:
            in.delta2 = std::min(in.delta2 * f * 100, Rational(1, 2));
            break;
          case 5:
            in.varsigma = in.varsigma * f > 1 ? in.varsigma : in.varsigma * f;
            break;
          case 6:
            in.delta = in.delta * f;
            break;
          default:
            in.alpha = in.alpha * f;
            break;
        }
        auto m = test::measure_optvar(constructions::thm_optvartight(in));
        if (!m.in_scope()) continue;
        ++n;
        EXPECT_LE(m.worst_gap, m.corrected) << "h=" << h << " internal " << which << " x" << f;
        if (m.corrected > 0) best = std::max(best, to_double(m.worst_gap / m.corrected));
      }
  }
  std::cout << "[thm:optvar] perturbed constructions in scope: " << n << ", largest actual/corrected " << best << "\n";
  EXPECT_GT(n, 40);
}

}  // namespace test_thm_optvar
