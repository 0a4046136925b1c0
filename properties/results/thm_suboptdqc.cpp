// The bodies of properties/results/thm_suboptdqc.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/thm_suboptdqc.hpp"

namespace olc::results {

template <class S>
ThmSuboptdqcHypotheses<S> thm_suboptdqc_hypotheses(const Analysis<S>& a) {
  ThmSuboptdqcHypotheses<S> h{thm_suboptact_hypotheses(a), {}};
  const auto exit = star_coverage_gap(a.instance->mdp, static_cast<const DataDistribution<S>*>(nullptr),
                                      a.data_star.data, a.instance->h, first_actions(a.fixed_point.best));
  h.execution_stays_in_star = hypothesis<S>(
      "closed-loop execution of pi-bullet from supp(P_D*(s_t)) stays in supp(P_D*(s_t)) (added by the correction)",
      through_ties(a, exit.has_value()),
      exit ? "it reaches '" + state_name(a, *exit) + "', which is not a start state of D*" : std::string());
  return h;
}

template <class S>
ResultRow<S> thm_suboptdqc(const Analysis<S>& a) {
  const int h = a.instance->h;
  ResultRow<S> row;
  row.label = "thm:suboptdqc";
  row.statement =
      "V* - V-bullet <= (bound of thm:suboptact) / (1 - gamma) (corrected: closed-loop execution must stay in "
      "supp(P_D*(s_t)), see reports/errata.md)";
  if (needs_missing(row, a, {"olc", "olc_star", "Vhat+_ac", "V-bullet", "chunk_support"})) return row;
  const auto hypotheses = thm_suboptdqc_hypotheses(a);
  row.corrected = true;
  row.hypotheses = hypotheses.list();
  Check<S> check;
  check.claim = "V* - V-bullet <= bound on supp(P_D*(s_t))";
  set_eps_bound(check, a, hypotheses.suboptact,
                [&](const auto& g, const auto& eps) { return bounds::suboptdqc(g, h, eps); });
  check.actual_error = gap_error(a, a.v_bullet, value_source("V-bullet"));
  if (!evaluate_check(check, support_states(a.data_star.data), all_hold(row.hypotheses), gap_to_optimal(a, a.v_bullet)))
    row.not_evaluated = "no state in scope";
  row.checks.push_back(check);
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_THM_SUBOPTDQC_INSTANTIATIONS, )

}  // namespace olc::results
