// corollary:vb: if D* is collected by an optimal policy and is weakly
// eps_h-OLC (rewards in [0, 1]), then for s_t in supp(P_D*(s_t)),
// V* - V*_ac <= V* - V~_ac <= gamma eps_h / ((1-gamma)(1-(1-eps_h)gamma^h)).
// "Optimal" is computed: every action D* plays where it goes is greedy for V*.
// V~_ac is checked at its worst end (the proof allows any action where blind
// execution leaves supp(P_D*(s_t))).
#include <gtest/gtest.h>

#include <limits>

#include "constructions/corollary_vbtight.hpp"
#include "constructions/prop_comparetight.hpp"
#include "constructions/thm_bcvbiastight.hpp"
#include "constructions/thm_lottery.hpp"
#include "properties/bounds.hpp"
#include "properties/olc.hpp"
#include "solvers/chunk_values.hpp"
#include "support/value_bias.hpp"
#include "support/value_bias_search.hpp"

using namespace olc;

namespace test_corollary_vb {
namespace {

struct Outcome {
  Rational gap, bound;  // max over supp of V* - V~_ac (worst end), the bound
  double ratio;
};

// D* is instance.data. Hypotheses computed; nullopt when out of scope.
std::optional<Outcome> check(const Instance<Rational>& instance, const std::string& where) {
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  const auto& star = instance.data;
  if (!test::rewards_in_unit_interval(mdp)) return std::nullopt;
  auto opt = optimal_values(mdp);
  if (!test::optimality_violation(mdp, star, h, opt.greedy).empty()) return std::nullopt;
  check_support_closed(mdp, star, h);
  auto olc = open_loop_consistency(mdp, star, h, {false});
  auto vhat = behaviour_chunk_value(mdp, star, h);
  auto cloned = cloned_chunk_policy_value(mdp, star, h);
  auto star_ac = optimal_chunk_value(mdp, h);
  Outcome out{Rational(0), bounds::corollary_vb(mdp.gamma, h, olc.weak_eps), 0};
  for (const auto& [s, v] : vhat) {
    const auto i = static_cast<std::size_t>(s);
    EXPECT_EQ(v, opt.V[i]) << where << ": Vhat_ac on optimal data is V* (proof:vb)";
    EXPECT_GE(opt.V[i], star_ac.V[i]) << where;
    EXPECT_GE(star_ac.V[i], cloned.hi[i]) << where;  // V* - V*_ac <= V* - V~_ac at either end
    out.gap = std::max(out.gap, opt.V[i] - cloned.lo[i]);
  }
  EXPECT_LE(out.gap, out.bound) << where << ": eps_h " << to_text(olc.weak_eps) << "\n"
                                << write_instance_json(instance);
  out.ratio =
      out.bound == 0 ? (out.gap == 0 ? 0.0 : std::numeric_limits<double>::infinity()) : to_double(out.gap / out.bound);
  return out;
}

// A random MDP made to have ties (an action b at s gets the reward that puts
// Q*(s,b) on V*(s), when that reward is in [0, 1]: V* is unchanged), and
// data restricted to the greedy actions: stochastic optimal behaviour,
// stationary, step-indexed, mixed (open-loop components become stationary).
Instance<Rational> optimal_data_instance(std::uint64_t seed) {
  auto instance = test::steered_instance(seed);
  auto& mdp = instance.mdp;
  std::mt19937_64 rng(seed + 99991);
  auto opt = optimal_values(mdp);
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int b = 0; b < mdp.num_actions(); ++b) {
      if (rng() % 3 == 0) continue;
      Rational r = opt.V[s];
      for (const auto& t : mdp.next(s, b)) r -= mdp.gamma * t.probability * opt.V[t.next];
      if (r >= 0 && r <= 1) set_reward(mdp, s, b, r);
    }
  opt = optimal_values(mdp);
  for (auto& c : instance.data.components)
    if (!std::holds_alternative<MarkovBehaviour<Rational>>(c.behaviour)) {
      MarkovBehaviour<Rational> b;
      b.steps.resize(1);
      b.steps[0].at_state.resize(mdp.num_states());
      for (int s = 0; s < mdp.num_states(); ++s)
        for (const auto& [a, p] : test::random_distribution(rng, opt.greedy[s], 6))
          b.steps[0].at_state[s].push_back({a, p});
      c.behaviour = std::move(b);
      c.open_loop = false;
    }
  test::restrict_to_greedy(instance, opt.greedy);
  for (auto& c : instance.data.components) c.optimal = true;
  return instance;
}

TEST(VbBound, HoldsOnSeededRandomOptimalData) {
  test::RatioRecord record{"corollary:vb random"};
  int stochastic = 0;
  for (std::uint64_t seed = 1; seed <= 1100; ++seed) {
    auto instance = optimal_data_instance(seed);
    ++record.seen;
    auto out = check(instance, "seed " + std::to_string(seed));
    if (!out) continue;
    ++record.in_scope;
    if (out->gap > 0) ++stochastic;
    record.add(out->ratio, "seed " + std::to_string(seed));
  }
  record.report();
  std::cout << "[ ratio    ] corollary:vb random: " << stochastic << " instances with V* > V~_ac" << std::endl;
  EXPECT_GE(record.in_scope, 1000);
}

TEST(VbBound, HoldsOnTheConstructions) {
  for (int h : {2, 3, 5})
    for (const auto& gamma : {Rational(1, 10), Rational(1, 2), Rational(9, 10), Rational(99, 100)})
      for (const auto& delta : {Rational(1, 12), Rational(1, 3), Rational(1, 2)}) {
        auto o = check(constructions::corollary_vbtight<Rational>(h, gamma, 2 * delta), "vbtight");
        ASSERT_TRUE(o);
        EXPECT_EQ(o->gap, o->bound);
        // thm:bcvbiastight's D is collected by an optimal policy: tight for corollary:vb too.
        o = check(constructions::thm_bcvbiastight<Rational>({h, true}, gamma, delta), "bcvbiastight");
        ASSERT_TRUE(o);
        EXPECT_EQ(o->gap, o->bound);
        // The D* of thm:lottery (corrected) and prop:comparetight, as the data.
        auto lottery = constructions::thm_lottery<Rational>({h, true}, gamma, delta, Rational(1, 4));
        lottery.data = *lottery.data_star;
        EXPECT_TRUE(check(lottery, "lottery D*"));
        auto compare =
            constructions::prop_comparetight<Rational>(h, h, gamma, (gamma - power(gamma, h)) / 2, Rational(1, 100));
        compare.data = *compare.data_star;
        EXPECT_TRUE(check(compare, "comparetight D*"));
      }
}

// Trying to break it: hill-climbing on (V* - V~_ac)/bound from the tight
// constructions and random optimal data; after each change of the MDP the
// data is restricted again to V*'s greedy actions (and the kernel re-checks).
TEST(VbBound, HillClimbFindsNoViolation) {
  test::RatioRecord record{"corollary:vb hill-climb"};
  auto objective = [](Instance<Rational>& instance) -> std::optional<double> {
    test::restrict_to_greedy(instance, optimal_values(instance.mdp).greedy);
    auto out = check(instance, "hill-climb");
    if (!out) return std::nullopt;
    return out->ratio;
  };
  std::vector<std::pair<std::string, Instance<Rational>>> starts;
  starts.push_back({"vbtight h 2", constructions::corollary_vbtight<Rational>(2, Rational(9, 10), Rational(1, 2))});
  starts.push_back({"vbtight h 3", constructions::corollary_vbtight<Rational>(3, Rational(1, 2), Rational(1, 5))});
  starts.push_back(
      {"bcvbiastight h 2", constructions::thm_bcvbiastight<Rational>({2, true}, Rational(9, 10), Rational(1, 3))});
  for (std::uint64_t seed : {3u, 8u, 13u, 21u, 34u})
    starts.push_back({"random seed " + std::to_string(seed), optimal_data_instance(seed)});
  std::uint64_t climb_seed = 100;
  for (const auto& [name, start] : starts) {
    auto result = test::hill_climb(start, objective, 120, climb_seed++);
    record.seen += result.evaluated;
    record.in_scope += result.in_scope;
    record.add(result.best, name);
  }
  record.report();
  EXPECT_GE(record.in_scope, record.seen / 4) << "climbs that leave the scope test little";
  EXPECT_LE(record.max_ratio, 1.0);
}

}  // namespace

}  // namespace test_corollary_vb
