// Sweeps of the closed-loop and appendix results: thm:ddyn-con and
// prop:comparetight (thm:optvar, thm:optvartight and thm:ssf-bound join once
// their constructions and properties land).
#include <random>

#include "constructions/prop_comparetight.hpp"
#include "properties/bounds.hpp"
#include "properties/determinism.hpp"
#include "properties/olc.hpp"
#include "properties/suboptimality.hpp"
#include "reports/sweep_util.hpp"
#include "solvers/chunk_values.hpp"

namespace olc::reports::detail {

namespace {

// T' = (1 - e) delta_f + e T: a random instance made e-deterministic, e drawn
// from {0, 1/20, 1/10, 1/4} and f(s, a) uniformly by the seed.
Instance<Rational> near_deterministic(std::uint64_t seed, const random::RandomInstanceOptions& o) {
  auto instance = random::random_instance(seed, o);
  auto& mdp = instance.mdp;
  std::mt19937_64 rng(seed * 0xD1B54A32D192ED03ull + 11);
  const Rational levels[] = {Rational(0), Rational(1, 20), Rational(1, 10), Rational(1, 4)};
  const Rational e = levels[std::uniform_int_distribution<int>(0, 3)(rng)];
  std::uniform_int_distribution<int> pick(0, mdp.num_states() - 1);
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a) {
      auto old = mdp.next(s, a);
      mdp.transitions[mdp.index(s, a)].clear();
      set_transition(mdp, s, a, pick(rng), Rational(1) - e);
      for (const auto& t : old) set_transition(mdp, s, a, t.next, e * t.probability);
    }
  return instance;
}

Sweep ddyn_con() {
  Sweep s;
  s.label = "thm:ddyn-con";
  s.title = "near-deterministic dynamics are weakly OLC";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.statement =
      "If T is eps-deterministic, any data D collected from the MDP is weakly eps_h-OLC for every "
      "eps_h >= 3 (1 - (1-eps)^(h-1)): the least such eps_h is at most that bound.";
  s.actual_text = "weak eps_h-OLC of D";
  s.bound_text = "3 (1 - (1-eps)^(h-1))";
  s.columns = instance_columns();
  s.columns.push_back({"eps", ColumnType::rational, "the least eps for which T is eps-deterministic, computed"});
  s.notes =
      "Random instances whose T is mixed with a random deterministic f: T' = (1-e) delta_f + e T, e in "
      "{0, 1/20, 1/10, 1/4} by seed; eps is computed on T' (properties/determinism.hpp), actual is the least "
      "weak eps_h of the instance's random data.";
  s.default_count = 40;
  s.default_seed = 401;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions& o) {
    auto instance = near_deterministic(seed, o);
    const auto& mdp = instance.mdp;
    Cells c;
    describe(instance, c);
    const Rational eps = determinism(mdp).eps;
    c["eps"] = eps;
    c["bound"] = bounds::ddyn_con(instance.h, eps);
    c["actual"] = open_loop_consistency(mdp, instance.data, instance.h, {false}).weak_eps;
    return c;
  };
  return s;
}

Sweep comparetight() {
  Sweep s;
  s.label = "prop:comparetight";
  s.title = "worst case of n-step return backup";
  s.kind = Kind::tightness;
  s.relation = Relation::equal;
  s.statement =
      "For n > 1, delta~_n in (0, gamma - gamma^n), sigma in (0, delta~_n/(1-gamma)) there is a delta~_n-optimal D "
      "covering D*'s (s_t, a_t) with V+_ac(X) - V+_n(X) = delta~_n/(1-gamma) - sigma and V* = V+_ac on "
      "supp(P_D*(s_t)).";
  s.actual_text = "V+_ac(X) - V+_n(X)";
  s.bound_text = "delta~_n/(1-gamma) - sigma at the computed delta~_n";
  s.parameters = {{"n", true, "n-step backup length", "2,3"},
                  {"h", true, "critic chunk length", "2"},
                  {"gamma", false, "discount", "1/2,9/10"},
                  {"dt_frac", false, "delta~_n / (gamma - gamma^n), in (0,1)", "1/10:9/10:1/5"},
                  {"sigma_frac", false, "sigma / (delta~_n/(1-gamma)), in (0,1)", "1/2"}};
  s.columns = {{"delta_tilde", ColumnType::rational, "the stated delta~_n"},
               {"sigma", ColumnType::rational, "sigma"},
               {"delta_tilde_n", ColumnType::rational, "D is delta~_n-optimal: max loss, computed"},
               {"delta_is_stated", ColumnType::flag, "computed delta~_n equals the stated one", true},
               {"optimal", ColumnType::flag, "D* plays only actions attaining V* (computed)", true},
               {"covers", ColumnType::flag, "supp(P_D(s_t, a_t)) contains supp(P_D*(s_t, a_t))", true},
               {"v_star_is_v_plus", ColumnType::flag, "V* = V+_ac on supp(P_D*(s_t))", true}};
  s.x_axis = "delta_tilde_n";
  s.x_parameter = "dt_frac";
  s.notes =
      "Erratum (reports/errata/prop_comparetight.md): with fig:ns-example's MDP the data is only "
      "delta~/(1-gamma)-optimal; the corrected reading (X's action 0 loops with the loss, step-indexed data) "
      "attains the statement on its whole range.";
  s.check_point = [](const Point& p) {
    std::string why = require(p.at("n") >= 2, "the range of delta~_n is empty for n = 1");
    if (why.empty()) why = require(p.at("h") >= 1, "h >= 1");
    if (why.empty()) why = in_unit_interval(p, "gamma", true, true);
    for (const char* f : {"dt_frac", "sigma_frac"})
      if (why.empty()) why = in_unit_interval(p, f, true, true);
    return why;
  };
  s.evaluate = [](const Point& p) {
    const int n = as_int(p.at("n")), h = as_int(p.at("h"));
    const Rational gamma = p.at("gamma");
    const Rational delta_tilde = p.at("dt_frac") * (gamma - power(gamma, n));
    const Rational sigma = p.at("sigma_frac") * delta_tilde / (1 - gamma);
    auto instance = constructions::prop_comparetight<Rational>(n, h, gamma, delta_tilde, sigma);
    const auto& mdp = instance.mdp;
    const auto& star = *instance.data_star;
    const int x = 0;
    auto opt = optimal_values(mdp);
    auto sub = data_suboptimality(mdp, instance.data, n, opt.V, opt.Q);
    auto fp = chunked_fixed_point(mdp, instance.data, h);
    auto plus = chunk_policy_value(mdp, fp.best);
    auto nstep = nstep_fixed_point(mdp, instance.data, n);
    auto v_n = closed_loop_value(mdp, nstep.best);
    if (!plus.exact_at(x) || !v_n.exact_at(x)) throw std::runtime_error("V+_ac(X) or V+_n(X) is an interval");
    bool equal = true;
    for (int st : support_states(star))
      equal =
          equal && plus.exact_at(st) && plus.lo[static_cast<std::size_t>(st)] == opt.V[static_cast<std::size_t>(st)];
    Cells c;
    c["delta_tilde"] = delta_tilde;
    c["sigma"] = sigma;
    c["delta_tilde_n"] = sub.delta_tilde;
    c["delta_is_stated"] = sub.delta_tilde == delta_tilde;
    c["optimal"] = !not_optimal_witness(mdp, star, std::max(h, n), opt);
    c["covers"] = pair_support_contains(mdp, instance.data, star);
    c["v_star_is_v_plus"] = equal;
    c["bound"] = bounds::comparetight(gamma, sub.delta_tilde, sigma);
    c["actual"] = plus.lo[x] - v_n.lo[x];
    c["in_scope"] = rewards_in_unit_interval(mdp);
    return c;
  };
  return s;
}

}  // namespace

void add_closed_loop_sweeps(std::vector<Sweep>& out) {
  out.push_back(ddyn_con());
  out.push_back(comparetight());
}

}  // namespace olc::reports::detail
