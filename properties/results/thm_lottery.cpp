// The bodies of properties/results/thm_lottery.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/thm_lottery.hpp"

namespace olc::results {

template <class S>
ResultRow<S> thm_lottery(const Analysis<S>& a) {
  const S gamma = a.instance->mdp.gamma;
  ResultRow<S> row;
  row.label = "thm:lottery";
  row.statement = "weak OLC alone: V* - V+_ac = V*_ac - V+_ac = gamma c / (1 - gamma) is attainable, c < 1/2";
  if (needs_missing(row, a, {"olc", "V+_ac", "V*_ac", "chunk_support"})) return row;
  row.informational = true;
  row.hypotheses = {olc_constant("D", false, a.olc, a), chunk_support(a)};
  Check<S> check;
  check.claim = "V* - V+_ac on supp(P_D*(s_t))";
  check.actual_error = gap_error(a, a.v_plus_ac, value_source("V+_ac"));
  evaluate_check(check, support_states(a.data_star.data), Truth::yes, gap_to_optimal(a, a.v_plus_ac));
  if (check.witness >= 0 && gamma != S(0)) {
    check.bound = check.actual.hi;  // what the instance attains: a computed value, with its error
    check.bound_error = check.actual_error;
    row.note = "attained c = (1 - gamma) (V* - V+_ac) / (gamma * range) = " +
               to_text(in_units(a, check.actual.hi) * (S(1) - gamma) / gamma) + "; V*_ac - V+_ac = " +
               to_text(a.v_star_ac.V[static_cast<std::size_t>(check.witness)] -
                       a.v_plus_ac.hi[static_cast<std::size_t>(check.witness)]);
  }
  check.verdict = Verdict::informational;
  row.checks.push_back(check);
  finish_row(row);
  return row;
}

OLC_FOR_EACH_SCALAR(OLC_THM_LOTTERY_INSTANTIATIONS, )

}  // namespace olc::results
