// The bodies of properties/results/thm_ddyn_con.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/thm_ddyn_con.hpp"

namespace olc::results {

template <class S>
ThmDdynConHypotheses<S> thm_ddyn_con_hypotheses(const Analysis<S>& a) {
  auto determinism = constant_hypothesis<S>("T is eps-deterministic", a.determinism.eps, a.errors.probability);
  if (a.determinism.state >= 0)
    determinism.witness = "attained at " + state_name(a, a.determinism.state) + ", " +
                          a.instance->mdp.action_names[static_cast<std::size_t>(a.determinism.action)];
  return {obeys_dynamics(a, false), determinism};
}

template <class S>
ResultRow<S> thm_ddyn_con(const Analysis<S>& a) {
  const int h = a.instance->h;
  ResultRow<S> row;
  row.label = "thm:ddyn-con";
  row.statement = "eps-deterministic T: D weakly eps_h-OLC for eps_h >= 3 (1 - (1-eps)^(h-1))";
  if (needs_missing(row, a, {"olc"})) return row;
  const auto hypotheses = thm_ddyn_con_hypotheses(a);
  row.hypotheses = hypotheses.list();
  Check<S> check;
  check.claim = "the weak eps_h of D <= bound";
  set_bound(
      check, a, [&](const auto&, const auto& x) { return bounds::ddyn_con(h, x[0]); },
      {*hypotheses.determinism.constant}, {hypotheses.determinism.error}, {S(0)}, {S(1)}, false);
  check.actual_error = a.errors.probability;
  evaluate_check(check, {a.olc.weak_state}, all_hold(row.hypotheses), [&](int) {
    return ValueRange<S>{a.olc.weak_eps, a.olc.weak_eps};
  });
  row.checks.push_back(check);
  row.note = "actual = the weak eps_h of D";
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_THM_DDYN_CON_INSTANTIATIONS, )

}  // namespace olc::results
