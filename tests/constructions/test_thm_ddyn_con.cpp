// thm:ddyn-con: if T is eps-deterministic, any data D collected from M is
// weakly eps_h-OLC for every eps_h >= 3 (1 - (1-eps)^(h-1)), any h >= 1.
// eps is the least one (properties/determinism.hpp), eps_h the least weak
// one (properties/olc.hpp). Also asserted: the sharper 2 (1 - (1-eps)^(h-1))
// (reports/errata/thm_ddyn_con.md: coupling argument).
#include <gtest/gtest.h>

#include <limits>

#include "constructions/corollary_vbtight.hpp"
#include "constructions/prop_comparetight.hpp"
#include "constructions/thm_bcvbiastight.hpp"
#include "constructions/thm_lottery.hpp"
#include "mdp/json_io.hpp"
#include "properties/bounds.hpp"
#include "properties/determinism.hpp"
#include "properties/olc.hpp"
#include "support/value_bias.hpp"
#include "support/value_bias_search.hpp"

using namespace olc;

namespace test_thm_ddyn_con {
namespace {

struct Outcome {
  Rational weak, eps, bound;
  double ratio;
};

Outcome check(const Instance<Rational>& instance, const std::string& where) {
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  auto det = determinism(mdp);
  auto olc = open_loop_consistency(mdp, instance.data, h, {false});
  Outcome out{olc.weak_eps, det.eps, bounds::ddyn_con(h, det.eps), 0};
  EXPECT_LE(out.weak, out.bound) << where << ": eps " << to_text(det.eps) << "\n" << write_instance_json(instance);
  Rational sharper = 2 * (1 - power(1 - det.eps, h - 1));
  EXPECT_LE(out.weak, sharper) << where << ": eps " << to_text(det.eps) << "\n" << write_instance_json(instance);
  out.ratio = out.bound == 0 ? (out.weak == 0 ? 0.0 : std::numeric_limits<double>::infinity())
                             : to_double(out.weak / out.bound);
  return out;
}

Instance<Rational> near_deterministic_instance(std::uint64_t seed) {
  test::RandomInstanceOptions options;
  options.max_states = 6;
  auto instance = test::random_instance(seed, options);
  if (seed % 7 == 0) instance.h = 1;  // the statement covers every h >= 1 (bound 0)
  std::mt19937_64 rng(seed * 31 + 7);
  const std::vector<Rational> es{Rational(0),     Rational(1, 50), Rational(1, 20),
                                 Rational(1, 10), Rational(1, 5),  Rational(1, 3)};
  test::make_near_deterministic(instance, rng, es[seed % es.size()]);
  return instance;
}

TEST(DdynConBound, HoldsOnSeededRandomNearDeterministicInstances) {
  test::RatioRecord record{"thm:ddyn-con random"};
  int informative = 0;  // bound below 1, so the claim says something
  for (std::uint64_t seed = 1; seed <= 1200; ++seed) {
    auto instance = near_deterministic_instance(seed);
    ++record.seen;
    auto out = check(instance, "seed " + std::to_string(seed));
    ++record.in_scope;  // any data collected from M
    if (out.bound < 1) ++informative;
    record.add(out.ratio, "seed " + std::to_string(seed));
  }
  record.report();
  std::cout << "[ ratio    ] thm:ddyn-con random: " << informative << " instances with a bound below 1" << std::endl;
  EXPECT_GE(record.in_scope, 1000);
  EXPECT_GE(informative, 500);
}

TEST(DdynConBound, HOneGivesZero) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    auto instance = test::steered_instance(seed);
    instance.h = 1;
    EXPECT_EQ(check(instance, "h = 1").weak, 0);
  }
}

TEST(DdynConBound, HoldsOnTheConstructions) {
  for (int h : {2, 3, 5})
    for (const auto& gamma : {Rational(1, 2), Rational(9, 10)})
      for (const auto& delta : {Rational(1, 12), Rational(1, 3), Rational(1, 2)}) {
        check(constructions::thm_bcvbiastight<Rational>({h, true}, gamma, delta), "bcvbiastight");
        check(constructions::corollary_vbtight<Rational>(h, gamma, 2 * delta), "vbtight");
        check(constructions::thm_lottery<Rational>({h, true}, gamma, delta, Rational(1, 4)), "lottery");
        check(constructions::prop_comparetight<Rational>(h, h, gamma, (gamma - power(gamma, h)) / 2, Rational(1, 100)),
              "comparetight");
      }
}

// A state where one action makes a step to X or Y (most likely X), the data
// reacts (0 at X, 1 at Y) and each of the four (state, action) pairs leads
// somewhere else: eps_h = 2 eps (1 - eps) at h = 2, so the ratio to
// 3 (1 - (1-eps)) = 3 eps tends to 2/3 as eps -> 0, and the factor 3 is not attained.
TEST(DdynConBound, ReactiveForkApproachesTwoThirds) {
  for (const auto& eps : {Rational(1, 2), Rational(1, 10), Rational(1, 1000)}) {
    auto mdp = make_mdp<Rational>({"S", "X", "Y", "G1", "G2", "G3", "G4"}, {"0", "1"}, Rational(1, 2));
    for (int a = 0; a < 2; ++a) {
      set_transition(mdp, 0, a, 1, 1 - eps);
      set_transition(mdp, 0, a, 2, eps);
      for (int g = 3; g < 7; ++g) set_transition(mdp, g, a, g, Rational(1));
    }
    set_transition(mdp, 1, 0, 3, Rational(1));
    set_transition(mdp, 1, 1, 4, Rational(1));
    set_transition(mdp, 2, 0, 5, Rational(1));
    set_transition(mdp, 2, 1, 6, Rational(1));
    Instance<Rational> instance;
    instance.mdp = mdp;
    instance.h = instance.n = 2;
    Component<Rational> c;
    c.name = "reactive";
    c.weight = 1;
    c.start[0] = 1;
    MarkovBehaviour<Rational> b;
    b.steps.resize(1);
    b.steps[0].at_state.resize(7);
    b.steps[0].at_state[0] = {{0, Rational(1)}};
    b.steps[0].at_state[1] = {{0, Rational(1)}};
    b.steps[0].at_state[2] = {{1, Rational(1)}};
    c.behaviour = b;
    instance.data.components.push_back(c);
    auto out = check(instance, "reactive fork");
    EXPECT_EQ(out.eps, std::min(eps, 1 - eps));
    EXPECT_EQ(out.weak, 2 * eps * (1 - eps));
  }
}

TEST(DdynConBound, HillClimbFindsNoViolation) {
  test::RatioRecord record{"thm:ddyn-con hill-climb"};
  auto objective = [](Instance<Rational>& instance) -> std::optional<double> {
    return check(instance, "hill-climb").ratio;
  };
  std::vector<std::pair<std::string, Instance<Rational>>> starts;
  starts.push_back(
      {"bcvbiastight h 2", constructions::thm_bcvbiastight<Rational>({2, true}, Rational(1, 2), Rational(1, 12))});
  starts.push_back({"vbtight h 3", constructions::corollary_vbtight<Rational>(3, Rational(1, 2), Rational(1, 6))});
  for (std::uint64_t seed : {2u, 8u, 14u, 20u, 26u, 32u, 38u})
    starts.push_back({"random seed " + std::to_string(seed), near_deterministic_instance(seed)});
  std::uint64_t climb_seed = 500;
  for (const auto& [name, start] : starts) {
    auto result = test::hill_climb(start, objective, 200, climb_seed++);
    record.seen += result.evaluated;
    record.in_scope += result.in_scope;
    record.add(result.best, name);
  }
  record.report();
  EXPECT_GE(record.in_scope, record.seen / 4) << "climbs that leave the scope test little";
  EXPECT_LE(record.max_ratio, 2.0 / 3.0);
}

}  // namespace

}  // namespace test_thm_ddyn_con
