// Sweeps of the results on the learned AC policy: thm:lottery,
// thm:suboptact, thm:suboptactight, thm:compare, thm:suboptdqc.
#include <random>

#include "constructions/thm_lottery.hpp"
#include "constructions/thm_suboptactight.hpp"
#include "properties/analysis.hpp"
#include "properties/bounds.hpp"
#include "reports/sweep_util.hpp"

namespace olc::reports::detail {

namespace {

// D* = an optimal policy from every state, the instance's data_star; D = w* D*
// + (1 - w*) (the random instance's data), w* drawn from `weights` by the seed
// (w* > 0: supp(D) contains supp(D*), which the modules then check on the
// chunk trees).
struct StrongFamily {
  Instance<Rational> instance;
  Rational weight_star;
};

const std::vector<Rational> mixed_weights{Rational(1), Rational(3, 4), Rational(1, 2), Rational(1, 4)};

StrongFamily strong_family(std::uint64_t seed, const random::RandomInstanceOptions& o,
                           const std::vector<Rational>& weights = mixed_weights) {
  StrongFamily f;
  f.instance = random::random_instance(seed, o);
  auto star = single(optimal_component(f.instance.mdp, optimal_values(f.instance.mdp)));
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 7);
  f.weight_star = weights[std::uniform_int_distribution<std::size_t>(0, weights.size() - 1)(rng)];
  f.instance.data = mix_with(f.instance.data, star.components[0], f.weight_star);
  f.instance.data_star = std::move(star);
  return f;
}

std::vector<ColumnSpec> strong_columns() {
  auto out = instance_columns();
  out.push_back({"weight_star", ColumnType::rational, "weight of D* in D"});
  out.push_back({"eps_D", ColumnType::rational, "strong eps_h-OLC of D, computed"});
  out.push_back({"eps_Dstar", ColumnType::rational, "strong eps_h-OLC of D*, computed"});
  out.push_back({"eps", ColumnType::rational, "max(eps_D, eps_Dstar): both are strongly eps-OLC"});
  out.push_back({"optimal", ColumnType::flag, "D* plays only actions attaining V* (computed)"});
  out.push_back({"covers", ColumnType::flag, "supp(P_D(s_t, a_{t:t+h})) contains supp(P_D*(s_t, a_{t:t+h}))"});
  out.push_back({"state", ColumnType::text, "the state attaining actual"});
  return out;
}

// The columns of strong_columns, from thm:suboptact's hypotheses as its module computes them.
void describe_strong_family(const StrongFamily& f, const results::ThmSuboptactHypotheses<Rational>& h, Cells& c) {
  detail::describe(f.instance, c);
  c["weight_star"] = f.weight_star;
  c["eps_D"] = constant(h.data_strong_olc);
  c["eps_Dstar"] = constant(h.star_strong_olc);
  c["eps"] = h.eps;
  c["optimal"] = holds(h.star_optimal);
  c["covers"] = holds(h.chunk_support);
}

const char* strong_notes =
    "D* = a stationary optimal policy (uniform over the greedy actions) from every state; D = w* D* + (1-w*) "
    "(random data), w* in {1, 3/4, 1/2, 1/4} by seed. Optimality of D*, the support inclusion and both strong "
    "eps are computed on the instance. V+_ac is the true value of pi+_ac executed open-loop in chunks; ties in the "
    "argmax are kept, and actual takes the worst tie.";

Sweep suboptact() {
  Sweep s;
  s.label = "thm:suboptact";
  s.title = "AC Q-learning under strong OLC";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.statement =
      "If D and D* are strongly eps_h-OLC and supp(P_D(s_t, a_{t:t+h})) contains supp(P_D*(s_t, a_{t:t+h})), then "
      "for every s_t in supp(P_D*(s_t)): V*(s_t) - V+_ac(s_t) <= eps_h gamma/(1-gamma) "
      "[2/(1-(1-2eps_h) gamma^h) + 1/(1-(1-eps_h) gamma^h)].";
  s.actual_text = "max_s V* - V+_ac";
  s.bound_text = "eps gamma/(1-gamma) [2/(1-(1-2eps) gamma^h) + 1/(1-(1-eps) gamma^h)]";
  s.columns = strong_columns();
  s.notes = strong_notes;
  s.default_count = 30;
  s.default_seed = 201;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions& o) {
    const auto f = strong_family(seed, o);
    const auto a = compute_facts(f.instance);
    const auto hypotheses = results::thm_suboptact_hypotheses(a);
    Cells c;
    describe_strong_family(f, hypotheses, c);
    put_check(results::thm_suboptact(a), f.instance.mdp, c);
    c["in_scope"] = hypotheses_hold(hypotheses) && rewards_in_unit_interval(f.instance.mdp);
    c["note"] = interval_note(a.v_plus_ac, support_states(a.data_star.data));
    return c;
  };
  return s;
}

Sweep suboptdqc() {
  Sweep s;
  s.label = "thm:suboptdqc";
  s.title = "closed-loop execution of the AC policy under strong OLC";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.statement =
      "Under the hypotheses of thm:suboptact, the closed-loop policy pi-bullet (first action of pi+_ac at every "
      "step) satisfies V*(s_t) - V-bullet(s_t) <= (the bound of thm:suboptact) / (1-gamma) for every s_t in "
      "supp(P_D*(s_t)).";
  s.actual_text = "max_s V* - V-bullet";
  s.bound_text = "eps gamma/(1-gamma)^2 [2/(1-(1-2eps) gamma^h) + 1/(1-(1-eps) gamma^h)]";
  s.columns = strong_columns();
  s.notes = strong_notes;
  s.default_count = 30;
  s.default_seed = 201;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions& o) {
    const auto f = strong_family(seed, o);
    const auto a = compute_facts(f.instance);
    const auto hypotheses = results::thm_suboptdqc_hypotheses(a);
    Cells c;
    describe_strong_family(f, hypotheses.suboptact, c);
    put_check(results::thm_suboptdqc(a), f.instance.mdp, c);
    c["in_scope"] = hypotheses_hold(hypotheses) && rewards_in_unit_interval(f.instance.mdp);
    c["note"] = interval_note(a.v_bullet, support_states(a.data_star.data));
    return c;
  };
  return s;
}

Sweep lottery() {
  Sweep s;
  s.label = "thm:lottery";
  s.title = "AC Q-learning under weak OLC only";
  s.kind = Kind::tightness;
  s.relation = Relation::equal;
  s.statement =
      "For h > 1, gamma in [0,1), c in [0,1/2), eps_h in (0,1/2) the lottery MDP of proof:lottery has a weakly "
      "eps_h-OLC D and an optimal D* whose chunks D covers, with V*(A) - V+_ac(A) = V*_ac(A) - V+_ac(A) = "
      "gamma c / (1-gamma).";
  s.actual_text = "V*(A) - V+_ac(A)";
  s.bound_text = "gamma c / (1-gamma)";
  s.parameters = {{"h", true, "critic chunk length", "2,3"},
                  {"gamma", false, "discount", "1/2,9/10"},
                  {"eps", false, "weak eps_h of D (theta = 2 eps, delta = 1/2)", "1/10,2/5"},
                  {"c", false, "the gap parameter", "0:2/5:1/10"}};
  s.columns = {{"eps_weak", ColumnType::rational, "weak eps_h-OLC of D, computed"},
               {"eps_is_stated", ColumnType::flag, "computed weak eps equals eps", true},
               {"optimal", ColumnType::flag, "D* plays only actions attaining V* (computed)", true},
               {"covers", ColumnType::flag, "supp(P_D(s_t, a_{t:t+h})) contains supp(P_D*(s_t, a_{t:t+h}))", true},
               {"v_star", ColumnType::rational, "V*(A)"},
               {"v_star_ac", ColumnType::rational, "V*_ac(A)"},
               {"v_plus", ColumnType::rational, "V+_ac(A)"},
               {"equal_gaps", ColumnType::flag, "V* - V+_ac = V*_ac - V+_ac at A", true}};
  s.x_axis = "c";
  s.notes =
      "Erratum (reports/errata/thm_lottery.md): the unlucky branch of A's action 0 must end in a dead end "
      "C' (the corrected construction), else V*(A) > V*_ac(A).";
  s.check_point = [](const Point& p) {
    std::string why = require(p.at("h") >= 2, "the proposition needs h > 1");
    if (why.empty()) why = in_unit_interval(p, "gamma", false, true);
    if (why.empty()) why = require(p.at("eps") > 0 && p.at("eps") < Rational(1, 2), "eps must lie in (0, 1/2)");
    if (why.empty()) why = require(p.at("c") >= 0 && p.at("c") < Rational(1, 2), "c must lie in [0, 1/2)");
    return why;
  };
  s.evaluate = [](const Point& p) {
    const int h = as_int(p.at("h"));
    const Rational gamma = p.at("gamma"), eps = p.at("eps"), cc = p.at("c");
    const auto instance = constructions::thm_lottery<Rational>({h, true}, gamma, eps, cc);
    const auto a = compute_facts(instance);
    require_facts(a, {"olc", "V+_ac", "V*_ac", "chunk_support"});
    // thm:lottery's row states weak OLC of D and the chunk supports; D* optimal
    // is the shared hypothesis of the results on D* (properties/results/common.hpp).
    const Rational eps_weak = constant(results::olc_constant("D", false, a.olc, a));
    const auto& V = a.optimal.V;
    const auto& plus = a.v_plus_ac;
    const int at = 0;  // A
    if (!plus.exact_at(at)) throw std::runtime_error("V+_ac(A) is an interval");
    Cells c;
    c["eps_weak"] = eps_weak;
    c["eps_is_stated"] = eps_weak == eps;
    c["optimal"] = holds(results::star_optimal(a));
    c["covers"] = holds(results::chunk_support(a));
    c["v_star"] = V[at];
    c["v_star_ac"] = a.v_star_ac.V[at];
    c["v_plus"] = plus.lo[at];
    c["equal_gaps"] = V[at] == a.v_star_ac.V[at];
    c["bound"] = bounds::lottery(gamma, cc);
    c["actual"] = V[at] - plus.lo[at];
    c["in_scope"] = rewards_in_unit_interval(instance.mdp) && in_support(a.data_star.data, at);
    return c;
  };
  return s;
}

Sweep suboptactight() {
  Sweep s;
  s.label = "thm:suboptactight";
  s.title = "worst case of AC Q-learning on off-policy data";
  s.kind = Kind::tightness;
  s.relation = Relation::equal;
  s.has_target = true;
  s.statement =
      "For h > 1, gamma in (0,1), eps_h in (0,1/5), c1 in (0,eps_h/2), c2 in (0,2 eps_h gamma) the (2h+4)-state MDP "
      "of proof:suboptactight has strongly eps_h-OLC D and D* (D covering D*'s chunks) with V*(X0) - V+_ac(X0) = "
      "(2 eps gamma - c2)/((1-gamma)(1-(1-2eps) gamma^h)) + eps gamma/((1-gamma)(1-(1-eps-c1) gamma^h)).";
  s.actual_text = "V*(X0) - V+_ac(X0)";
  s.bound_text = "the closed form of thm:suboptactight at the computed eps";
  s.target_text = "the closed form where the construction attains it (errata E4), else the attained value";
  s.parameters = {{"h", true, "critic chunk length", "2,3"},
                  {"gamma", false, "discount", "1/2,9/10"},
                  {"eps", false, "strong eps_h of D and D*", "1/100,1/20,1/10,3/20,19/100"},
                  {"c1_frac", false, "c1 / (eps/2), in (0,1)", "1/4"},
                  {"c2_frac", false, "c2 / (2 eps gamma), in (0,1)", "1/2"},
                  {"c4_frac", false, "(c4 - c1) / (eps - c1), in (0,1) (the proof's free c4)", "1/2"},
                  {"varrho", false, "weight of the bottom branch data, in (0,1)", "1/2"}};
  s.columns = {{"c1", ColumnType::rational, "c1"},
               {"c2", ColumnType::rational, "c2"},
               {"eps_D", ColumnType::rational, "strong eps_h-OLC of D, computed"},
               {"eps_Dstar", ColumnType::rational, "strong eps_h-OLC of D*, computed"},
               {"eps_is_stated", ColumnType::flag, "both computed strong eps equal eps", true},
               {"optimal", ColumnType::flag, "D* plays only actions attaining V* (computed)", true},
               {"covers", ColumnType::flag, "supp(P_D(s_t, a_{t:t+h})) contains supp(P_D*(s_t, a_{t:t+h}))", true},
               {"attains", ColumnType::flag, "inside the range where the closed form is attained (errata E4)"}};
  s.x_axis = "eps";
  s.notes =
      "Errata (reports/errata/thm_suboptactight.md): E1 the Y chain returns to X0; E2 the a = 1 rows of X1 and "
      "X~1 swapped, D* mixes 1/2 at X1; E3 the mixing ratio vartheta = c1/((1-delta_Z)(eps+c1)); E4 one lap of "
      "the Y chain loses delta (gamma - gamma^h)/(1-gamma): the chain's per-step deficit "
      "d = delta gamma/(gamma - gamma^h) is a reward only while d <= 1 (column attains); beyond, d is clipped "
      "to 1 and the attained value is ((1-eps-c1)(gamma-gamma^h)/(1-gamma) + eps gamma/(1-gamma)) / "
      "(1-(1-eps-c1) gamma^h), below the closed form. c3 = eps/4 (used only by the as-written top branch).";
  s.check_point = [](const Point& p) {
    std::string why = require(p.at("h") >= 2, "the theorem needs h > 1");
    if (why.empty()) why = in_unit_interval(p, "gamma", true, true);
    if (why.empty()) why = require(p.at("eps") > 0 && p.at("eps") < Rational(1, 5), "eps must lie in (0, 1/5)");
    for (const char* f : {"c1_frac", "c2_frac", "c4_frac", "varrho"})
      if (why.empty()) why = in_unit_interval(p, f, true, true);
    return why;
  };
  s.evaluate = [](const Point& p) {
    const int h = as_int(p.at("h"));
    const Rational one(1), gamma = p.at("gamma"), eps = p.at("eps");
    const Rational c1 = p.at("c1_frac") * eps / 2, c2 = p.at("c2_frac") * 2 * eps * gamma;
    const Rational c3 = eps / 4, c4 = c1 + p.at("c4_frac") * (eps - c1);
    constructions::SuboptactTightParameters params;
    params.h = h;
    const auto instance =
        constructions::thm_suboptactight<Rational>(params, gamma, eps, c1, c2, c3, c4, p.at("varrho"));
    const auto a = compute_facts(instance);
    require_facts(a, {"olc", "olc_star", "V+_ac", "chunk_support"});
    const auto hypotheses = results::thm_suboptact_hypotheses(a);
    const int x0 = 0;
    const Rational eps_d = constant(hypotheses.data_strong_olc), eps_star = constant(hypotheses.star_strong_olc);
    const auto& plus = a.v_plus_ac;
    if (!plus.exact_at(x0)) throw std::runtime_error("V+_ac(X0) is an interval");
    const Rational closed = bounds::suboptactight(gamma, h, hypotheses.eps, c1, c2);
    // Errata E4: the closed form needs a Y-chain deficit d <= 1.
    const bool attains = constructions::suboptactight_y_deficit(gamma, h, eps, c1, c2) <= 1;
    const Rational lap = (gamma - power(gamma, h)) / (one - gamma);
    const Rational attained =
        ((one - eps - c1) * lap + eps * gamma / (one - gamma)) / (one - (one - eps - c1) * power(gamma, h));
    Cells c;
    c["c1"] = c1;
    c["c2"] = c2;
    c["eps_D"] = eps_d;
    c["eps_Dstar"] = eps_star;
    c["eps_is_stated"] = eps_d == eps && eps_star == eps;
    c["optimal"] = holds(hypotheses.star_optimal);
    c["covers"] = holds(hypotheses.chunk_support);
    c["attains"] = attains;
    c["bound"] = closed;
    c["target"] = attains ? closed : attained;
    c["actual"] = a.optimal.V[x0] - plus.lo[x0];
    c["in_scope"] = rewards_in_unit_interval(instance.mdp);
    return c;
  };
  return s;
}

Sweep compare() {
  Sweep s;
  s.label = "thm:compare";
  s.title = "action chunking versus n-step returns";
  s.kind = Kind::bound;
  s.relation = Relation::lower;
  s.statement =
      "If D is strongly eps_h-OLC and delta_n-sub-optimal and supp(P_D(s_t)) contains supp(P_D*(s_t)), then for every "
      "s_t in supp(P_D*(s_t)): V+_ac(s_t) - Vhat+_n(s_t) >= delta_n/(1-gamma^n) - eps_h gamma/(1-gamma) "
      "[2/(1-(1-2eps_h) gamma^h) + 1/(1-(1-eps_h) gamma^h)].";
  s.actual_text = "min_s V+_ac - Vhat+_n";
  s.bound_text = "delta_n/(1-gamma^n) - (the bound of thm:suboptact)";
  s.columns = instance_columns();
  s.columns.push_back({"n", ColumnType::integer, "n-step backup length (= h)"});
  s.columns.push_back({"weight_star", ColumnType::rational, "weight of D* in D (0: D is the random data alone)"});
  s.columns.push_back({"eps_D", ColumnType::rational, "strong eps_h-OLC of D, computed (the eps of the bound)"});
  s.columns.push_back({"eps_Dstar", ColumnType::rational, "strong eps_h-OLC of D*, computed (for reference)"});
  s.columns.push_back(
      {"delta_n", ColumnType::rational, "D is delta_n-sub-optimal: min over supp(P_D(s_t,a_t)) of the loss"});
  s.columns.push_back({"optimal", ColumnType::flag, "D* plays only actions attaining V* (computed)"});
  s.columns.push_back({"covers_states", ColumnType::flag, "supp(P_D(s_t)) contains supp(P_D*(s_t))"});
  s.columns.push_back({"covers", ColumnType::flag, "D covers D*'s chunks (needed by the proof, via thm:suboptact)"});
  s.columns.push_back({"bound_stated", ColumnType::rational, "the bound at eps_D (the statement's own eps)"});
  s.columns.push_back({"stated_holds", ColumnType::flag, "actual >= bound_stated"});
  s.columns.push_back({"state", ColumnType::text, "the state attaining actual"});
  s.notes =
      "Instances as for thm:suboptact, w* in {1, 1/2, 1/4, 0} (w* = 0: D shares D*'s start states only); "
      "n = h; delta_n (properties/suboptimality.hpp) is computed on D. The proof goes through thm:suboptact, "
      "so a row is in scope when D* is optimal and D covers D*'s chunks, and bound uses "
      "eps = max(eps_D, eps_D*). Finding: with only the statement's own hypotheses (D strongly eps_D-OLC, "
      "supp(P_D(s_t)) containing supp(P_D*(s_t))) the inequality fails: the rows with stated_holds = 0 "
      "(e.g. seed 301: open-loop D with eps_D = 0 and delta_n > 0, yet V+_ac = Vhat+_n at s1) are "
      "counterexamples to thm:compare as written.";
  s.default_count = 30;
  s.default_seed = 301;
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions& o) {
    const auto f = strong_family(seed, o, {Rational(1), Rational(1, 2), Rational(1, 4), Rational(0)});
    const auto& mdp = f.instance.mdp;
    const int h = f.instance.h, n = f.instance.n;
    const auto a = compute_facts(f.instance);
    // The corrected statement (properties/results/thm_compare.hpp): thm:suboptact's
    // hypotheses, n > 1 and delta_n; bound at eps = max(eps_D, eps_D*).
    const auto hypotheses = results::thm_compare_hypotheses(a);
    const auto& suboptact = hypotheses.suboptact;
    const auto row = results::thm_compare(a);
    const Rational eps_d = constant(suboptact.data_strong_olc), delta = constant(hypotheses.suboptimality);
    const bool covers_states = !a.state_support_gap;
    Cells c;
    detail::describe(f.instance, c);
    c["n"] = static_cast<long long>(n);
    c["weight_star"] = f.weight_star;
    c["eps_D"] = eps_d;
    c["eps_Dstar"] = constant(suboptact.star_strong_olc);
    c["delta_n"] = delta;
    c["optimal"] = holds(suboptact.star_optimal);
    c["covers_states"] = covers_states;
    c["covers"] = holds(suboptact.chunk_support);
    put_check(row, mdp, c);
    // With the statement's own hypotheses only (eps_D, state support), stated_holds.
    const Rational worst = main_check(row).actual.lo, stated = bounds::compare(mdp.gamma, h, n, eps_d, delta);
    c["bound_stated"] = stated;
    c["stated_holds"] = worst >= stated;
    if (covers_states && worst < stated)
      c["note"] = std::string("violates the statement as written (its own hypotheses hold: D strongly eps_D-OLC, ") +
                  "supp(P_D(s_t)) contains supp(P_D*(s_t)))";
    c["in_scope"] = hypotheses_hold(hypotheses) && rewards_in_unit_interval(mdp);
    return c;
  };
  return s;
}

}  // namespace

void add_suboptimality_sweeps(std::vector<Sweep>& out) {
  out.push_back(lottery());
  out.push_back(suboptact());
  out.push_back(suboptactight());
  out.push_back(compare());
  out.push_back(suboptdqc());
}

}  // namespace olc::reports::detail
