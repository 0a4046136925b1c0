// Sweeps of the closed-loop and appendix results: thm:optvar,
// thm:optvartight, thm:ddyn-con, prop:comparetight, thm:ssf-bound.
#include <random>

#include "constructions/prop_comparetight.hpp"
#include "constructions/thm_optvar_covered_loop.hpp"
#include "constructions/thm_optvartight.hpp"
#include "mdp/chunk_tree.hpp"
#include "mdp/json_io.hpp"
#include "properties/analysis.hpp"
#include "properties/bounds.hpp"
#include "reports/ssf_search_instance.hpp"
#include "reports/sweep_util.hpp"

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
    const auto instance = near_deterministic(seed, o);
    const auto a = compute_facts(instance, {.chunks = false, .limits = {}});
    const auto hypotheses = results::thm_ddyn_con_hypotheses(a);
    const auto row = results::thm_ddyn_con(a);
    Cells c;
    describe(instance, c);
    c["eps"] = constant(hypotheses.determinism);
    c["bound"] = main_check(row).bound;
    c["actual"] = main_check(row).actual.hi;  // the weak eps_h of D
    c["in_scope"] = hypotheses_hold(hypotheses);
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
    const auto instance = constructions::prop_comparetight<Rational>(n, h, gamma, delta_tilde, sigma);
    const auto a = compute_facts(instance);
    require_facts(a, {"V+_ac", "V+_n"});
    // prop:comparetight's one hypothesis is delta~_n; D* optimal is the shared
    // hypothesis of the results on D* (properties/results/common.hpp).
    const Rational dt = constant(results::prop_comparetight(a).hypotheses.at(0));
    const auto& star = a.data_star.data;
    const auto& plus = a.v_plus_ac;
    const auto& v_n = a.v_plus_n;
    const int x = 0;
    if (!plus.exact_at(x) || !v_n.exact_at(x)) throw std::runtime_error("V+_ac(X) or V+_n(X) is an interval");
    bool equal = true;
    for (int st : support_states(star))
      equal = equal && plus.exact_at(st) &&
              plus.lo[static_cast<std::size_t>(st)] == a.optimal.V[static_cast<std::size_t>(st)];
    Cells c;
    c["delta_tilde"] = delta_tilde;
    c["sigma"] = sigma;
    c["delta_tilde_n"] = dt;
    c["delta_is_stated"] = dt == delta_tilde;
    c["optimal"] = holds(results::star_optimal(a));
    c["covers"] = pair_support_contains(instance.mdp, instance.data, star);
    c["v_star_is_v_plus"] = equal;
    c["bound"] = bounds::comparetight(gamma, dt, sigma);
    c["actual"] = plus.lo[x] - v_n.lo[x];
    c["in_scope"] = rewards_in_unit_interval(instance.mdp);
    return c;
  };
  return s;
}

// thm:optvar as corrected, on the covered castle + lottery loop
// (constructions/thm_optvar_covered_loop.hpp): every hypothesis computed,
// coverage included; actual equals the family's closed form, which tends to
// the corrected bound as the closeness k grows.
Sweep optvar() {
  Sweep s;
  s.label = "thm:optvar";
  s.title = "closed-loop AC policy under bounded optimality variability";
  s.kind = Kind::tightness;
  s.relation = Relation::equal;
  s.has_target = true;
  s.statement =
      "Corrected (reports/errata/thm_optvar.md): if D is a mixture of D* (collected by an optimal policy) and "
      "components D_i, every component with local optimality variability <= theta^L given (s_t, a_t), D with "
      "global variability <= theta^G given (s_t, a_{t:t+h}), and pi-bullet and D's segments stay in "
      "supp(P_D*(s_t)), then for every s_t in supp(P_D*(s_t)): V*(s_t) - V-bullet(s_t) <= "
      "(theta^L + theta^G)/((1-gamma)(1-gamma^h)). The castle + lottery loop meets every hypothesis and attains "
      "its closed form, which tends to that bound as k grows: the corrected bound is tight.";
  s.actual_text = "max over supp(P_D*(s_t)) of V* - V-bullet (at X)";
  s.bound_text = "(thL + thG)/((1-gamma)(1-gamma^h)) at the computed theta^L, theta^G";
  s.target_text = "the family's closed form (reports/errata/thm_optvar.md), > (1 - 1/k) bound";
  s.parameters = {
      {"h", true, "critic chunk length", "2,3"},
      {"gamma", false, "discount", "1/2,9/10"},
      {"thL_frac", false, "theta^L / min((1-gamma^h)/2, (gamma-gamma^h)/(2(1-gamma)))", "3/4"},
      {"thG_frac", false, "theta^G / the same (thL_frac + thG_frac <= 1 keeps rewards in [0, 1])", "1/8"},
      {"k", true, "closeness: delta2 = (1-gamma)/(8k), D*'s castle share 1/(8k), slack 1/(8k)", "1,2,4,8,16,32"}};
  s.columns = {{"theta_L", ColumnType::rational, "local variability: max over components, computed"},
               {"theta_G", ColumnType::rational, "global variability of D, computed"},
               {"thetas_are_stated", ColumnType::flag, "computed theta^L, theta^G equal the parameters", true},
               {"hypotheses", ColumnType::flag,
                "every hypothesis of the corrected statement holds, coverage included (computed)", true},
               {"near", ColumnType::flag, "actual > (1 - 1/k) bound", true},
               {"printed", ColumnType::rational, "the bound as printed, thL/(1-gamma) + (thG + gamma^h min)/(...)"},
               {"above_printed", ColumnType::flag, "actual > the printed bound (it is false)"},
               {"state", ColumnType::text, "the state attaining actual"}};
  s.x_axis = "k";
  s.notes =
      "The castle of thm:optvartight underestimates Vhat+_ac by theta^G/(1-gamma^h) at X; a lottery state L "
      "whose lucky corridor of h - 1 states leads back to L overestimates it by theta^L/(1-gamma^h), and the "
      "lottery's fair price lets D* (started from every state, so the coverage holds) decline it. The ratio "
      "actual/bound tends to 1. Column above_printed: the rows where the printed bound fails (theta^L > theta^G; "
      "it is false with coverage too).";
  s.check_point = [](const Point& p) {
    std::string why = require(p.at("h") >= 2, "the theorem needs h > 1");
    if (why.empty()) why = in_unit_interval(p, "gamma", true, true);
    for (const char* f : {"thL_frac", "thG_frac"})
      if (why.empty()) why = require(p.at(f) > 0 && p.at(f) <= 1, std::string(f) + " must lie in (0, 1]");
    if (why.empty()) why = require(p.at("thL_frac") + p.at("thG_frac") <= 1, "thL_frac + thG_frac must be at most 1");
    if (why.empty()) why = require(p.at("k") >= 1, "k must be at least 1");
    return why;
  };
  s.evaluate = [](const Point& p) {
    const int h = as_int(p.at("h")), k = as_int(p.at("k"));
    const Rational g = p.at("gamma"), top = constructions::optvar_covered_loop_theta_top(g, h);
    const auto q =
        constructions::optvar_covered_loop_at_closeness(h, g, p.at("thL_frac") * top, p.at("thG_frac") * top, k);
    const auto instance = constructions::thm_optvar_covered_loop(q);
    const auto a = compute_facts(instance);
    // D* = the component flagged optimal (properties/results/thm_optvar.hpp).
    const auto hypotheses = results::thm_optvar_hypotheses(a);
    const auto row = results::thm_optvar(a);
    const Rational theta_l = constant(hypotheses.local_variability), theta_g = constant(hypotheses.global_variability);
    Cells c;
    put_check(row, instance.mdp, c);
    const Rational actual = std::get<Rational>(c["actual"]), bound = std::get<Rational>(c["bound"]);
    const Rational printed = bounds::optvar(g, h, theta_l, theta_g);
    c["theta_L"] = theta_l;
    c["theta_G"] = theta_g;
    c["thetas_are_stated"] = theta_l == q.theta_local && theta_g == q.theta_global;
    c["hypotheses"] = hypotheses_hold(hypotheses);
    c["near"] = actual > (1 - Rational(1, k)) * bound;
    c["printed"] = printed;
    c["above_printed"] = actual > printed;
    c["target"] = constructions::optvar_covered_loop_gap(q);
    c["in_scope"] = rewards_in_unit_interval(instance.mdp);
    c["note"] = interval_note(a.v_bullet, support_states(a.flagged));
    return c;
  };
  return s;
}

Sweep optvartight() {
  Sweep s;
  s.label = "thm:optvartight";
  s.title = "worst case of the closed-loop AC policy under bounded variability";
  s.kind = Kind::tightness;
  s.relation = Relation::equal;
  s.has_target = true;
  s.statement =
      "For h > 1, gamma in (0,1), theta^G, theta^L in (0, (gamma-gamma^h)/(4(1-gamma))], c in "
      "[0, (gamma-gamma^h)/(4(1-gamma^h))), sigma in (0, min(theta^G, theta^L)/(1-gamma)) the castle + flower MDP "
      "meets the hypotheses of thm:optvar with V*(X) - V-bullet(X) = (the bound of thm:optvar) - sigma and "
      "V*(X) - V+_ac(X) >= c/(1-gamma).";
  s.actual_text = "V*(X) - V-bullet(X)";
  s.bound_text = "the bound of thm:optvar at the computed theta^L, theta^G";
  s.target_text = "bound - sigma";
  s.parameters = {{"h", true, "critic chunk length", "2,3"},
                  {"gamma", false, "discount", "1/2,4/5"},
                  {"thL_frac", false, "theta^L / ((gamma-gamma^h)/(4(1-gamma)))", "1/16,1/8,1/4,1/2"},
                  {"thG_frac", false, "theta^G / ((gamma-gamma^h)/(4(1-gamma)))", "1/16,1/4"},
                  {"c_frac", false, "c / ((gamma-gamma^h)/(4(1-gamma^h)))", "1/2"},
                  {"sigma_frac", false, "sigma / (min(theta^G, theta^L)/(1-gamma))", "1/10"}};
  s.columns = {{"theta_L", ColumnType::rational, "local variability of D, computed"},
               {"theta_G", ColumnType::rational, "global variability of D, computed"},
               {"thetas_are_stated", ColumnType::flag, "computed theta^L, theta^G equal the parameters", true},
               {"optimal", ColumnType::flag, "D* attains V* (computed)", true},
               {"sigma", ColumnType::rational, "sigma"},
               {"ac_gap", ColumnType::rational, "V*(X) - V+_ac(X)"},
               {"ac_gap_holds", ColumnType::flag, "V*(X) - V+_ac(X) >= c/(1-gamma)", true}};
  s.x_axis = "theta_L";
  s.x_parameter = "thL_frac";
  s.notes =
      "Readings (reports/errata/thm_optvartight.md): the mixture alpha[(1-varsigma) D* + varsigma D-diamond] + "
      "(1-alpha) D-triangle, D-diamond optimal at step 0, varsigma near 1, the lucky branch's O(delta2) shifts "
      "absorbed by c2, c3, c4, the flower exits with action 3; the default grid keeps every reward in [0, 1].";
  s.check_point = [](const Point& p) {
    std::string why = require(p.at("h") >= 2, "the theorem needs h > 1");
    if (why.empty()) why = in_unit_interval(p, "gamma", true, true);
    for (const char* f : {"thL_frac", "thG_frac"})
      if (why.empty()) why = require(p.at(f) > 0 && p.at(f) <= 1, std::string(f) + " must lie in (0, 1]");
    if (why.empty()) why = require(p.at("c_frac") >= 0 && p.at("c_frac") < 1, "c_frac must lie in [0, 1)");
    if (why.empty()) why = in_unit_interval(p, "sigma_frac", true, true);
    return why;
  };
  s.evaluate = [](const Point& p) {
    constructions::OptvarTightParameters<Rational> q;
    q.h = as_int(p.at("h"));
    q.gamma = p.at("gamma");
    const Rational g = q.gamma, G = power(g, q.h), top = (g - G) / (4 * (1 - g));
    q.theta_local = p.at("thL_frac") * top;
    q.theta_global = p.at("thG_frac") * top;
    q.c = p.at("c_frac") * (g - G) / (4 * (1 - G));
    q.sigma = p.at("sigma_frac") * std::min(q.theta_local, q.theta_global) / (1 - g);
    const auto instance = constructions::thm_optvartight(q);
    const auto a = compute_facts(instance);
    require_facts(a, {"V+_ac", "V-bullet", "theta_G"});
    // D* = the component flagged optimal (properties/results/thm_optvar.hpp).
    const auto hypotheses = results::thm_optvar_hypotheses(a);
    const Rational theta_l = constant(hypotheses.local_variability), theta_g = constant(hypotheses.global_variability);
    const int h = q.h, x = 0;
    const auto& V = a.optimal.V;
    const auto& bullet = a.v_bullet;
    const auto& plus = a.v_plus_ac;
    if (!bullet.exact_at(x) || !plus.exact_at(x)) throw std::runtime_error("V-bullet(X) or V+_ac(X) is an interval");
    const Rational bound = bounds::optvar(g, h, theta_l, theta_g);
    Cells c;
    c["theta_L"] = theta_l;
    c["theta_G"] = theta_g;
    c["thetas_are_stated"] = theta_l == q.theta_local && theta_g == q.theta_global;
    c["optimal"] = holds(hypotheses.star_optimal);
    c["sigma"] = q.sigma;
    c["ac_gap"] = V[x] - plus.lo[x];
    c["ac_gap_holds"] = V[x] - plus.lo[x] >= q.c / (1 - g);
    c["bound"] = bound;
    c["target"] = bound - q.sigma;
    c["actual"] = V[x] - bullet.lo[x];
    c["in_scope"] = rewards_in_unit_interval(instance.mdp) && in_support(a.flagged, x);
    return c;
  };
  return s;
}

// The instance olc_search found hardest for thm:ssf-bound
// (reports/search/thm_ssf_bound.json: D = beta D* + (1 - beta) D°, D° open-loop
// chunks), redrawn by the seed: beta, D°'s chunk probabilities at each start
// (over a subset of the chunks found), and a share of D° given to D*'s most
// likely chunk there (which makes alpha of eq:ssf-bound-c2 positive). The MDP
// and D* stay as found (D* optimal).
Instance<Rational> ssf_search_family(std::uint64_t seed) {
  auto instance = read_instance_string(ssf_search_instance_json);
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 13);
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  const Rational betas[] = {Rational(1, 2), Rational(3, 4), Rational(11, 12)};
  const Rational shares[] = {Rational(0), Rational(1, 12), Rational(1, 6), Rational(1, 3)};
  const Rational beta = betas[pick(3)], share = shares[pick(4)];
  DataDistribution<Rational> star;
  for (const auto& component : instance.data.components)
    if (component.optimal) star.components.push_back(component);
  for (auto& component : instance.data.components) {
    if (component.optimal) {
      component.weight = beta;
      continue;
    }
    component.weight = 1 - beta;
    auto& chunks = std::get<OpenLoopBehaviour<Rational>>(component.behaviour);
    for (std::size_t st = 0; st < chunks.chunks_at.size(); ++st) {
      auto& at = chunks.chunks_at[st];
      if (at.empty()) continue;
      std::vector<WeightedChunk<Rational>> redrawn;
      for (const auto& [i, p] : random::random_distribution(rng, random::range(static_cast<int>(at.size())), 12))
        redrawn.push_back({at[static_cast<std::size_t>(i)].actions, (1 - share) * p});
      std::optional<ChunkLeaf<Rational>> likeliest;
      for_each_supported_chunk(instance.mdp, star, static_cast<int>(st), instance.segment_length(),
                               [&](const ChunkLeaf<Rational>& leaf) {
                                 if (!likeliest || leaf.probability > likeliest->probability) likeliest = leaf;
                               });
      if (share != 0 && likeliest) {
        redrawn.push_back({likeliest->actions, share});
      } else {
        for (auto& c : redrawn) c.probability /= 1 - share;
      }
      at = std::move(redrawn);
    }
  }
  return instance;
}

Sweep ssf_bound() {
  Sweep s;
  s.label = "thm:ssf-bound";
  s.title = "closed-loop execution without stochastic shortcuts";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.statement =
      "If D is alpha-open-loop mixed and M is free of theta_h-stochastic shortcuts, then for every s_t in "
      "supp(P_D*(s_t)): V*(s_t) - V-bullet(s_t) <= alpha/((1-gamma)^2 (1-gamma^h (1-alpha))) + "
      "theta_h gamma^h/((1-gamma)(1-gamma^h)).";
  s.actual_text = "max_s V* - V-bullet";
  s.bound_text = "alpha/((1-gamma)^2 (1-gamma^h(1-alpha))) + theta gamma^h/((1-gamma)(1-gamma^h))";
  s.columns = instance_columns();
  s.columns.push_back({"beta", ColumnType::rational, "weight of D* in D"});
  s.columns.push_back({"alpha", ColumnType::rational, "least alpha of the open-loop data mix, computed"});
  s.columns.push_back(
      {"theta", ColumnType::rational, "least theta_h free of stochastic shortcuts (discounted), computed"});
  s.columns.push_back({"optimal", ColumnType::flag, "D* attains V* (computed)"});
  s.columns.push_back({"open_loop_olc", ColumnType::flag, "D° is strongly OLC (eps 0, computed)"});
  s.columns.push_back({"state", ColumnType::text, "the state attaining actual"});
  s.notes =
      "The instance olc_search found hardest (reports/search/thm_ssf_bound.json, ratio 0.362: 3 states, "
      "2 actions, h = 2, gamma = 13/20) with, by seed, beta in {1/2, 3/4, 11/12}, D°'s chunk probabilities at "
      "each start redrawn (multiples of 1/12 over a subset of the chunks found) and a share in {0, 1/12, 1/6, "
      "1/3} of D° moved to D*'s likeliest chunk there (so alpha > 0); the MDP and D* are kept, so D* stays "
      "optimal (the random-instance options do not apply). alpha by properties/open_loop_mix.hpp, "
      "theta by properties/shortcuts.hpp in the discounted form the proof of lemma:ss-bound uses "
      "(reports/errata/def_ss.md).";
  s.default_count = 30;
  s.default_seed = 601;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions&) {
    const auto instance = ssf_search_family(seed);
    const auto& mdp = instance.mdp;
    // D* and D°: the components flagged optimal and open_loop (properties/results/thm_ssf_bound.hpp).
    const auto a = compute_facts(instance);
    const auto hypotheses = results::thm_ssf_bound_hypotheses(a);
    Cells c;
    describe(instance, c);
    Rational beta(0);
    for (const auto& component : instance.data.components)
      if (component.optimal) beta = component.weight;
    c["beta"] = beta;
    c["alpha"] = constant(hypotheses.alpha);
    c["theta"] = constant(hypotheses.shortcuts);
    c["optimal"] = holds(hypotheses.star_optimal);
    c["open_loop_olc"] = holds(hypotheses.open_loop_consistent);
    put_check(results::thm_ssf_bound(a), mdp, c);
    c["in_scope"] = hypotheses_hold(hypotheses) && rewards_in_unit_interval(mdp);
    c["note"] = interval_note(a.v_bullet, support_states(a.open_loop_mix.star));
    return c;
  };
  return s;
}

}  // namespace

void add_closed_loop_sweeps(std::vector<Sweep>& out) {
  out.push_back(optvar());
  out.push_back(optvartight());
  out.push_back(ddyn_con());
  out.push_back(comparetight());
  out.push_back(ssf_bound());
}

}  // namespace olc::reports::detail
