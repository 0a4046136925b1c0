// The bodies of properties/results/corollary_vb.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/corollary_vb.hpp"

namespace olc::results {

template <class S>
CorollaryVbHypotheses<S> corollary_vb_hypotheses(const Analysis<S>& a) {
  return {obeys_dynamics(a, true), star_optimal(a), olc_constant("D*", false, a.olc_star, a), star_closed(a)};
}

template <class S>
ResultRow<S> corollary_vb(const Analysis<S>& a) {
  const int h = a.instance->h;
  ResultRow<S> row;
  row.label = "corollary:vb";
  row.statement =
      "V* - V*_ac <= V* - V~_ac <= gamma eps / ((1-gamma)(1-(1-eps)gamma^h)), D* optimal and weakly eps-OLC "
      "(corrected: supp(P_D*(s_t)) closed under D*'s segments, see reports/errata.md)";
  if (needs_missing(row, a, {"olc_star", "V~_ac"})) return row;
  const auto hypotheses = corollary_vb_hypotheses(a);
  row.corrected = true;
  row.hypotheses = hypotheses.list();
  const Truth hold = all_hold(row.hypotheses);
  const auto star_support = support_states(a.data_star.data);
  Check<S> bound;
  bound.claim = "V* - V~_ac <= bound on supp(P_D*(s_t))";
  set_bound(bound, a, [&](const auto& g, const auto& x) { return bounds::corollary_vb(g, h, x[0]); },
            {*hypotheses.star_weak_olc.constant}, {hypotheses.star_weak_olc.error}, {S(0)}, {S(1)});
  bound.actual_error = gap_error(a, a.v_tilde_ac, value_source("V~_ac"));
  if (!evaluate_check(bound, star_support, hold, gap_to_optimal(a, a.v_tilde_ac)))
    row.not_evaluated = "no state in scope";
  row.checks.push_back(bound);
  if (a.have_chunks && a.has("V*_ac")) {
    Check<S> first;
    first.claim = "V* - V*_ac <= V* - V~_ac, i.e. V~_ac - V*_ac <= 0 (the first inequality)";
    first.actual_error = value_error(a, a.v_tilde_ac.error_bound, value_source("V~_ac")) +
                         value_error(a, a.v_star_ac.error_bound, value_source("V*_ac"));
    evaluate_check(first, star_support, hold, [&](int s) {
      const auto i = static_cast<std::size_t>(s);
      return ValueRange<S>{a.v_tilde_ac.lo[i] - a.v_star_ac.V[i], a.v_tilde_ac.hi[i] - a.v_star_ac.V[i]};
    });
    row.checks.push_back(first);
  }
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_COROLLARY_VB_INSTANTIATIONS, )

}  // namespace olc::results
