// thm:suboptactight: the (2h+4)-state construction (constructions/
// thm_suboptactight.hpp), rebuilt over a parameter grid; every hypothesis (the
// module's, properties/results/thm_suboptact.hpp) and every intermediate claim
// of proof:suboptactight computed by the kernel and asserted exactly. Errata
// E1-E4 and F1-F2 in reports/errata/thm_suboptactight.md.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "constructions/thm_suboptactight.hpp"
#include "mdp/json_io.hpp"
#include "properties/bounds.hpp"
#include "support/chunked_checks.hpp"

using namespace olc;
using constructions::SuboptactTightParameters;
using constructions::SuboptactTightStates;
using R = Rational;

namespace test_thm_suboptactight {
namespace {

struct Cell {
  int h;
  R gamma, eps, c1, c2, c3, c4, varrho;
};

std::string describe(const Cell& c) {
  return "h=" + std::to_string(c.h) + " gamma=" + to_text(c.gamma) + " eps=" + to_text(c.eps) + " c1=" + to_text(c.c1) +
         " c2=" + to_text(c.c2) + " c4=" + to_text(c.c4) + " varrho=" + to_text(c.varrho);
}

// The six chunks of the proof: first action f, second s, the rest f.
std::vector<int> chunk(int h, int first, int second) {
  std::vector<int> out(static_cast<std::size_t>(h), first);
  out[1] = second;
  return out;
}

R one_minus_b_gh(const R& b, const R& gamma, int h) { return R(1) - b * power(gamma, h); }

// What one cell shows; the grid test asserts on it.
struct Outcome {
  bool in_range = false;
  bool impossible = false;  // F2: the closed form exceeds 1/(1-gamma)
};

// Asserts every hypothesis and intermediate claim at one cell; returns whether
// the closed form is attained there (E4 range).
Outcome check_cell(const Cell& c, bool deficit_at_x0) {
  SCOPED_TRACE(describe(c) + (deficit_at_x0 ? " (deficit at X0)" : ""));
  SuboptactTightParameters p;
  p.h = c.h;
  p.deficit_at_x0 = deficit_at_x0;
  auto instance = constructions::thm_suboptactight<R>(p, c.gamma, c.eps, c.c1, c.c2, c.c3, c.c4, c.varrho);
  const auto& mdp = instance.mdp;
  const int h = c.h, X0 = 0;
  const R one(1), H = one / (one - c.gamma);
  const R g = c.gamma, e = c.eps;

  // Hypotheses, computed by the module.
  auto opt = optimal_values(mdp);
  const auto hyp = results::thm_suboptact_hypotheses(test::chunked::chunked_facts(instance));
  EXPECT_EQ(*hyp.data_strong_olc.constant, e) << "D strongly eps-OLC";
  EXPECT_EQ(*hyp.star_strong_olc.constant, e) << "D* strongly eps-OLC";
  EXPECT_EQ(hyp.eps, e);
  EXPECT_EQ(hyp.chunk_support.holds, Truth::yes) << hyp.chunk_support.witness;
  EXPECT_EQ(hyp.star_optimal.holds, Truth::yes) << hyp.star_optimal.witness;
  EXPECT_EQ(all_hold(hyp.list()), Truth::yes);
  EXPECT_TRUE(support_states(*instance.data_star) == std::vector<int>({X0, SuboptactTightStates{h}.g()}));

  const auto star = chunk(h, 0, 0), diamond = chunk(h, 0, 1), bullet = chunk(h, 0, 2), triangle = chunk(h, 1, 1),
             circle = chunk(h, 1, 0), cross = chunk(h, 1, 2);
  EXPECT_EQ(test::chunked::supported_chunks(mdp, instance.data, X0, h),
            (std::set<std::vector<int>>{star, diamond, bullet, triangle, circle, cross}));

  // V* = 1/(1-gamma) at X0 (step 2).
  EXPECT_EQ(opt.V[X0], H);

  // Top branch (step 5): V* - V*_ac and V* - Vhat*_ac.
  EXPECT_GT(constructions::suboptactight_delta(g, h, e, c.c1, c.c2), R(0));  // delta > 0 (c2 < 2 eps gamma)
  auto optimal_chunk = optimal_chunk_value(mdp, h);
  EXPECT_EQ(opt.V[X0] - optimal_chunk.V[X0], e * g / ((one - g) * one_minus_b_gh(one - 2 * e, g, h))) << "V* - V*_ac";

  auto fp = chunked_fixed_point(mdp, instance.data, h);
  std::map<std::vector<int>, R> q, stationary;
  for (const auto& entry : fp.chunks.at(X0)) {
    q[entry.actions] = entry.q;
    stationary[entry.actions] = test::chunked::stationary_nominal(entry, X0, fp.V);
  }
  EXPECT_EQ(opt.V[X0] - stationary[star], 2 * e * g / ((one - g) * one_minus_b_gh(one - 2 * e, g, h)))
      << "V* - Vhat*_ac";
  // The order of the six nominal values (fixed point and stationary), E2:
  // diamond ties star.
  for (const auto* values : {&q, &stationary}) {
    const auto& v = *values;
    EXPECT_GT(v.at(triangle), v.at(star));
    EXPECT_EQ(v.at(diamond), v.at(star));
    EXPECT_GT(v.at(star), v.at(circle));
    EXPECT_GT(v.at(star), v.at(cross));
    EXPECT_GT(v.at(star), v.at(bullet));
    EXPECT_EQ(v.at(bullet), one);
  }
  // pi+_ac(X0) = (1, ..., 1), no tie.
  EXPECT_EQ(fp.best.at(X0), std::vector<std::vector<int>>{triangle});

  // Bottom branch (step 8): the over-estimation of the chosen chunk.
  auto vplus = chunk_policy_value(mdp, fp.best);
  EXPECT_TRUE(vplus.exact_at(X0));
  EXPECT_EQ(fp.V.at(X0), stationary[triangle]);
  EXPECT_EQ(fp.V.at(X0) - vplus.lo[X0], e * g / ((one - g) * one_minus_b_gh(one - e - c.c1, g, h)))
      << "Vhat+_ac - V+_ac";

  const R closed = bounds::suboptactight(g, h, e, c.c1, c.c2);
  const R gap = opt.V[X0] - vplus.lo[X0];
  // E4: the lap deficit the closed form needs, and what the Y chain (and
  // X0's a = 1 reward) can hold.
  const R d = constructions::suboptactight_y_deficit(g, h, e, c.c1, c.c2);
  const R lap = (g - power(g, h)) / (one - g);  // sum_{k=1}^{h-1} gamma^k
  const R needed = (one - e - c.c1) * d * lap;  // = delta gamma/(1-gamma) (1 - eps - c1)
  const R capacity = (one - e - c.c1) * lap + (deficit_at_x0 ? one : R(0));
  Outcome out;
  out.in_range = needed <= capacity;
  out.impossible = closed > H;
  if (out.impossible) {
    EXPECT_FALSE(out.in_range);
  }
  if (out.in_range) {
    EXPECT_EQ(opt.V[X0] - fp.V.at(X0), (2 * e * g - c.c2) / ((one - g) * one_minus_b_gh(one - 2 * e, g, h)))
        << "V* - Vhat+_ac";
    EXPECT_EQ(gap, closed) << "V* - V+_ac = the closed form of thm:suboptactight";
  } else {
    // The largest lap deficit the construction holds: the attained value.
    const R attained = (capacity + e * g / (one - g)) / one_minus_b_gh(one - e - c.c1, g, h);
    EXPECT_EQ(gap, attained);
    EXPECT_LT(gap, closed);
  }
  // thm:suboptact on the construction.
  EXPECT_LE(gap, bounds::suboptact(g, h, hyp.eps));
  // thm:compare on the construction (n = h).
  auto nstep = nstep_fixed_point(mdp, instance.data, instance.n);
  const R dn = test::chunked::delta_n(mdp, instance.data, instance.n, opt);
  for (const auto& [s, v] : nstep.V)
    if (s == X0 || s == SuboptactTightStates{h}.g()) {
      EXPECT_GE(vplus.lo[static_cast<std::size_t>(s)] - v, bounds::compare(g, h, instance.n, hyp.eps, dn));
    }
  return out;
}

std::vector<Cell> grid(int h) {
  std::vector<Cell> cells;
  const std::vector<R> gammas{R(1, 10), R(1, 2), R(4, 5), R(9, 10), R(99, 100)};
  const std::vector<R> epss{R(1, 100), R(1, 10), R(19, 100)};
  int index = 0;
  for (const auto& gamma : gammas)
    for (const auto& eps : epss)
      for (const R& f1 : {R(1, 100), R(1, 4), R(49, 100)})       // c1 / (eps/2)... of (0, eps/2)
        for (const R& f2 : {R(1, 100), R(1, 2), R(199, 200)}) {  // c2 / (2 eps gamma)
          const R c1 = f1 * eps / 2, c2 = f2 * 2 * eps * gamma;
          const R f4 = std::vector<R>{R(1, 100), R(1, 2), R(99, 100)}[static_cast<std::size_t>(index % 3)];
          const R varrho = std::vector<R>{R(1, 100), R(1, 2), R(99, 100)}[static_cast<std::size_t>((index / 3) % 3)];
          cells.push_back({h, gamma, eps, c1, c2, eps / 4, c1 + f4 * (eps - c1), varrho});
          ++index;
        }
  return cells;
}

class SuboptactTightGrid : public ::testing::TestWithParam<int> {};

TEST_P(SuboptactTightGrid, AttainsClosedFormWithComputedHypotheses) {
  int in_range = 0, in_range_x0 = 0, total = 0, impossible = 0;
  for (const auto& cell : grid(GetParam())) {
    ++total;
    if (check_cell(cell, false).in_range) ++in_range;
    auto x0 = check_cell(cell, true);
    if (x0.in_range) ++in_range_x0;
    if (x0.impossible) ++impossible;
    if (!x0.in_range && !x0.impossible)
      std::cout
          << "[thm:suboptactight] not attained by the construction (either reading), though not above 1/(1-gamma): "
          << describe(cell) << "\n";
  }
  std::cout << "[thm:suboptactight] h=" << GetParam() << ": " << total << " cells; closed form attained at " << in_range
            << " (Y-chain deficit only), " << in_range_x0
            << " (with X0's deficit); closed form above 1/(1-gamma) (unattainable by any MDP) at " << impossible
            << "\n";
  EXPECT_GT(in_range, total / 2);
}

INSTANTIATE_TEST_SUITE_P(H, SuboptactTightGrid, ::testing::Values(2, 3, 4, 6));

// F2: where the closed form exceeds 1/(1-gamma) no MDP with rewards in
// [0, 1] attains it (V* <= 1/(1-gamma), V+_ac >= 0): thm:suboptactight is
// false as stated there. The construction's gap stays below 1/(1-gamma).
TEST(SuboptactTight, ClosedFormExceedsTheValueRangeNearGammaOne) {
  const Cell c{2, R(99, 100), R(1, 10), R(1, 40), R(1, 1000), R(1, 40), R(1, 20), R(1, 2)};
  const R H = R(1) / (R(1) - c.gamma);
  const R closed = bounds::suboptactight(c.gamma, c.h, c.eps, c.c1, c.c2);
  EXPECT_GT(closed, H);
  SuboptactTightParameters p;
  p.h = c.h;
  p.deficit_at_x0 = true;
  auto instance = constructions::thm_suboptactight<R>(p, c.gamma, c.eps, c.c1, c.c2, c.c3, c.c4, c.varrho);
  auto opt = optimal_values(instance.mdp);
  auto fp = chunked_fixed_point(instance.mdp, instance.data, c.h);
  auto vplus = chunk_policy_value(instance.mdp, fp.best);
  EXPECT_LE(opt.V[0] - vplus.lo[0], H);
  EXPECT_FALSE(check_cell(c, true).in_range);
}

// E2: as written (X1's a = 1 to Z, pi*(X1) = 0), D* is not strongly eps-OLC:
// the chunk (0,1,0,..) of D* starts only through C, TV 1 - eps from T(.|X0,0).
TEST(SuboptactTight, AsWrittenTopBranchDStarIsNotStronglyOlc) {
  for (int h : {2, 3, 4}) {
    SuboptactTightParameters p;
    p.h = h;
    p.as_written_top = true;
    const R eps(1, 10);
    auto instance =
        constructions::thm_suboptactight<R>(p, R(1, 2), eps, R(1, 40), R(1, 100), R(1, 40), R(1, 20), R(1, 2));
    auto opt = optimal_values(instance.mdp);
    const auto a = test::chunked::chunked_facts(instance);
    const auto hyp = results::thm_suboptact_hypotheses(a);
    EXPECT_EQ(hyp.star_optimal.holds, Truth::yes) << hyp.star_optimal.witness;
    EXPECT_EQ(*hyp.data_strong_olc.constant, eps);
    EXPECT_EQ(*hyp.star_strong_olc.constant, R(1) - eps);
    EXPECT_EQ(a.olc_star.per_state.at(0).strong_chunk, chunk(h, 0, 1));  // where the module's eps is attained
    EXPECT_EQ(a.olc_star.per_state.at(0).strong_step, 1);
    // No optimal policy may play a = 1 at X1 there, so no split can repair it.
    EXPECT_EQ(opt.greedy[1], std::vector<int>{0});
  }
}

// E2: D* must split 1/2 : 1/2 at X1; any other split breaks strong eps-OLC.
TEST(SuboptactTight, DStarSplitMustBeOneHalf) {
  for (const R& split : {R(1, 3), R(2, 5), R(3, 5)}) {
    SuboptactTightParameters p;
    p.h = 3;
    constructions::SuboptactTightInternals<R> internals;
    internals.star_split = split;
    const R eps(1, 10);
    auto instance = constructions::thm_suboptactight<R>(p, R(1, 2), eps, R(1, 40), R(1, 100), R(1, 40), R(1, 20),
                                                        R(1, 2), internals);
    EXPECT_GT(*results::thm_suboptact_hypotheses(test::chunked::chunked_facts(instance)).star_strong_olc.constant, eps);
  }
}

// E3: with the mixing ratio as written, pi2_bottom's G branch (probability
// c1) raises G's share under the triangle chunk: D is not strongly eps-OLC.
TEST(SuboptactTight, AsWrittenVarthetaBreaksStrongOlc) {
  for (int h : {2, 3, 6}) {
    SuboptactTightParameters p;
    p.h = h;
    p.as_written_vartheta = true;
    const R eps(1, 10);
    auto instance =
        constructions::thm_suboptactight<R>(p, R(1, 2), eps, R(1, 40), R(1, 100), R(1, 40), R(1, 20), R(1, 2));
    const auto a = test::chunked::chunked_facts(instance);
    EXPECT_GT(*results::thm_suboptact_hypotheses(a).data_strong_olc.constant, eps);
    EXPECT_EQ(a.olc.per_state.at(0).strong_chunk, chunk(h, 1, 1));
  }
}

// E4: with the Y chain's reward 1 - delta (delta of eq:delta-def) the lap
// loses delta (gamma - gamma^h)/(1-gamma), and V* - V+_ac falls short of the
// closed form by (1-eps-c1) delta gamma^h / ((1-gamma)(1-(1-eps-c1)gamma^h)).
TEST(SuboptactTight, AsWrittenDeltaFallsShort) {
  for (int h : {2, 3, 6}) {
    SuboptactTightParameters p;
    p.h = h;
    p.as_written_delta = true;
    const R gamma(1, 2), eps(1, 10), c1(1, 40), c2(1, 100);
    auto instance = constructions::thm_suboptactight<R>(p, gamma, eps, c1, c2, R(1, 40), R(1, 20), R(1, 2));
    auto opt = optimal_values(instance.mdp);
    auto fp = chunked_fixed_point(instance.mdp, instance.data, h);
    auto vplus = chunk_policy_value(instance.mdp, fp.best);
    const R delta = constructions::suboptactight_delta(gamma, h, eps, c1, c2);
    const R shortfall =
        (R(1) - eps - c1) * delta * power(gamma, h) / ((R(1) - gamma) * one_minus_b_gh(R(1) - eps - c1, gamma, h));
    EXPECT_EQ(opt.V[0] - vplus.lo[0], bounds::suboptactight(gamma, h, eps, c1, c2) - shortfall);
  }
}

// F1 (thm:suboptdqc): pi-bullet is defined on supp(P_D(s_t)) only; closed-loop
// execution from X0 enters Y1, Y~1, which the data never starts from. For the
// worst action there V* - V-bullet exceeds the bound of thm:suboptdqc; for the
// best it is within it.
TEST(SuboptactTight, SuboptdqcFailsForTheWorstUncoveredContinuation) {
  for (int h : {2, 3, 4, 6}) {
    SuboptactTightParameters p;
    p.h = h;
    const R gamma(1, 2), eps(1, 10);
    auto instance =
        constructions::thm_suboptactight<R>(p, gamma, eps, R(1, 40), R(1, 100), R(1, 40), R(1, 20), R(1, 2));
    auto opt = optimal_values(instance.mdp);
    auto fp = chunked_fixed_point(instance.mdp, instance.data, h);
    auto bullet = closed_loop_value(instance.mdp, first_actions(fp.best));
    const SuboptactTightStates st{h};
    EXPECT_TRUE(std::find(bullet.uncovered.begin(), bullet.uncovered.end(), st.y(1)) != bullet.uncovered.end());
    const R bound = bounds::suboptdqc(gamma, h, eps);
    EXPECT_GT(opt.V[0] - bullet.lo[0], bound);
    EXPECT_LE(opt.V[0] - bullet.hi[0], bound);
  }
}

// Steps 4 and 7 chunk by chunk: the conditionals P_D(s_{t+h'} | X0, chunk) and
// the blind rollouts T(s_{t+h'} | X0, chunk_{0:h'}) for every h' = 1..h (the
// text's ranges h' <= h-1 and h' <= h-2 in eq:suboptact-dbottom disagree; the
// marginals hold for every h' = 1..h, with Y_h = X0).
TEST(SuboptactTight, ChunkMarginalsAtEveryStep) {
  const R eps(1, 10), c1(1, 40), c4(1, 20);
  for (int h : {2, 3, 4, 6}) {
    SuboptactTightParameters p;
    p.h = h;
    auto instance = constructions::thm_suboptactight<R>(p, R(1, 2), eps, c1, R(1, 100), R(1, 40), c4, R(1, 2));
    const SuboptactTightStates st{h};
    std::map<std::vector<int>, ChunkLeaf<R>> leaves;
    for_each_supported_chunk(instance.mdp, instance.data, 0, h,
                             [&](const ChunkLeaf<R>& leaf) { leaves.emplace(leaf.actions, leaf); });
    auto conditional = [&](const std::vector<int>& c, int k) {
      const auto& leaf = leaves.at(c);
      StateDistribution<R> out;
      for (const auto& [x, q] : leaf.joint[static_cast<std::size_t>(k)]) out[x] = q / leaf.probability;
      return out;
    };
    auto rollout = [&](const std::vector<int>& c, int k) {
      const auto& d = leaves.at(c).rollout[static_cast<std::size_t>(k)];
      return StateDistribution<R>(d.begin(), d.end());
    };
    const R one(1);
    for (int k = 1; k <= h; ++k) {
      SCOPED_TRACE("h=" + std::to_string(h) + " h'=" + std::to_string(k));
      const int x = k == 1 ? st.x(1) : st.x(k), y = st.y(k), z = st.z(), g = st.g();
      // Triangle (1,1,..,1): data Y_k (1-eps-c1), G (eps+c1); blind: Y_k, G c1, eps lost to Y~1 then Z.
      EXPECT_EQ(conditional(chunk(h, 1, 1), k), (StateDistribution<R>{{y, one - eps - c1}, {g, eps + c1}}));
      StateDistribution<R> blind{{y, one - eps - c1}, {g, c1}, {k == 1 ? st.y_tilde() : z, eps}};
      EXPECT_EQ(rollout(chunk(h, 1, 1), k), blind);
      // Circle (1,0,1,..): data Z (1-eps-c4) from Y1, the chain (eps+c4) from Y~1.
      StateDistribution<R> circle = k == 1 ? StateDistribution<R>{{st.y(1), one - eps - c4}, {st.y_tilde(), eps + c4}}
                                           : StateDistribution<R>{{z, one - eps - c4}, {y, eps + c4}};
      EXPECT_EQ(conditional(chunk(h, 1, 0), k), circle);
      // Star (0,0,..): data X_k (1-2eps), C then Z (2eps); blind: X_k, X~1 then G (eps), C then Z (eps).
      StateDistribution<R> star = k == 1 ? StateDistribution<R>{{x, one - 2 * eps}, {st.c(), 2 * eps}}
                                         : StateDistribution<R>{{x, one - 2 * eps}, {z, 2 * eps}};
      EXPECT_EQ(conditional(chunk(h, 0, 0), k), star);
      StateDistribution<R> star_blind =
          k == 1 ? StateDistribution<R>{{x, one - 2 * eps}, {st.x_tilde(), eps}, {st.c(), eps}}
                 : StateDistribution<R>{{x, one - 2 * eps}, {g, eps}, {z, eps}};
      EXPECT_EQ(rollout(chunk(h, 0, 0), k), star_blind);
      // Diamond (0,1,0,..), E2: data X_k (1-2eps), X~1 then Z (2eps).
      StateDistribution<R> diamond = k == 1 ? StateDistribution<R>{{x, one - 2 * eps}, {st.x_tilde(), 2 * eps}}
                                            : StateDistribution<R>{{x, one - 2 * eps}, {z, 2 * eps}};
      EXPECT_EQ(conditional(chunk(h, 0, 1), k), diamond);
    }
  }
}

Instance<R> bundled_instance() {
  SuboptactTightParameters p;
  p.h = 3;
  return constructions::thm_suboptactight<R>(p, R(1, 2), R(1, 10), R(1, 40), R(1, 100), R(1, 40), R(1, 20), R(1, 2));
}

// examples/thm_suboptactight.json is this construction at h = 3, gamma = 1/2,
// eps = 1/10, c1 = 1/40, c2 = 1/100, c3 = 1/40, c4 = 1/20, varrho = 1/2.
TEST(SuboptactTight, BundledExampleIsTheConstruction) {
  const std::string path = std::string(OLC_SOURCE_DIR) + "/examples/thm_suboptactight.json";
  const std::string expected = write_instance_json(bundled_instance());
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), expected);
  auto read = read_instance_file(path);
  EXPECT_EQ(write_instance_json(read), expected);
  auto opt = optimal_values(read.mdp);
  auto fp = chunked_fixed_point(read.mdp, read.data, read.h);
  auto vplus = chunk_policy_value(read.mdp, fp.best);
  EXPECT_EQ(opt.V[0] - vplus.lo[0], bounds::suboptactight(R(1, 2), 3, R(1, 10), R(1, 40), R(1, 100)));
}

}  // namespace

}  // namespace test_thm_suboptactight
