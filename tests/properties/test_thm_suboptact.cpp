// thm:suboptact: V*(s_t) - V+_ac(s_t) <= eps gamma/(1-gamma) [2/(1-(1-2eps)gamma^h)
// + 1/(1-(1-eps)gamma^h)] for s_t in supp(P_D*(s_t)), when D and D* are
// strongly eps-OLC and supp(P_D(s_t, a_{t:t+h})) >= supp(P_D*(s_t, a_{t:t+h})).
// Every hypothesis is the module's (properties/results/thm_suboptact.hpp): eps
// = the larger of the two computed strong eps, D* checked optimal, the chunk
// supports compared, assumption:data for D and D*. V+_ac is the worst end of
// its interval (worst tie of pi+_ac, worst action where execution leaves the
// data), so the bound is checked for every choice the data leaves open.
#include <gtest/gtest.h>

#include <iostream>

#include "constructions/thm_suboptactight.hpp"
#include "properties/bounds.hpp"
#include "support/chunked_checks.hpp"
#include "support/chunked_search.hpp"

using namespace olc;
using namespace olc::test::chunked;
using R = Rational;

namespace test_thm_suboptact {
namespace {

struct Result {
  bool in_scope = false;
  double ratio = 0;  // max over s in supp(P_D*(s_t)) of (V* - V+_ac) / bound
  R eps{0};
};

Result evaluate(const Instance<R>& instance, const DataDistribution<R>& star, const OptimalValues<R>& opt,
                const std::string& what) {
  Result out;
  const auto with_data_star = with_star(instance, star);
  const auto a = chunked_facts(with_data_star);
  const auto hyp = results::thm_suboptact_hypotheses(a);
  if (!hold(hyp)) return out;
  out.in_scope = true;
  out.eps = hyp.eps;
  const auto& mdp = instance.mdp;
  const auto& vplus = a.v_plus_ac;
  const R bound = bounds::suboptact(mdp.gamma, instance.h, hyp.eps);
  for (int s : support_states(star)) {
    const R gap = opt.V[static_cast<std::size_t>(s)] - vplus.lo[static_cast<std::size_t>(s)];
    EXPECT_LE(gap, bound) << what << " state " << mdp.state_names[static_cast<std::size_t>(s)] << " eps "
                          << to_text(hyp.eps);
    if (bound > 0) out.ratio = std::max(out.ratio, to_double(gap / bound));
  }
  return out;
}

Result evaluate(const SteeredInstance& x, const std::string& what) { return evaluate(x.instance, x.star, x.opt, what); }

SteeredOptions options_for(std::uint64_t seed) {
  SteeredOptions o;
  o.full_support = seed % 5 != 0;  // a fifth on closed subsets: execution may leave the data
  return o;
}

TEST(Suboptact, SteeredRandomInstances) {
  int in_scope = 0, total = 0, positive_eps = 0;
  double best = 0;
  std::uint64_t best_seed = 0;
  for (std::uint64_t seed = 1; in_scope < 1000 && total < 2000; ++seed) {
    auto x = steered_instance(seed, options_for(seed));
    ++total;
    auto r = evaluate(x, "seed " + std::to_string(seed));
    if (!r.in_scope) continue;
    ++in_scope;
    if (r.eps > 0) ++positive_eps;
    if (r.ratio > best) best = r.ratio, best_seed = seed;
  }
  std::cout << "[thm:suboptact] " << in_scope << " in scope of " << total << " (" << 100.0 * in_scope / total << "%), "
            << positive_eps << " with eps > 0; largest (V* - V+_ac)/bound = " << best << " (seed " << best_seed
            << ")\n";
  EXPECT_GE(in_scope, 1000);
}

// Hill-climbing on (V* - V+_ac)/bound from the best instances of a quick scan.
TEST(Suboptact, HillClimbOnRatio) {
  climb_on_ratio(
      "thm:suboptact", [](const SteeredInstance& y, const std::string& what) { return evaluate(y, what); },
      options_for(1));
}

// Hill-climbing on the construction's internals, each moved independently.
TEST(Suboptact, HillClimbOnConstructionInternals) {
  struct Point {
    int h;
    std::vector<R> v;  // gamma, eps, c1/(eps/2), c2/(2 eps gamma), (c4-c1)/(eps-c1), delta_G, varsigma, delta_Z,
                       // vartheta, y_deficit, x0_deficit, star_split
  };
  auto build = [](const Point& p) {
    constructions::SuboptactTightParameters q;
    q.h = p.h;
    const R gamma = p.v[0], eps = p.v[1], c1 = p.v[2] * eps / 2, c2 = p.v[3] * 2 * eps * gamma,
            c4 = c1 + p.v[4] * (eps - c1);
    constructions::SuboptactTightInternals<R> in;
    in.delta_G = p.v[5];
    in.varsigma = p.v[6];
    in.delta_Z = p.v[7];
    in.vartheta = p.v[8];
    in.y_deficit = p.v[9];
    in.x0_deficit = p.v[10];
    in.star_split = p.v[11];
    return constructions::thm_suboptactight<R>(q, gamma, eps, c1, c2, eps / 4, c4, R(1, 2), in);
  };
  int in_scope = 0;
  auto score = [&](const Point& p) -> std::optional<double> {
    for (std::size_t i = 0; i < p.v.size(); ++i) {
      const bool closed_ok = i >= 9 && i <= 10;  // rewards may reach 0 and 1
      if (p.v[i] < 0 || p.v[i] > 1 || (!closed_ok && (p.v[i] == 0 || p.v[i] == 1))) return std::nullopt;
    }
    auto instance = build(p);
    auto opt = optimal_values(instance.mdp);
    auto r = evaluate(instance, *instance.data_star, opt, "internals climb");
    if (!r.in_scope) return std::nullopt;
    ++in_scope;
    return r.ratio;
  };
  std::mt19937_64 rng(5);
  double best = 0;
  for (int h : {2, 3}) {
    Point x{h,
            {R(1, 2), R(1, 10), R(1, 2), R(1, 2), R(1, 2), R(1, 2), R(1, 2), R(1, 2), R(1, 2), R(1, 2), R(0), R(1, 2)}};
    double current = score(x).value_or(-1);
    EXPECT_GE(current, 0) << "the climb's start (h = " << h << ") is in scope";
    for (int step = 0; step < 300; ++step) {
      Point y = x;
      auto i = std::uniform_int_distribution<std::size_t>(0, y.v.size() - 1)(rng);
      y.v[i] += R(std::uniform_int_distribution<int>(-3, 3)(rng), 40);
      auto s = score(y);
      if (s && *s >= current) current = *s, x = y;
    }
    best = std::max(best, current);
  }
  std::cout << "[thm:suboptact] hill-climbing on construction internals: " << in_scope
            << " points in scope, largest ratio " << best << "\n";
  ::testing::Test::RecordProperty("largest_ratio", std::to_string(best));
  EXPECT_GE(in_scope, 50);
  EXPECT_LE(best, 1.0);
}

// The tightness construction with every internal quantity drawn
// independently of the proof's formulas (mixing ratios, the policies' splits,
// the Y-chain and X0 rewards, D*'s split): hypotheses recomputed each time.
TEST(Suboptact, PerturbedConstruction) {
  std::mt19937_64 rng(7);
  auto frac = [&](int lo, int hi, int den) { return R(std::uniform_int_distribution<int>(lo, hi)(rng), den); };
  int in_scope = 0;
  double best = 0;
  for (int i = 0; i < 200; ++i) {
    constructions::SuboptactTightParameters p;
    p.h = std::uniform_int_distribution<int>(2, 4)(rng);
    const R gamma = frac(1, 19, 20), eps = frac(1, 19, 100);
    const R c1 = eps / 2 * frac(1, 9, 10), c2 = 2 * eps * gamma * frac(1, 9, 10), c4 = c1 + (eps - c1) * frac(1, 9, 10);
    constructions::SuboptactTightInternals<R> in;
    if (i % 2) in.delta_G = frac(1, 9, 10);
    if (i % 3) in.varsigma = frac(1, 9, 10);
    if (i % 5) in.delta_Z = frac(1, 9, 10);
    if (i % 7) in.vartheta = frac(1, 9, 10);
    if (i % 4) in.y_deficit = frac(0, 10, 10);
    if (i % 6) in.x0_deficit = frac(0, 10, 10);
    if (i % 3 == 1) in.star_split = frac(1, 9, 10);
    auto instance = constructions::thm_suboptactight<R>(p, gamma, eps, c1, c2, eps / 4, c4, frac(1, 9, 10), in);
    auto opt = optimal_values(instance.mdp);
    auto r = evaluate(instance, *instance.data_star, opt, "perturbed construction " + std::to_string(i));
    if (!r.in_scope) continue;
    ++in_scope;
    best = std::max(best, r.ratio);
  }
  std::cout << "[thm:suboptact] perturbed construction: " << in_scope << " of 200 in scope, largest ratio " << best
            << "\n";
  EXPECT_GT(in_scope, 100);
}

// The chunk-support hypothesis read from the fixed point's chunk lists (as
// compute_facts does) is the one found by walking D's chunks: the same gap,
// word for word, or none, on steered instances with and without gaps.
TEST(Suboptact, ChunkSupportFromTheFixedPointEqualsTheWalk) {
  int gaps = 0, none = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    auto x = steered_instance(seed, options_for(seed));
    const auto& in = x.instance;
    const auto fp = chunked_fixed_point(in.mdp, in.data, in.h);
    ASSERT_FALSE(fp.chunks.empty());
    // D* as steered, and D itself (no gap: the lists cover every start of D).
    for (const DataDistribution<R>* star : std::initializer_list<const DataDistribution<R>*>{&x.star, &in.data}) {
      const auto walked = chunk_support_gap(in.mdp, in.data, *star, in.h);
      EXPECT_EQ(chunk_support_gap(in.mdp, in.data, *star, in.h, &fp.chunks), walked) << "seed " << seed;
      ++(walked ? gaps : none);
    }
  }
  std::cout << "[thm:suboptact] chunk support from the fixed point: " << gaps << " gaps, " << none << " without\n";
  EXPECT_GE(gaps, 10);
  EXPECT_GE(none, 300);
}

// On the construction itself the ratio approaches 1 as c1, c2 -> 0.
TEST(Suboptact, ConstructionApproachesTheBound) {
  constructions::SuboptactTightParameters p;
  p.h = 3;
  const R gamma(1, 2), eps(1, 10);
  R previous(0);
  for (int k : {10, 100, 1000}) {
    const R c1 = eps / (2 * k), c2 = 2 * eps * gamma / k;
    auto instance = constructions::thm_suboptactight<R>(p, gamma, eps, c1, c2, eps / 4, c1 + (eps - c1) / 2, R(1, 2));
    auto opt = optimal_values(instance.mdp);
    auto fp = chunked_fixed_point(instance.mdp, instance.data, p.h);
    auto vplus = chunk_policy_value(instance.mdp, fp.best);
    const R ratio = (opt.V[0] - vplus.lo[0]) / bounds::suboptact(gamma, p.h, eps);
    EXPECT_GT(ratio, previous);
    EXPECT_LT(ratio, R(1));
    previous = ratio;
  }
  EXPECT_GT(previous, R(99, 100));
}

}  // namespace

}  // namespace test_thm_suboptact
