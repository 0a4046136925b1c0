// thm:bcvbias: if D is weakly eps_h-OLC (rewards in [0, 1]) then for every
// s_t in supp(P_D(s_t)), |V_ac(s_t) - Vhat_ac(s_t)| <= gamma eps_h /
// ((1-gamma)(1-(1-eps_h)gamma^h)). eps_h is the kernel's least weak eps; V_ac
// is checked at both ends of its interval (the proof allows any action where
// blind execution leaves the data's support).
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

namespace test_thm_bcvbias {
namespace {

struct Outcome {
  Rational deviation, bound, eps;
  double ratio;
};

// Hypotheses computed, the bound asserted exactly; nullopt when out of scope.
std::optional<Outcome> check(const Instance<Rational>& instance, const std::string& where) {
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  if (!test::rewards_in_unit_interval(mdp)) return std::nullopt;  // the bound is stated for r in [0, 1]
  check_support_closed(mdp, instance.data, h);                    // assumption:data (throws if open)
  auto olc = open_loop_consistency(mdp, instance.data, h, {false});
  auto vhat = behaviour_chunk_value(mdp, instance.data, h);
  auto vac = cloned_chunk_policy_value(mdp, instance.data, h);
  Outcome out{Rational(0), bounds::bcvbias(mdp.gamma, h, olc.weak_eps), olc.weak_eps, 0};
  for (const auto& [s, v] : vhat) {
    Rational d = std::max(abs_value(vac.hi[static_cast<std::size_t>(s)] - v),
                          abs_value(vac.lo[static_cast<std::size_t>(s)] - v));
    out.deviation = std::max(out.deviation, d);
  }
  EXPECT_LE(out.deviation, out.bound) << where << ": eps_h " << to_text(olc.weak_eps) << "\n"
                                      << write_instance_json(instance);
  out.ratio = out.bound == 0 ? (out.deviation == 0 ? 0.0 : std::numeric_limits<double>::infinity())
                             : to_double(out.deviation / out.bound);
  return out;
}

TEST(BcvbiasBound, HoldsOnSeededRandomInstances) {
  test::RatioRecord record{"thm:bcvbias random"};
  for (std::uint64_t seed = 1; seed <= 1100; ++seed) {
    auto instance = test::steered_instance(seed);
    ++record.seen;
    auto out = check(instance, "seed " + std::to_string(seed));
    if (!out) continue;
    ++record.in_scope;
    record.add(out->ratio, "seed " + std::to_string(seed));
  }
  record.report();
  EXPECT_GE(record.in_scope, 1000);
}

// The constructions of this family: the tight one attains the bound (ratio
// exactly 1), the others stay within it.
TEST(BcvbiasBound, HoldsOnTheConstructions) {
  for (int h : {2, 3, 5})
    for (const auto& gamma : {Rational(1, 10), Rational(1, 2), Rational(9, 10), Rational(99, 100)}) {
      for (const auto& delta : {Rational(1, 12), Rational(1, 3), Rational(1, 2)}) {
        for (bool above : {true, false}) {
          auto o = check(constructions::thm_bcvbiastight<Rational>({h, above}, gamma, delta), "bcvbiastight");
          ASSERT_TRUE(o);
          EXPECT_EQ(o->deviation, o->bound);
        }
        // D* of corollary:vbtight: Vhat_ac = V* there, so it is tight for thm:bcvbias too.
        auto o = check(constructions::corollary_vbtight<Rational>(h, gamma, 2 * delta), "vbtight");
        ASSERT_TRUE(o);
        EXPECT_EQ(o->deviation, o->bound);
      }
      for (const auto& eps : {Rational(1, 10), Rational(2, 5)})
        for (bool corrected : {true, false})
          EXPECT_TRUE(
              check(constructions::thm_lottery<Rational>({h, corrected}, gamma, eps, Rational(1, 4)), "lottery"));
      EXPECT_TRUE(check(
          constructions::prop_comparetight<Rational>(h, h, gamma, (gamma - power(gamma, h)) / 2, Rational(1, 100)),
          "comparetight"));
    }
}

// Trying to break it: the 2h-state construction with every internal
// parameter varied independently of the paper's formulas: the delta of the
// X-rows and of the X~-rows, the data's mix at X_i and X~_i, Z's reward and
// the reward paid for the data's action.
TEST(BcvbiasBound, IndependentlyPerturbedTightConstruction) {
  test::RatioRecord record{"thm:bcvbias perturbed bcvbiastight"};
  const std::vector<Rational> grid{Rational(0), Rational(1, 6), Rational(1, 2), Rational(5, 6), Rational(1)};
  for (int h : {2, 3})
    for (const auto& gamma : {Rational(1, 2), Rational(9, 10)})
      for (const auto& dx : {Rational(1, 6), Rational(1, 2)})
        for (const auto& dxt : grid)
          for (const auto& mix : {Rational(1), Rational(5, 6), Rational(1, 2)})
            for (const auto& rz : grid)
              for (const auto& paid : {Rational(1), Rational(1, 2)}) {
                auto instance = constructions::thm_bcvbiastight<Rational>({h, true}, gamma, dx);
                auto& mdp = instance.mdp;
                for (int i = 1; i + 1 < h; ++i)  // X~_i rows get their own delta
                  for (int a = 0; a < 2; ++a) {
                    mdp.transitions[mdp.index(2 * i, a)].clear();
                    set_transition(mdp, 2 * i, a, 2 * i + 1, 1 - dxt);
                    set_transition(mdp, 2 * i, a, 2 * i + 2, dxt);
                  }
                for (int a = 0; a < 2; ++a) set_reward(mdp, 2 * h - 1, a, rz);
                for (int s = 0; s + 1 < mdp.num_states(); ++s)
                  for (int a = 0; a < 2; ++a)
                    if (mdp.reward(s, a) == 1) set_reward(mdp, s, a, paid);
                auto& policy = std::get<MarkovBehaviour<Rational>>(instance.data.components[0].behaviour);
                for (int s = 0; s + 1 < mdp.num_states(); ++s) {
                  int a = policy.steps[0].at_state[s].front().first;
                  policy.steps[0].at_state[s] = {{a, mix}, {1 - a, 1 - mix}};
                }
                auto& start = instance.data.components[0].start;  // a mixing data policy reaches Z
                start = {{0, Rational(1, 2)}, {2 * h - 1, Rational(1, 2)}};
                auto out = check(instance, "perturbed");
                ++record.seen;
                if (!out) continue;
                ++record.in_scope;
                record.add(out->ratio, "h " + std::to_string(h) + " gamma " + to_text(gamma) + " dx " + to_text(dx) +
                                           " dxt " + to_text(dxt) + " mix " + to_text(mix) + " rZ " + to_text(rz) +
                                           " paid " + to_text(paid));
              }
  record.report();
  EXPECT_LE(record.max_ratio, 1.0);
}

// Local search on actual/bound from the tight constructions and from random
// starts: every instance visited is checked exactly.
TEST(BcvbiasBound, HillClimbFindsNoViolation) {
  test::RatioRecord record{"thm:bcvbias hill-climb"};
  auto objective = [](Instance<Rational>& instance) -> std::optional<double> {
    auto out = check(instance, "hill-climb");
    if (!out) return std::nullopt;
    return out->ratio;
  };
  std::vector<std::pair<std::string, Instance<Rational>>> starts;
  for (bool above : {true, false})
    starts.push_back(
        {"bcvbiastight h 2", constructions::thm_bcvbiastight<Rational>({2, above}, Rational(9, 10), Rational(1, 3))});
  starts.push_back(
      {"bcvbiastight h 3", constructions::thm_bcvbiastight<Rational>({3, true}, Rational(1, 2), Rational(1, 6))});
  starts.push_back({"vbtight h 2", constructions::corollary_vbtight<Rational>(2, Rational(9, 10), Rational(1, 2))});
  for (std::uint64_t seed : {4u, 9u, 14u, 19u, 23u, 28u})
    starts.push_back({"random seed " + std::to_string(seed), test::steered_instance(seed)});
  std::uint64_t climb_seed = 1;
  for (const auto& [name, start] : starts) {
    auto result = test::hill_climb(start, objective, 150, climb_seed++);
    record.seen += result.evaluated;
    record.in_scope += result.in_scope;
    record.add(result.best, name);
  }
  record.report();
  EXPECT_GE(record.in_scope, record.seen / 4) << "climbs that leave the scope test little";
  EXPECT_LE(record.max_ratio, 1.0);
}

}  // namespace

}  // namespace test_thm_bcvbias
