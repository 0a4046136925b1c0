// thm:optvar as corrected: the bound (thL + thG)/((1-gamma)(1-gamma^h)) is
// tight under the coverage the correction adds. The family
// constructions/thm_optvar_covered_loop.hpp (castle + lottery loop), at
// closeness k (optvar_covered_loop_at_closeness: delta2 = (1-gamma)/(8k), D*'s
// share of the castle's chunks q = 1/(8k), slack = (thL + thG)/(8k(1-gamma^h))). On each instance the
// kernel first computes every hypothesis of the corrected statement with the
// result module's own evaluation (properties/results/thm_optvar.hpp:
// assumption:data, D* optimal, the coverage, theta_L, theta_G), asserts that
// they hold, rewards in [0, 1], and theta_L, theta_G equal to the family's;
// then asserts V*(X) - V-bullet(X) equal to the family's closed form derived in
// reports/errata/thm_optvar.md (optvar_covered_loop_gap),
//   Delta = (thL + thG - q thG - epsilon - (1-G) slack)/(1-G), epsilon = delta2 thL, G = gamma^h,
//   V*(X) - V-bullet(X) = Delta (1 - G delta2) / (1 - G delta2 - gamma (1 - delta2)),
// and actual/corrected > 1 - 1/k (exactly), so the ratio tends to 1.
#include <gtest/gtest.h>

#include <iostream>

#include "constructions/thm_optvar_covered_loop.hpp"
#include "support/optvar_checks.hpp"

using namespace olc;

namespace test_thm_optvar_covered_loop {
namespace {

constexpr int X = 0;

struct Family {
  int h;
  Rational gamma, theta_local, theta_global;
};

// Both variabilities as large as rewards in [0, 1] allow, split by share.
Family family(int h, const Rational& g, const Rational& local_share, const Rational& global_share) {
  const Rational top = constructions::optvar_covered_loop_theta_top(g, h);
  return {h, g, local_share * top, global_share * top};
}

constructions::OptvarCoveredLoopParameters<Rational> at_closeness(const Family& f, int k) {
  return constructions::optvar_covered_loop_at_closeness(f.h, f.gamma, f.theta_local, f.theta_global, k);
}

}  // namespace

TEST(ThmOptvarCoveredLoop, TendsToTheCorrectedBound) {
  int instances = 0, above_stated = 0;
  Rational worst_ratio(1);
  for (int h : {2, 3, 4, 6})
    for (const Rational& g : {Rational(1, 3), Rational(1, 2), Rational(9, 10)})
      for (auto [local_share, global_share] :
           {std::pair{Rational(1, 2), Rational(1, 2)}, std::pair{Rational(3, 4), Rational(1, 8)},
            std::pair{Rational(1, 8), Rational(3, 4)}})
        for (int k : {1, 4, 32, 256}) {
          const Family f = family(h, g, local_share, global_share);
          const auto p = at_closeness(f, k);
          SCOPED_TRACE("h=" + std::to_string(h) + " gamma=" + to_text(g) + " thL=" + to_text(f.theta_local) +
                       " thG=" + to_text(f.theta_global) + " k=" + std::to_string(k));
          const auto instance = constructions::thm_optvar_covered_loop(p);
          const auto m = test::measure_optvar(instance);
          // Every hypothesis of the corrected statement, as the result module evaluates it.
          for (const auto& hyp : m.hypotheses.list())
            EXPECT_EQ(hyp.holds, Truth::yes) << hyp.name << ": " << hyp.witness;
          EXPECT_TRUE(m.covered()) << m.hypotheses.coverage.witness;
          EXPECT_TRUE(m.in_scope());
          EXPECT_TRUE(m.rewards_unit);
          EXPECT_EQ(m.theta_local, f.theta_local);
          EXPECT_EQ(m.theta_global, f.theta_global);
          EXPECT_EQ(m.star_support.size(), static_cast<std::size_t>(h + 2));  // D* starts at every state
          ASSERT_TRUE(m.bullet.exact_at(X));
          const Rational gap = m.opt.V[X] - m.bullet.lo[X];
          EXPECT_EQ(gap, constructions::optvar_covered_loop_gap(p));
          EXPECT_EQ(m.worst_gap, gap) << "X is the worst state of supp(P_D*(s_t))";
          EXPECT_LT(gap, m.corrected);
          const Rational ratio = gap / m.corrected;
          EXPECT_GT(ratio, 1 - Rational(1, k));
          if (k == 256) worst_ratio = std::min(worst_ratio, ratio);
          // With coverage the printed bound fails wherever (1 - 1/k) corrected reaches it (thL > thG, k large).
          if ((1 - Rational(1, k)) * m.corrected >= m.stated) {
            EXPECT_GT(gap, m.stated);
          }
          if (gap > m.stated) ++above_stated;
          ++instances;
        }
  std::cout << "[thm:optvar] covered loop: " << instances
            << " instances in scope, smallest actual/corrected at k = 256 " << to_double(worst_ratio) << ", "
            << above_stated << " above the printed bound\n";
  EXPECT_EQ(instances, 144);
  EXPECT_GT(above_stated, 0);
}

// The module's own verdict on the family: the corrected check holds (never
// violated) with the margin the closed form gives.
TEST(ThmOptvarCoveredLoop, ModuleVerdictHolds) {
  for (int h : {2, 3}) {
    const Family f = family(h, Rational(1, 2), Rational(3, 4), Rational(1, 8));
    const auto p = at_closeness(f, 16);
    const auto instance = constructions::thm_optvar_covered_loop(p);
    const auto a = compute_facts(instance);
    const auto row = results::thm_optvar(a);
    SCOPED_TRACE("h=" + std::to_string(h));
    EXPECT_EQ(row.hypotheses_hold, Truth::yes);
    EXPECT_EQ(row.verdict, Verdict::holds);
    const Rational gap = constructions::optvar_covered_loop_gap(p);
    EXPECT_EQ(row.main().actual.hi, gap);
    EXPECT_EQ(row.main().margin, bounds::optvar_corrected(p.gamma, h, f.theta_local, f.theta_global) - gap);
  }
}

}  // namespace test_thm_optvar_covered_loop
