// The bodies of properties/results/thm_optvar.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/thm_optvar.hpp"

namespace olc::results {

template <class S>
ThmOptvarHypotheses<S> thm_optvar_hypotheses(const Analysis<S>& a) {
  const S error = a.errors.value_constant(value_error(a, a.optimal.error_bound, value_source("V*")));
  ThmOptvarHypotheses<S> h{obeys_dynamics(a, false),
                           flagged_star_optimal(a),
                           {},
                           constant_hypothesis<S>("every component has theta_L-bounded variability given (s_t, a_t)",
                                                  a.local_variability.theta, error),
                           constant_hypothesis<S>("D has theta_G-bounded variability given (s_t, a_{t:t+h})",
                                                  a.global_variability.theta, error)};
  std::optional<int> outside;
  if (!a.flagged.components.empty())
    outside = star_coverage_gap(a.instance->mdp, a.instance->data, a.flagged, a.instance->h,
                                first_actions(a.fixed_point.best));
  h.coverage = hypothesis<S>(
      "pi-bullet and D's segments stay in supp(P_D*(s_t)) (the coverage the proof needs; added by the correction)",
      a.flagged.components.empty() ? Truth::no : through_ties(a, outside.has_value()),
      outside ? "they reach '" + state_name(a, *outside) + "', which is not a start state of D*" : std::string());
  return h;
}

template <class S>
ResultRow<S> thm_optvar(const Analysis<S>& a) {
  const S gamma = a.instance->mdp.gamma;
  const int h = a.instance->h;
  ResultRow<S> row;
  row.label = "thm:optvar";
  row.statement =
      "V* - V-bullet <= (thL + thG)/((1-gamma)(1-gamma^h)) (corrected; as printed, "
      "thL/(1-gamma) + (thG + gamma^h min(thL, thG))/((1-gamma)(1-gamma^h)), it is false)";
  if (needs_missing(row, a, {"Vhat+_ac", "V-bullet", "theta_G"})) return row;
  const auto hypotheses = thm_optvar_hypotheses(a);
  row.corrected = true;
  row.hypotheses = hypotheses.list();
  const S theta_l = in_units(a, a.local_variability.theta), theta_g = in_units(a, a.global_variability.theta);
  const S error = in_units(a, hypotheses.local_variability.error);
  Check<S> check;
  check.claim = "V* - V-bullet <= bound on supp(P_D*(s_t)), D* the components flagged optimal";
  set_bound(check, a, [&](const auto& g, const auto& x) { return bounds::optvar_corrected(g, h, x[0], x[1]); },
            {theta_l, theta_g}, {error, error}, {S(0), S(0)}, {unbounded<S>(), unbounded<S>()});
  check.actual_error = gap_error(a, a.v_bullet, value_source("V-bullet"));
  row.note = "the bound as printed: " + to_text(a.scale.range * bounds::optvar(gamma, h, theta_l, theta_g));
  if (a.flagged.components.empty()) {
    row.not_evaluated = "no component flagged optimal: the theorem's decomposition has no D*";
  } else {
    evaluate_check(check, support_states(a.flagged), all_hold(row.hypotheses), gap_to_optimal(a, a.v_bullet));
  }
  row.checks.push_back(check);
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_THM_OPTVAR_INSTANTIATIONS, )

}  // namespace olc::results
