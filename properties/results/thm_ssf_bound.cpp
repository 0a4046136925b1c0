// The bodies of properties/results/thm_ssf_bound.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/thm_ssf_bound.hpp"

namespace olc::results {

template <class S>
ThmSsfBoundHypotheses<S> thm_ssf_bound_hypotheses(const Analysis<S>& a) {
  const auto& mix = a.open_loop_mix;
  const S p = a.errors.probability;
  ThmSsfBoundHypotheses<S> h;
  h.data_obeys_dynamics = obeys_dynamics(a, false);
  std::string missing = !mix.decomposable                  ? mix.not_decomposable
                        : mix.star.components.empty()      ? std::string("no component flagged optimal")
                        : mix.open_loop.components.empty() ? std::string("no component flagged open_loop")
                                                           : std::string();
  h.decomposable = hypothesis<S>(
      "D = beta D* + (1-beta) D° with D* the components flagged optimal, D° those "
      "flagged open_loop",
      missing.empty() ? Truth::yes : Truth::no, missing);
  const bool mixed = missing.empty();
  h.star_optimal =
      mixed ? flagged_star_optimal(a) : hypothesis<S>("D* is collected by an optimal policy", Truth::no, "no D*");
  h.open_loop_consistent =
      constant_hypothesis<S>("D° strongly open-loop consistent (strong eps_h = 0)", a.olc_open_loop.strong_eps, p);
  h.open_loop_consistent.holds = mixed ? is_zero(a.olc_open_loop.strong_eps, p) : Truth::no;
  h.one_beta = hypothesis<S>("one beta in [0, 1) for every s_t (Open-loop Data Mix)", Truth::no, "no D* and D°");
  if (mixed) {
    const S spread = mix.beta_high - mix.beta_low;
    h.one_beta.holds = mix.beta_high == S(1) ? Truth::no : is_zero(spread, S(2) * p);
    h.one_beta.constant = mix.beta;
    h.one_beta.error = p;
    if (mix.beta_high == S(1))
      h.one_beta.witness = "D° never starts at '" + state_name(a, mix.beta_high_state) + "' (beta = 1 there)";
    else if (h.one_beta.holds != Truth::yes)
      h.one_beta.witness = "beta(" + state_name(a, mix.beta_low_state) + ") = " + to_text(mix.beta_low) + ", beta(" +
                           state_name(a, mix.beta_high_state) + ") = " + to_text(mix.beta_high);
  }
  h.alpha = constant_hypothesis<S>("D alpha-open-loop mixed (eq:ssf-bound-c2)", mix.alpha, p);
  h.shortcuts =
      constant_hypothesis<S>("M free of theta_h-stochastic shortcuts (def:ss)", a.shortcuts.theta,
                             a.errors.value_constant(value_error(a, a.optimal.error_bound, value_source("V*"))));
  return h;
}

template <class S>
ResultRow<S> thm_ssf_bound(const Analysis<S>& a) {
  const int h = a.instance->h;
  ResultRow<S> row;
  row.label = "thm:ssf-bound";
  row.statement = "V* - V-bullet <= alpha/((1-gamma)^2 (1-gamma^h (1-alpha))) + theta gamma^h/((1-gamma)(1-gamma^h))";
  if (needs_missing(row, a, {"open_loop_mix", "Vhat+_ac", "V-bullet"})) return row;
  const auto hypotheses = thm_ssf_bound_hypotheses(a);
  row.hypotheses = hypotheses.list();
  Check<S> check;
  check.claim = "V* - V-bullet <= bound on supp(P_D*(s_t))";
  set_bound(check, a, [&](const auto& g, const auto& x) { return bounds::ssf_bound(g, h, x[0], x[1]); },
            {a.open_loop_mix.alpha, in_units(a, a.shortcuts.theta)},
            {hypotheses.alpha.error, in_units(a, hypotheses.shortcuts.error)}, {S(0), -unbounded<S>()},
            {S(1), unbounded<S>()});
  check.actual_error = gap_error(a, a.v_bullet, value_source("V-bullet"));
  if (a.open_loop_mix.star.components.empty())
    row.not_evaluated = "no D* component";
  else
    evaluate_check(check, support_states(a.open_loop_mix.star), all_hold(row.hypotheses),
                   gap_to_optimal(a, a.v_bullet));
  row.checks.push_back(check);
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_THM_SSF_BOUND_INSTANTIATIONS, )

}  // namespace olc::results
