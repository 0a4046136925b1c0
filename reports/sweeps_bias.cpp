// Sweeps of the value-bias results: thm:bcvbias, thm:bcvbiastight,
// corollary:vb, corollary:vbtight.
#include "constructions/corollary_vbtight.hpp"
#include "constructions/thm_bcvbiastight.hpp"
#include "properties/analysis.hpp"
#include "properties/bounds.hpp"
#include "reports/sweep_util.hpp"

namespace olc::reports::detail {

namespace {

Sweep bcvbias() {
  Sweep s;
  s.label = "thm:bcvbias";
  s.title = "AC value bias under weak OLC";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.statement =
      "If D is weakly eps_h-open-loop consistent, then for every s_t in supp(P_D(s_t)): "
      "abs(V_ac(s_t) - Vhat_ac(s_t)) <= gamma eps_h / ((1-gamma)(1-(1-eps_h) gamma^h)).";
  s.actual_text = "max_s abs(V_ac - Vhat_ac)";
  s.bound_text = "gamma eps / ((1-gamma)(1-(1-eps) gamma^h))";
  s.columns = instance_columns();
  s.columns.push_back({"eps", ColumnType::rational, "weak eps_h-OLC of D, computed (properties/olc.hpp)"});
  s.columns.push_back({"state", ColumnType::text, "the state attaining actual"});
  s.notes =
      "Random instances of mdp/random_instances.hpp (data starts in every state, so Vhat_ac is defined "
      "everywhere); eps is the least weak eps for which def:olc holds.";
  s.default_count = 40;
  s.default_seed = 1;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions& o) {
    const auto instance = random::random_instance(seed, o);
    const auto a = compute_facts(instance, {.chunks = false, .limits = {}});
    const auto hypotheses = results::thm_bcvbias_hypotheses(a);
    Cells c;
    describe(instance, c);
    c["eps"] = constant(hypotheses.weak_olc);
    put_check(results::thm_bcvbias(a), instance.mdp, c);
    c["in_scope"] = hypotheses_hold(hypotheses) && rewards_in_unit_interval(instance.mdp);
    return c;
  };
  return s;
}

Sweep bcvbiastight() {
  Sweep s;
  s.label = "thm:bcvbiastight";
  s.title = "worst-case AC value bias, both signs";
  s.kind = Kind::tightness;
  s.relation = Relation::equal;
  s.statement =
      "For h > 1, gamma in [0,1), eps_h in [0,1/2] the 2h-state MDP of proof:bcvbiastight, with D collected by "
      "its optimal policy from X0, is weakly eps_h-OLC (eps_h = 2 delta (1-delta)) and attains "
      "Vhat_ac(X0) - V_ac(X0) = gamma eps_h / ((1-gamma)(1-(1-eps_h) gamma^h)); with the rewards flipped, "
      "V_ac(X0) - Vhat_ac(X0) attains the same value.";
  s.actual_text = "signed bias at X0 (flip=0: Vhat_ac - V_ac, flip=1: V_ac - Vhat_ac)";
  s.bound_text = "gamma eps / ((1-gamma)(1-(1-eps) gamma^h)) at the computed eps";
  s.parameters = {{"h", true, "critic chunk length", "2,3,5"},
                  {"gamma", false, "discount", "1/2,9/10"},
                  {"delta", false, "branch probability; eps_h = 2 delta (1 - delta)", "0:1/2:1/20"},
                  {"flip", true, "0: rewards as written, 1: rewards flipped (the other sign)", "0,1"}};
  s.columns = {{"eps", ColumnType::rational, "weak eps_h-OLC of D, computed"},
               {"eps_stated", ColumnType::rational, "2 delta (1 - delta), the proof's eps_h"},
               {"eps_is_stated", ColumnType::flag, "computed eps equals 2 delta (1 - delta)", true}};
  s.x_axis = "eps";
  s.x_parameter = "delta";
  s.notes =
      "Erratum (reports/errata/thm_bcvbiastight.md): the delta-branch X0 -> X~1 must be included (i = 0), "
      "and flipping the rewards flips r(Z) too.";
  s.check_point = [](const Point& p) {
    std::string why = require(p.at("h") >= 2, "the theorem needs h > 1");
    if (why.empty()) why = in_unit_interval(p, "gamma", false, true);
    if (why.empty()) why = in_unit_interval(p, "delta", false, false);
    if (why.empty()) why = require(p.at("flip") == 0 || p.at("flip") == 1, "flip is 0 or 1");
    return why;
  };
  s.evaluate = [](const Point& p) {
    const int h = as_int(p.at("h"));
    const Rational gamma = p.at("gamma"), delta = p.at("delta");
    const bool flip = p.at("flip") == 1;
    const auto instance = constructions::thm_bcvbiastight<Rational>({h, !flip}, gamma, delta);
    const auto a = compute_facts(instance, {.chunks = false, .limits = {}});
    require_facts(a, {"olc", "Vhat_ac", "V_ac"});
    const Rational eps = constant(results::thm_bcvbias_hypotheses(a).weak_olc);
    const int x0 = 0;
    const auto& vac = a.v_ac;
    const Rational vhat = a.vhat_ac.at(x0);
    if (!vac.exact_at(x0)) throw std::runtime_error("V_ac(X0) is an interval");
    Cells c;
    c["eps"] = eps;
    c["eps_stated"] = 2 * delta * (1 - delta);
    c["eps_is_stated"] = eps == 2 * delta * (1 - delta);
    c["bound"] = main_check(results::thm_bcvbias(a)).bound;
    c["actual"] = flip ? vac.lo[x0] - vhat : vhat - vac.lo[x0];
    c["in_scope"] = rewards_in_unit_interval(instance.mdp);
    return c;
  };
  return s;
}

Sweep corollary_vb() {
  Sweep s;
  s.label = "corollary:vb";
  s.title = "optimality gap of AC policies, D* optimal and weakly OLC";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.statement =
      "If D* is collected by an optimal policy and is weakly eps_h-OLC, then for every s_t in supp(P_D*(s_t)): "
      "V*(s_t) - V*_ac(s_t) <= V*(s_t) - V~_ac(s_t) <= gamma eps_h / ((1-gamma)(1-(1-eps_h) gamma^h)).";
  s.actual_text = "max_s V* - V~_ac";
  s.bound_text = "gamma eps / ((1-gamma)(1-(1-eps) gamma^h))";
  s.columns = instance_columns();
  s.columns.push_back({"eps", ColumnType::rational, "weak eps_h-OLC of D*, computed"});
  s.columns.push_back({"optimal", ColumnType::flag, "D* plays only actions attaining V* (computed)"});
  s.columns.push_back({"gap_star_ac", ColumnType::rational, "max_s V* - V*_ac (V*_ac over all A^h chunks)"});
  s.columns.push_back({"chain", ColumnType::flag, "V*_ac >= V~_ac at every state (the first inequality)", true});
  s.columns.push_back({"state", ColumnType::text, "the state attaining actual"});
  s.notes =
      "D* = a stationary optimal policy (uniform over the greedy actions) started from every state, on the "
      "MDP of a random instance; its optimality is checked, not assumed.";
  s.default_count = 30;
  s.default_seed = 101;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions& o) {
    auto instance = random::random_instance(seed, o);
    const auto& mdp = instance.mdp;
    instance.data_star = single(optimal_component(mdp, optimal_values(mdp)));
    const auto a = compute_facts(instance);
    require_facts(a, {"V*_ac"});
    const auto hypotheses = results::corollary_vb_hypotheses(a);
    const auto row = results::corollary_vb(a);
    Cells c;
    describe(instance, c);
    const auto states = support_states(a.data_star.data);
    Rational star_gap(0);
    for (int st : states)
      star_gap =
          std::max(star_gap, a.optimal.V[static_cast<std::size_t>(st)] - a.v_star_ac.V[static_cast<std::size_t>(st)]);
    c["eps"] = constant(hypotheses.star_weak_olc);
    c["optimal"] = holds(hypotheses.star_optimal);
    c["gap_star_ac"] = star_gap;
    c["chain"] = row.checks.at(1).actual.hi <= 0;  // max over the states of V~_ac - V*_ac
    put_check(row, mdp, c);
    c["in_scope"] = hypotheses_hold(hypotheses) && rewards_in_unit_interval(mdp);
    c["note"] = interval_note(a.v_tilde_ac, states);
    return c;
  };
  return s;
}

Sweep corollary_vbtight() {
  Sweep s;
  s.label = "corollary:vbtight";
  s.title = "worst-case optimality gap of AC policies";
  s.kind = Kind::tightness;
  s.relation = Relation::equal;
  s.statement =
      "For h > 1, gamma in [0,1), eps_h in [0,1/2] the (3h-1)-state MDP of proof:vbtight has optimal data D* "
      "(collected from X0) that is weakly eps_h-OLC (eps_h = delta/2) with "
      "V*(X0) - V*_ac(X0) = gamma eps_h / ((1-gamma)(1-(1-eps_h) gamma^h)).";
  s.actual_text = "V*(X0) - V*_ac(X0)";
  s.bound_text = "gamma eps / ((1-gamma)(1-(1-eps) gamma^h)) at the computed eps";
  s.parameters = {{"h", true, "critic chunk length", "2,3,4"},
                  {"gamma", false, "discount", "1/2,9/10"},
                  {"delta", false, "branch probability; eps_h = delta / 2", "0:1:1/10"}};
  s.columns = {{"eps", ColumnType::rational, "weak eps_h-OLC of D*, computed"},
               {"eps_is_stated", ColumnType::flag, "computed eps equals delta / 2", true},
               {"optimal", ColumnType::flag, "D* plays only actions attaining V* (computed)", true},
               {"v_star", ColumnType::rational, "V*(X0)"},
               {"v_star_ac", ColumnType::rational, "V*_ac(X0), the best open-loop chunk policy over A^h"}};
  s.x_axis = "eps";
  s.x_parameter = "delta";
  s.notes =
      "Erratum (reports/errata/corollary_vbtight.md): an optimal policy plays 0 at every B_i with "
      "probability 1 (the proof lists 1/2).";
  s.check_point = [](const Point& p) {
    std::string why = require(p.at("h") >= 2, "the corollary needs h > 1");
    if (why.empty()) why = in_unit_interval(p, "gamma", false, true);
    if (why.empty()) why = in_unit_interval(p, "delta", false, false);
    return why;
  };
  s.evaluate = [](const Point& p) {
    const int h = as_int(p.at("h"));
    const Rational gamma = p.at("gamma"), delta = p.at("delta");
    // D* is D (its one component is flagged optimal): the corollary clones the optimal data.
    const auto instance = constructions::corollary_vbtight<Rational>(h, gamma, delta);
    const auto a = compute_facts(instance);
    require_facts(a, {"olc_star", "V*_ac"});
    const auto hypotheses = results::corollary_vb_hypotheses(a);
    const Rational eps = constant(hypotheses.star_weak_olc);
    const int x0 = 0;
    Cells c;
    c["eps"] = eps;
    c["eps_is_stated"] = eps == delta / 2;
    c["optimal"] = holds(hypotheses.star_optimal);
    c["v_star"] = a.optimal.V[x0];
    c["v_star_ac"] = a.v_star_ac.V[x0];
    c["bound"] = main_check(results::corollary_vb(a)).bound;
    c["actual"] = a.optimal.V[x0] - a.v_star_ac.V[x0];
    c["in_scope"] = rewards_in_unit_interval(instance.mdp) && in_support(a.data_star.data, x0);
    return c;
  };
  return s;
}

}  // namespace

void add_bias_sweeps(std::vector<Sweep>& out) {
  out.push_back(bcvbias());
  out.push_back(bcvbiastight());
  out.push_back(corollary_vb());
  out.push_back(corollary_vbtight());
}

}  // namespace olc::reports::detail
