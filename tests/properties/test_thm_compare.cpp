// thm:compare: V+_ac(s_t) - Vhat+_n(s_t) >= delta_n/(1-gamma^n) - (bound of
// thm:suboptact) for s_t in supp(P_D*(s_t)). The hypotheses are the module's
// (properties/results/thm_compare.hpp, the corrected statement): the proof
// goes through thm:suboptact, so D and D* strongly eps-OLC, D* optimal and the
// chunk-support inclusion, eps the larger of the two strong eps; n > 1 and
// delta_n (def:suboptdata). The statement as written asks D strongly OLC and
// supp(P_D(s_t)) >= supp(P_D*(s_t)) (the analysis's state_support_gap); its
// failures there are counted. The suite's own delta_n (from Q*, V* and
// P_D(. | s_t, a_t)) is checked against the module's. V+_ac is the worst end
// of its interval. Reported ratio: (delta_n/(1-gamma^n) - (V+_ac - Vhat+_n))
// over the thm:suboptact bound, which the statement says is at most 1.
#include <gtest/gtest.h>

#include <iostream>

#include "constructions/thm_suboptactight.hpp"
#include "properties/bounds.hpp"
#include "properties/suboptimality.hpp"
#include "support/chunked_checks.hpp"
#include "support/chunked_search.hpp"

using namespace olc;
using namespace olc::test::chunked;
using R = Rational;

namespace test_thm_compare {
namespace {

struct Result {
  bool in_scope = false;
  bool positive_delta = false;
  double ratio = -1e300;
  // The statement's own hypotheses only (D strongly OLC with its own eps,
  // state-support inclusion): how often the inequality fails there.
  bool stated_scope = false;
  int stated_violations = 0;
};

Result evaluate(const Instance<R>& instance, const DataDistribution<R>& star, const OptimalValues<R>& opt,
                const std::string& what) {
  Result out;
  const auto with_data_star = with_star(instance, star);
  const auto a = chunked_facts(with_data_star);
  const auto hyp = results::thm_compare_hypotheses(a);
  const auto& suboptact = hyp.suboptact;
  const auto& mdp = instance.mdp;
  const int h = instance.h, n = instance.n;
  if (a.state_support_gap) return out;
  out.stated_scope = true;
  if (auto missing = a.missing({"Vhat+_n"})) throw std::runtime_error(what + ": not evaluated: " + *missing);
  const auto& vplus = a.v_plus_ac;
  const auto& nstep = a.nstep;
  const R dn = delta_n(mdp, instance.data, n, opt);
  out.positive_delta = dn > 0;
  // Two independent computations of def:suboptdata agree, and the module's delta_n is it.
  EXPECT_EQ(dn, data_suboptimality(mdp, instance.data, n, opt.V, opt.Q).delta) << what;
  EXPECT_EQ(dn, *hyp.suboptimality.constant) << what;
  const R stated_bound = bounds::compare(mdp.gamma, h, n, *suboptact.data_strong_olc.constant, dn);
  const R bound = bounds::compare(mdp.gamma, h, n, suboptact.eps, dn);
  const R subopt = bounds::suboptact(mdp.gamma, h, suboptact.eps);
  out.in_scope = hold(hyp);
  // lemma:ns: Q*(s, a) >= Qhat+_n(s, a) + delta_n/(1-gamma^n) on supp(P_D(s_t, a_t)), hence V* >= Vhat+_n + the same.
  const R shift = dn / (R(1) - power(mdp.gamma, n));
  for (const auto& [sa, q] : nstep.Q)
    EXPECT_GE(opt.Q[mdp.index(sa.first, sa.second)], q + shift) << what << " lemma:ns";
  for (const auto& [s, v] : nstep.V) EXPECT_GE(opt.V[static_cast<std::size_t>(s)], v + shift) << what << " lemma:ns";
  for (int s : support_states(star)) {
    const R lhs = vplus.lo[static_cast<std::size_t>(s)] - nstep.V.at(s);
    if (lhs < stated_bound) {
      ++out.stated_violations;
      if (std::getenv("OLC_VERBOSE"))
        std::cout << what << " stated-only violation at " << mdp.state_names[static_cast<std::size_t>(s)] << ": lhs "
                  << to_double(lhs) << " bound " << to_double(stated_bound) << " epsD "
                  << to_text(*suboptact.data_strong_olc.constant) << " epsStar "
                  << to_text(*suboptact.star_strong_olc.constant) << " gap "
                  << (holds(suboptact.chunk_support) ? "-" : suboptact.chunk_support.witness) << " dn " << to_text(dn)
                  << "\n";
    }
    if (!out.in_scope) continue;
    EXPECT_GE(lhs, bound) << what << " state " << mdp.state_names[static_cast<std::size_t>(s)];
    if (subopt > 0) out.ratio = std::max(out.ratio, to_double((dn / (R(1) - power(mdp.gamma, n)) - lhs) / subopt));
  }
  return out;
}

Result evaluate(const SteeredInstance& x, const std::string& what) { return evaluate(x.instance, x.star, x.opt, what); }

SteeredOptions options_for(std::uint64_t seed) {
  SteeredOptions o;
  o.full_support = seed % 5 != 0;
  // A third of the instances without D* in D: more sub-optimal data.
  o.star_in_data = seed % 3 == 0 ? 0.5 : 0.95;
  return o;
}

TEST(Compare, SteeredRandomInstances) {
  int in_scope = 0, total = 0, positive = 0, stated = 0, stated_violations = 0;
  double best = -1e300;
  std::uint64_t best_seed = 0;
  for (std::uint64_t seed = 1; in_scope < 1000 && total < 2000; ++seed) {
    auto x = steered_instance(seed, options_for(seed));
    ++total;
    auto r = evaluate(x, "seed " + std::to_string(seed));
    if (r.stated_scope) ++stated, stated_violations += r.stated_violations;
    if (!r.in_scope) continue;
    ++in_scope;
    if (r.positive_delta) ++positive;
    if (r.ratio > best) best = r.ratio, best_seed = seed;
  }
  std::cout << "[thm:compare] " << in_scope << " in scope of " << total << " (" << 100.0 * in_scope / total << "%), "
            << positive << " with delta_n > 0; largest (delta_n/(1-gamma^n) - (V+_ac - Vhat+_n))/suboptact = " << best
            << " (seed " << best_seed << "); with the statement's hypotheses only: " << stated << " instances, "
            << stated_violations << " failing states\n";
  EXPECT_GE(in_scope, 1000);
}

TEST(Compare, HillClimbOnRatio) {
  climb_on_ratio(
      "thm:compare", [](const SteeredInstance& y, const std::string& what) { return evaluate(y, what); },
      options_for(1));
}

// F3: the statement's hypotheses (D strongly eps-OLC, delta_n-sub-optimal,
// supp(P_D(s_t)) >= supp(P_D*(s_t))) are not enough. One state s, a0 (reward
// 1) and a1 (reward 0) both loop; D plays a1, D* plays a0: both are strongly
// 0-OLC, both start at s, delta_n = (gamma - gamma^n)/(1-gamma) > 0, but
// V+_ac - Vhat+_n = 0 < delta_n/(1-gamma^n). With thm:suboptact's chunk-support
// inclusion (D also plays a0) the inequality holds.
TEST(Compare, StateSupportInclusionIsNotEnough) {
  const R gamma(1, 2);
  for (int h : {2, 3}) {
    Instance<R> instance;
    instance.h = instance.n = h;
    instance.mdp = make_mdp<R>({"s"}, {"a0", "a1"}, gamma);
    for (int a = 0; a < 2; ++a) set_transition(instance.mdp, 0, a, 0, R(1));
    set_reward(instance.mdp, 0, 0, R(1));
    auto component = [&](const std::string& name, int action) {
      Component<R> c;
      c.name = name;
      c.weight = R(1);
      c.start[0] = R(1);
      MarkovBehaviour<R> b;
      b.steps.resize(1);
      b.steps[0].at_state = {{{action, R(1)}}};
      c.behaviour = std::move(b);
      return c;
    };
    instance.data.components.push_back(component("bad", 1));
    DataDistribution<R> star;
    star.components.push_back(component("optimal", 0));
    auto opt = optimal_values(instance.mdp);
    const auto with_data_star = with_star(instance, star);
    const auto a = chunked_facts(with_data_star);
    const auto hyp = results::thm_compare_hypotheses(a).suboptact;
    EXPECT_EQ(*hyp.data_strong_olc.constant, R(0));
    EXPECT_EQ(*hyp.star_strong_olc.constant, R(0));
    EXPECT_FALSE(a.state_support_gap);
    EXPECT_TRUE(holds(hyp.star_optimal)) << hyp.star_optimal.witness;
    ASSERT_EQ(hyp.chunk_support.holds, Truth::no);
    const R dn = delta_n(instance.mdp, instance.data, h, opt);
    EXPECT_EQ(dn, (gamma - power(gamma, h)) / (R(1) - gamma));
    auto fp = chunked_fixed_point(instance.mdp, instance.data, h);
    auto vplus = chunk_policy_value(instance.mdp, fp.best);
    auto nstep = nstep_fixed_point(instance.mdp, instance.data, h);
    const R lhs = vplus.lo[0] - nstep.V.at(0);
    EXPECT_EQ(lhs, R(0));
    EXPECT_LT(lhs, bounds::compare(gamma, h, h, hyp.eps, dn));
    // The corrected statement: with D* inside D's chunk support it holds.
    instance.data.components.push_back(component("optimal", 0));
    auto r = evaluate(instance, star, opt, "repaired");
    EXPECT_TRUE(r.in_scope);
  }
}

// On the tightness construction (n = h and n = 2h) with perturbed internals.
TEST(Compare, PerturbedConstruction) {
  std::mt19937_64 rng(13);
  auto frac = [&](int lo, int hi, int den) { return R(std::uniform_int_distribution<int>(lo, hi)(rng), den); };
  double best = -1e300;
  int in_scope = 0;
  for (int i = 0; i < 80; ++i) {
    constructions::SuboptactTightParameters p;
    p.h = std::uniform_int_distribution<int>(2, 4)(rng);
    const R gamma = frac(1, 19, 20), eps = frac(1, 19, 100);
    const R c1 = eps / 2 * frac(1, 9, 10), c2 = 2 * eps * gamma * frac(1, 9, 10), c4 = c1 + (eps - c1) * frac(1, 9, 10);
    constructions::SuboptactTightInternals<R> in;
    if (i % 2) in.y_deficit = frac(0, 10, 10);
    if (i % 3) in.vartheta = frac(1, 9, 10);
    auto instance = constructions::thm_suboptactight<R>(p, gamma, eps, c1, c2, eps / 4, c4, R(1, 2), in);
    instance.n = p.h * (1 + i % 2);
    auto opt = optimal_values(instance.mdp);
    auto r = evaluate(instance, *instance.data_star, opt, "construction " + std::to_string(i));
    if (r.in_scope) ++in_scope, best = std::max(best, r.ratio);
  }
  std::cout << "[thm:compare] perturbed construction: " << in_scope << " of 80 in scope, largest ratio " << best
            << "\n";
  EXPECT_GT(in_scope, 40);
}

}  // namespace

}  // namespace test_thm_compare
