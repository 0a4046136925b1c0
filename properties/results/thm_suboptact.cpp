// The bodies of properties/results/thm_suboptact.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/thm_suboptact.hpp"

namespace olc::results {

template <class S>
ThmSuboptactHypotheses<S> thm_suboptact_hypotheses(const Analysis<S>& a) {
  ThmSuboptactHypotheses<S> h{obeys_dynamics(a, false),
                              obeys_dynamics(a, true),
                              star_optimal(a),
                              olc_constant("D", true, a.olc, a),
                              olc_constant("D*", true, a.olc_star, a),
                              chunk_support(a),
                              star_closed(a)};
  h.eps = std::max(a.olc.strong_eps, a.olc_star.strong_eps);
  h.eps_error = a.errors.probability;
  return h;
}

template <class S>
ResultRow<S> thm_suboptact(const Analysis<S>& a) {
  const int h = a.instance->h;
  ResultRow<S> row;
  row.label = "thm:suboptact";
  row.statement =
      "V* - V+_ac <= eps gamma/(1-gamma) [2/(1-(1-2eps)gamma^h) + 1/(1-(1-eps)gamma^h)] (corrected: supp(P_D*(s_t)) "
      "closed under D*'s segments, see reports/errata.md)";
  if (needs_missing(row, a, {"olc", "olc_star", "Vhat+_ac", "V+_ac", "chunk_support"})) return row;
  const auto hypotheses = thm_suboptact_hypotheses(a);
  row.corrected = true;
  row.hypotheses = hypotheses.list();
  Check<S> check;
  check.claim = "V* - V+_ac <= bound on supp(P_D*(s_t))";
  set_eps_bound(check, a, hypotheses, [&](const auto& g, const auto& eps) { return bounds::suboptact(g, h, eps); });
  check.actual_error = gap_error(a, a.v_plus_ac, value_source("V+_ac"));
  if (!evaluate_check(check, support_states(a.data_star.data), all_hold(row.hypotheses),
                      gap_to_optimal(a, a.v_plus_ac)))
    row.not_evaluated = "no state in scope";
  row.checks.push_back(check);
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_THM_SUBOPTACT_INSTANTIATIONS, )

}  // namespace olc::results
