// Sweeps of the results on the learned AC policy under strong OLC:
// thm:suboptact, thm:suboptdqc (and thm:compare, thm:lottery,
// thm:suboptactight as their pieces land).
#include <random>

#include "properties/bounds.hpp"
#include "properties/olc.hpp"
#include "reports/sweep_util.hpp"
#include "solvers/chunk_values.hpp"

namespace olc::reports::detail {

namespace {

// D* = an optimal policy from every state; D = w* D* + (1 - w*) (the random
// instance's data), w* drawn from {1, 3/4, 1/2, 1/4} by the seed, so that
// supp(D) contains supp(D*) (which is then checked on the chunk trees).
struct StrongFamily {
  Instance<Rational> instance;
  OptimalValues<Rational> opt;
  DataDistribution<Rational> star, data;
  Rational weight_star;
  Rational eps_data, eps_star;
  bool optimal = false, covers = false;
};

StrongFamily strong_family(std::uint64_t seed, const random::RandomInstanceOptions& o) {
  StrongFamily f;
  f.instance = random::random_instance(seed, o);
  const auto& mdp = f.instance.mdp;
  const int h = f.instance.h;
  f.opt = optimal_values(mdp);
  f.star = single(optimal_component(mdp, f.opt));
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 7);
  const Rational weights[] = {Rational(1), Rational(3, 4), Rational(1, 2), Rational(1, 4)};
  f.weight_star = weights[std::uniform_int_distribution<int>(0, 3)(rng)];
  f.data = mix_with(f.instance.data, f.star.components[0], f.weight_star);
  f.instance.data = f.data;
  f.instance.data_star = f.star;
  f.optimal = data_is_optimal(mdp, f.star, h, f.opt);
  f.covers = chunk_support_contains(mdp, f.data, f.star, h);
  f.eps_data = open_loop_consistency(mdp, f.data, h).strong_eps;
  f.eps_star = open_loop_consistency(mdp, f.star, h).strong_eps;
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

void describe(const StrongFamily& f, Cells& c) {
  detail::describe(f.instance, c);
  c["weight_star"] = f.weight_star;
  c["eps_D"] = f.eps_data;
  c["eps_Dstar"] = f.eps_star;
  c["eps"] = std::max(f.eps_data, f.eps_star);
  c["optimal"] = f.optimal;
  c["covers"] = f.covers;
  c["in_scope"] = f.optimal && f.covers && rewards_in_unit_interval(f.instance.mdp);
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
    auto f = strong_family(seed, o);
    const auto& mdp = f.instance.mdp;
    const int h = f.instance.h;
    Cells c;
    describe(f, c);
    auto fp = chunked_fixed_point(mdp, f.data, h);
    auto plus = chunk_policy_value(mdp, fp.best);
    Gap gap = worst_gap(f.opt.V, plus, support_states(f.star));
    c["state"] = state_name(mdp, gap.state);
    c["bound"] = bounds::suboptact(mdp.gamma, h, std::max(f.eps_data, f.eps_star));
    c["actual"] = gap.value;
    c["note"] = interval_note(gap);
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
    auto f = strong_family(seed, o);
    const auto& mdp = f.instance.mdp;
    const int h = f.instance.h;
    Cells c;
    describe(f, c);
    auto fp = chunked_fixed_point(mdp, f.data, h);
    auto bullet = closed_loop_value(mdp, first_actions(fp.best));
    Gap gap = worst_gap(f.opt.V, bullet, support_states(f.star));
    c["state"] = state_name(mdp, gap.state);
    c["bound"] = bounds::suboptdqc(mdp.gamma, h, std::max(f.eps_data, f.eps_star));
    c["actual"] = gap.value;
    c["note"] = interval_note(gap);
    return c;
  };
  return s;
}

}  // namespace

void add_suboptimality_sweeps(std::vector<Sweep>& out) {
  out.push_back(suboptact());
  out.push_back(suboptdqc());
}

}  // namespace olc::reports::detail
