// The bodies of properties/results/prop_comparetight.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/prop_comparetight.hpp"

namespace olc::results {

template <class S>
ResultRow<S> prop_comparetight(const Analysis<S>& a) {
  ResultRow<S> row;
  row.label = "prop:comparetight";
  row.statement = "V+_ac - V+_n = delta~_n / (1 - gamma) - sigma is attainable, with V* = V+_ac";
  if (needs_missing(row, a, {"V+_ac", "V+_n"})) return row;
  row.informational = true;
  row.hypotheses = {
      constant_hypothesis<S>("D delta~_n-optimal (def:suboptdata-complete)", a.suboptimality.delta_tilde,
                             a.errors.value_constant(value_error(a, a.optimal.error_bound, value_source("V*"))))};
  Check<S> check;
  check.claim = "V+_ac - V+_n on supp(P_D*(s_t))";
  const auto& delta = row.hypotheses.front();
  set_bound(check, a,
            [&](const auto& g, const auto& x) { return bounds::comparetight(g, x[0], std::decay_t<decltype(g)>(0)); },
            {in_units(a, a.suboptimality.delta_tilde)}, {in_units(a, delta.error)}, {-unbounded<S>()},
            {unbounded<S>()});
  check.actual_error = value_error(a, a.v_plus_ac.error_bound, value_source("V+_ac")) +
                       value_error(a, a.v_plus_n.error_bound, value_source("V+_n"));
  evaluate_check(check, support_states(a.data_star.data), Truth::yes, [&](int s) {
    const auto i = static_cast<std::size_t>(s);
    return ValueRange<S>{a.v_plus_ac.lo[i] - a.v_plus_n.hi[i], a.v_plus_ac.hi[i] - a.v_plus_n.lo[i]};
  });
  check.verdict = Verdict::informational;
  row.checks.push_back(check);
  row.note = "bound column = delta~_n / (1 - gamma); sigma = bound - actual";
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_PROP_COMPARETIGHT_INSTANTIATIONS, )

}  // namespace olc::results
