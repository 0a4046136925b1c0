// The bodies of properties/results/thm_compare.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/thm_compare.hpp"

namespace olc::results {

template <class S>
ThmCompareHypotheses<S> thm_compare_hypotheses(const Analysis<S>& a) {
  const int n = a.instance->n;
  return {thm_suboptact_hypotheses(a),
          hypothesis<S>("n > 1 (def:suboptdata)", n > 1 ? Truth::yes : Truth::no,
                        n > 1 ? std::string() : "n = " + std::to_string(n)),
          constant_hypothesis<S>("D delta_n-sub-optimal (def:suboptdata)", a.suboptimality.delta,
                                 a.errors.value_constant(value_error(a, a.optimal.error_bound, value_source("V*"))))};
}

template <class S>
ResultRow<S> thm_compare(const Analysis<S>& a) {
  const int h = a.instance->h, n = a.instance->n;
  ResultRow<S> row;
  row.label = "thm:compare";
  row.statement =
      "V+_ac - Vhat+_n >= delta_n / (1 - gamma^n) - (bound of thm:suboptact) (corrected: with thm:suboptact's "
      "hypotheses, see reports/errata.md)";
  if (needs_missing(row, a, {"olc", "olc_star", "V+_ac", "Vhat+_n", "chunk_support"})) return row;
  const auto hypotheses = thm_compare_hypotheses(a);
  row.corrected = true;
  row.hypotheses = hypotheses.list();
  Check<S> check;
  check.claim = "V+_ac - Vhat+_n >= bound on supp(P_D*(s_t))";
  check.lower_bound = true;
  const S delta = in_units(a, a.suboptimality.delta);
  const S delta_error = in_units(a, hypotheses.suboptimality.error);
  set_bound(check, a, [&](const auto& g, const auto& x) { return bounds::compare(g, h, n, x[0], x[1]); },
            {hypotheses.suboptact.eps, delta}, {hypotheses.suboptact.eps_error, delta_error}, {S(0), -unbounded<S>()},
            {S(1), unbounded<S>()});
  check.actual_error = value_error(a, a.v_plus_ac.error_bound, value_source("V+_ac")) +
                       value_error(a, a.nstep.error_bound, value_source("Vhat+_n"));
  std::vector<int> in_scope;
  for (int s : support_states(a.data_star.data))
    if (a.nstep.V.count(s)) in_scope.push_back(s);
  if (!evaluate_check(check, in_scope, all_hold(row.hypotheses), [&](int s) {
        const auto i = static_cast<std::size_t>(s);
        return ValueRange<S>{a.v_plus_ac.lo[i] - a.nstep.V.at(s), a.v_plus_ac.hi[i] - a.nstep.V.at(s)};
      }))
    row.not_evaluated = "no state in scope";
  row.checks.push_back(check);
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_THM_COMPARE_INSTANTIATIONS, )

}  // namespace olc::results
