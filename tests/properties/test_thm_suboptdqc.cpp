// thm:suboptdqc: V*(s_t) - V-bullet(s_t) <= (bound of thm:suboptact)/(1-gamma)
// for s_t in supp(P_D*(s_t)), under the hypotheses of thm:suboptact (eps = the
// larger strong eps of D and D*, D* optimal, chunk supports). pi-bullet plays
// the first action of pi+_ac, and is defined on supp(P_D(s_t)) only (F1,
// reports/errata/thm_suboptdqc.md): where closed-loop execution leaves
// supp(P_D*(s_t)) the proof's recursion has no hypothesis to stand on, and the
// worst continuation can break the bound (the tightness construction does).
// The corrected statement adds: closed-loop execution from supp(P_D*(s_t))
// stays in supp(P_D*(s_t)). Every hypothesis is the module's
// (properties/results/thm_suboptdqc.hpp); the bound is asserted where they
// all hold, and the instances where only thm:suboptact's hold are counted.
#include <gtest/gtest.h>

#include <iostream>

#include "constructions/thm_suboptactight.hpp"
#include "properties/bounds.hpp"
#include "support/chunked_checks.hpp"
#include "support/chunked_search.hpp"

using namespace olc;
using namespace olc::test::chunked;
using R = Rational;

namespace test_thm_suboptdqc {
namespace {

struct Result {
  bool suboptact_scope = false;  // the hypotheses of thm:suboptact hold
  bool in_scope = false;         // ... and closed-loop execution stays in supp(P_D*(s_t)): all of thm:suboptdqc's
  int corrected = 0;             // states s_t of supp(P_D*(s_t)) in scope (the bound asserted)
  int outside = 0;               // states s_t of instances where execution leaves supp(P_D*(s_t))
  int outside_violations = 0;    // ... where the worst continuation breaks the bound
  double ratio = 0;              // max over the states in scope of (V* - V-bullet)/bound
};

Result evaluate(const Instance<R>& instance, const DataDistribution<R>& star, const OptimalValues<R>& opt,
                const std::string& what) {
  Result out;
  const auto with_data_star = with_star(instance, star);
  const auto a = chunked_facts(with_data_star);
  const auto hyp = results::thm_suboptdqc_hypotheses(a);
  if (!hold(hyp.suboptact)) return out;
  out.suboptact_scope = true;
  out.in_scope = hold(hyp);
  const auto& mdp = instance.mdp;
  const auto& bullet = a.v_bullet;
  const R bound = bounds::suboptdqc(mdp.gamma, instance.h, hyp.suboptact.eps);
  for (int s : support_states(star)) {
    const R gap = opt.V[static_cast<std::size_t>(s)] - bullet.lo[static_cast<std::size_t>(s)];
    if (out.in_scope) {
      ++out.corrected;
      EXPECT_LE(gap, bound) << what << " state " << mdp.state_names[static_cast<std::size_t>(s)];
      if (bound > 0) out.ratio = std::max(out.ratio, to_double(gap / bound));
    } else {
      ++out.outside;
      if (gap > bound) ++out.outside_violations;
    }
  }
  return out;
}

Result evaluate(const SteeredInstance& x, const std::string& what) { return evaluate(x.instance, x.star, x.opt, what); }

SteeredOptions options_for(std::uint64_t seed) {
  SteeredOptions o;
  o.full_support = seed % 4 != 0;
  return o;
}

TEST(Suboptdqc, SteeredRandomInstances) {
  int in_scope = 0, suboptact_scope = 0, total = 0, corrected = 0, outside = 0, violations = 0;
  double best = 0;
  std::uint64_t best_seed = 0;
  for (std::uint64_t seed = 1; in_scope < 1000 && total < 2000; ++seed) {
    auto x = steered_instance(seed, options_for(seed));
    ++total;
    auto r = evaluate(x, "seed " + std::to_string(seed));
    if (r.suboptact_scope) ++suboptact_scope;
    outside += r.outside;
    violations += r.outside_violations;
    if (!r.in_scope) continue;
    ++in_scope;
    corrected += r.corrected;
    if (r.ratio > best) best = r.ratio, best_seed = seed;
  }
  std::cout << "[thm:suboptdqc] " << in_scope << " in scope of " << total << " (" << 100.0 * in_scope / total << "%), "
            << corrected << " states; thm:suboptact's hypotheses alone hold on " << suboptact_scope
            << ", where closed-loop execution leaves supp(D*) from " << outside << " states (" << violations
            << " break the bound for the worst continuation); largest (V* - V-bullet)/bound = " << best << " (seed "
            << best_seed << ")\n";
  EXPECT_GE(in_scope, 1000);
  // The corrected statement was checked: at least one state of supp(P_D*(s_t)) per instance in scope.
  EXPECT_GE(corrected, in_scope);
}

TEST(Suboptdqc, HillClimbOnRatio) {
  climb_on_ratio(
      "thm:suboptdqc", [](const SteeredInstance& y, const std::string& what) { return evaluate(y, what); },
      options_for(1));
}

// On the tightness construction (whose closed-loop execution leaves the data
// at Y1, Y~1) with perturbed internals: X0 is outside the corrected scope,
// and the worst continuation there breaks the bound.
TEST(Suboptdqc, ConstructionOutsideAndInsideTheCorrectedScope) {
  std::mt19937_64 rng(11);
  auto frac = [&](int lo, int hi, int den) { return R(std::uniform_int_distribution<int>(lo, hi)(rng), den); };
  int outside = 0, violations = 0;
  for (int i = 0; i < 60; ++i) {
    constructions::SuboptactTightParameters p;
    p.h = std::uniform_int_distribution<int>(2, 4)(rng);
    const R gamma = frac(1, 19, 20), eps = frac(1, 19, 100);
    const R c1 = eps / 2 * frac(1, 9, 10), c2 = 2 * eps * gamma * frac(1, 9, 10), c4 = c1 + (eps - c1) * frac(1, 9, 10);
    constructions::SuboptactTightInternals<R> in;
    if (i % 2) in.y_deficit = frac(0, 10, 10);
    auto instance = constructions::thm_suboptactight<R>(p, gamma, eps, c1, c2, eps / 4, c4, R(1, 2), in);
    auto opt = optimal_values(instance.mdp);
    auto r = evaluate(instance, *instance.data_star, opt, "construction " + std::to_string(i));
    ASSERT_TRUE(r.suboptact_scope);
    outside += r.outside;
    violations += r.outside_violations;
  }
  std::cout << "[thm:suboptdqc] construction: " << outside << " states outside the corrected scope, " << violations
            << " break the bound for the worst continuation\n";
  EXPECT_GT(violations, 0);
}

}  // namespace

}  // namespace test_thm_suboptdqc
