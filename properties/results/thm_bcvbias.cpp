// The bodies of properties/results/thm_bcvbias.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/thm_bcvbias.hpp"

namespace olc::results {

template <class S>
ThmBcvbiasHypotheses<S> thm_bcvbias_hypotheses(const Analysis<S>& a) {
  return {obeys_dynamics(a, false), olc_constant("D", false, a.olc, a)};
}

template <class S>
ResultRow<S> thm_bcvbias(const Analysis<S>& a) {
  const int h = a.instance->h;
  ResultRow<S> row;
  row.label = "thm:bcvbias";
  row.statement = "|V_ac - Vhat_ac| <= gamma eps / ((1-gamma)(1-(1-eps)gamma^h)), D weakly eps-OLC";
  if (needs_missing(row, a, {"olc", "Vhat_ac", "V_ac"})) return row;
  const auto hypotheses = thm_bcvbias_hypotheses(a);
  row.hypotheses = hypotheses.list();
  Check<S> check;
  check.claim = "|V_ac - Vhat_ac| <= bound on supp(P_D(s_t))";
  set_bound(check, a, [&](const auto& g, const auto& x) { return bounds::bcvbias(g, h, x[0]); },
            {*hypotheses.weak_olc.constant}, {hypotheses.weak_olc.error}, {S(0)}, {S(1)});
  check.actual_error = value_error(a, a.v_ac.error_bound, value_source("V_ac")) +
                       value_error(a, a.vhat_ac_error, value_source("Vhat_ac"));
  evaluate_check(check, a.support, all_hold(row.hypotheses), [&](int s) {
    const auto i = static_cast<std::size_t>(s);
    const S vhat = a.vhat_ac.at(s);
    S d1 = abs_value(a.v_ac.lo[i] - vhat), d2 = abs_value(a.v_ac.hi[i] - vhat);
    S lo = std::min(d1, d2), hi = std::max(d1, d2);
    if (a.v_ac.lo[i] <= vhat && vhat <= a.v_ac.hi[i]) lo = S(0);
    return ValueRange<S>{lo, hi};
  });
  row.checks.push_back(check);
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_THM_BCVBIAS_INSTANTIATIONS, )

}  // namespace olc::results
