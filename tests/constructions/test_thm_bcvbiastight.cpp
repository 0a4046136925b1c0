// thm:bcvbiastight: the 2h-state construction attains the bound of
// thm:bcvbias exactly, in both signs, for h > 1, gamma in [0, 1), eps_h in
// [0, 1/2] (eps_h = 2 delta (1 - delta) covers the range as delta runs over
// [0, 1/2]; delta in (1/2, 1] gives the same eps again).
#include <gtest/gtest.h>

#include "constructions/thm_bcvbiastight.hpp"
#include "mdp/json_io.hpp"
#include "properties/bounds.hpp"
#include "properties/determinism.hpp"
#include "properties/olc.hpp"
#include "solvers/chunk_values.hpp"
#include "support/value_bias.hpp"

using namespace olc;

namespace test_thm_bcvbiastight {
namespace {

const std::vector<Rational> gammas{Rational(0),    Rational(1, 100), Rational(1, 10),
                                   Rational(1, 2), Rational(9, 10),  Rational(99, 100)};
const std::vector<Rational> deltas{Rational(0),     Rational(1, 12), Rational(1, 4), Rational(1, 3),
                                   Rational(5, 12), Rational(1, 2),  Rational(2, 3), Rational(1)};

struct Measured {
  Rational eps, gap;  // weak eps_h; Vhat_ac(X0) - V_ac(X0) (signed)
};

// Every hypothesis computed and asserted; returns the weak eps and the gap.
Measured measure(const Instance<Rational>& instance) {
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  EXPECT_GT(h, 1);
  EXPECT_TRUE(test::rewards_in_unit_interval(mdp));
  auto olc = open_loop_consistency(mdp, instance.data, h, {false});
  EXPECT_LE(olc.weak_eps, Rational(1, 2));                        // the theorem's eps_h range
  EXPECT_EQ(support_states(instance.data), std::vector<int>{0});  // X0 in supp(P_D(s_t))
  auto vhat = behaviour_chunk_value(mdp, instance.data, h);
  auto vac = cloned_chunk_policy_value(mdp, instance.data, h);
  EXPECT_TRUE(vac.exact_at(0)) << "V_ac(X0) depends on the free action at " << vac.uncovered.size() << " states";
  return {olc.weak_eps, vhat.at(0) - vac.lo[0]};
}

class BcvbiasTight : public ::testing::TestWithParam<std::tuple<int, bool>> {};

TEST_P(BcvbiasTight, AttainsTheBoundExactly) {
  auto [h, nominal_above] = GetParam();
  for (const auto& gamma : gammas)
    for (const auto& delta : deltas) {
      SCOPED_TRACE("h " + std::to_string(h) + " gamma " + to_text(gamma) + " delta " + to_text(delta));
      auto instance = constructions::thm_bcvbiastight<Rational>({h, nominal_above}, gamma, delta);
      auto m = measure(instance);
      EXPECT_EQ(m.eps, 2 * delta * (1 - delta));  // the proof's OLC computation
      Rational bound = bounds::bcvbias(gamma, h, m.eps);
      // nominal_above: Vhat_ac - V_ac = bound; flipped rewards: V_ac - Vhat_ac = bound.
      EXPECT_EQ(nominal_above ? m.gap : -m.gap, bound);
      // thm:ddyn-con on the same instance: T is delta-deterministic (min(delta, 1-delta)).
      auto det = determinism(instance.mdp);
      EXPECT_LE(m.eps, bounds::ddyn_con(h, det.eps));
    }
}

INSTANTIATE_TEST_SUITE_P(Grid, BcvbiasTight, ::testing::Combine(::testing::Values(2, 3, 4, 5, 8), ::testing::Bool()));

// Erratum: as written the delta branch X_i -> X~_{i+1} starts at i = 1, so
// T(.|X0, a) = (1 - delta) on X1 is not a distribution. The figure's reading
// (X0 -> X~1 with probability delta) is the construction. The other repair,
// X0 -> X1 surely, misses the bound: for h = 2 the data is then 0-OLC and
// the gap is 0; for h = 3 eps_h is still 2 delta (1 - delta) but only step 2
// loses reward, so the gap stays below the bound.
TEST(BcvbiasTightErratum, DeltaBranchMustStartAtX0) {
  const Rational gamma(9, 10), delta(1, 4);
  for (int h : {2, 3}) {
    SCOPED_TRACE("h " + std::to_string(h));
    auto instance = constructions::thm_bcvbiastight<Rational>({h, true}, gamma, delta);
    auto& mdp = instance.mdp;
    Rational as_written = mdp.transition_probability(0, 0, 1);  // the i = 0 entry the text does give
    EXPECT_EQ(as_written, 1 - delta);
    EXPECT_NE(as_written, Rational(1));  // not a distribution without X0 -> X~1
    for (int a = 0; a < 2; ++a) mdp.transitions[mdp.index(0, a)] = {{1, Rational(1)}};
    auto m = measure(instance);
    if (h == 2) {
      EXPECT_EQ(m.eps, 0);
    }
    if (h == 3) {
      EXPECT_EQ(m.eps, 2 * delta * (1 - delta));
    }
    EXPECT_LT(m.gap, bounds::bcvbias(gamma, h, 2 * delta * (1 - delta)));
    if (m.eps > 0) {
      EXPECT_LT(m.gap, bounds::bcvbias(gamma, h, m.eps));
    }
  }
}

// Erratum: "flip the reward value" must flip Z's reward too (0 -> 1).
// With r(Z) = 0 kept, V_ac - Vhat_ac = eps (gamma - gamma^h)/((1-gamma)(1-(1-eps)gamma^h)),
// strictly below the bound whenever eps > 0 and gamma > 0.
TEST(BcvbiasTightErratum, FlippedSignNeedsZFlippedToo) {
  for (int h : {2, 3, 5})
    for (const auto& gamma : gammas)
      for (const auto& delta : deltas) {
        SCOPED_TRACE("h " + std::to_string(h) + " gamma " + to_text(gamma) + " delta " + to_text(delta));
        auto instance = constructions::thm_bcvbiastight<Rational>({h, false}, gamma, delta);
        const int z = 2 * h - 1;
        set_reward(instance.mdp, z, 0, Rational(0));
        set_reward(instance.mdp, z, 1, Rational(0));
        auto m = measure(instance);
        Rational gh = power(gamma, h);
        EXPECT_EQ(-m.gap, m.eps * (gamma - gh) / ((1 - gamma) * (1 - (1 - m.eps) * gh)));
        if (m.eps > 0 && gamma > 0) {
          EXPECT_LT(-m.gap, bounds::bcvbias(gamma, h, m.eps));
        }
      }
}

// The bundled example is the construction at h = 3, gamma = 9/10, delta = 1/4.
TEST(BcvbiasTightExample, BundledJsonIsTheConstruction) {
  auto instance = constructions::thm_bcvbiastight<Rational>({3, true}, Rational(9, 10), Rational(1, 4));
  auto text = test::check_bundled_example("thm_bcvbiastight", instance);
  auto back = read_instance_string(text);
  auto m = measure(back);
  EXPECT_EQ(m.gap, bounds::bcvbias(back.mdp.gamma, back.h, m.eps));
}

}  // namespace

}  // namespace test_thm_bcvbiastight
