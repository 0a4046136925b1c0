// The bodies of properties/results/common.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/results/common.hpp"

namespace olc::results {

template <class S>
std::string state_name(const Analysis<S>& a, int s) {
  return a.instance->mdp.state_names[static_cast<std::size_t>(s)];
}

template <class S>
S in_units(const Analysis<S>& a, const S& x) {
  return a.scale.range == S(0) ? S(0) : x / a.scale.range;
}

template <class S>
Hypothesis<S> obeys_dynamics(const Analysis<S>& a, bool star) {
  const auto& d = star ? a.dynamics_star : a.dynamics;
  std::string who = star ? "D*" : "D";
  auto h = hypothesis<S>(who + " obeys the dynamics (assumption:data: s_{t+k+1} ~ T given the history)", Truth::yes);
  if (!d.empirical || d.step < 0) return h;  // rolled out in T by construction, or every history matches T
  h.holds = is_zero(d.tv, a.errors.probability);
  const auto& mdp = a.instance->mdp;
  std::string history;
  for (std::size_t i = 0; i < d.history_states.size(); ++i)
    history += (i ? ", " : "") + mdp.state_names[static_cast<std::size_t>(d.history_states[i])] + ", " +
               mdp.action_names[static_cast<std::size_t>(d.history_actions[i])];
  h.constant = d.tv;
  h.error = a.errors.probability;
  h.witness =
      "after the history (" + history + ") " + who + "'s next state is " + to_text(d.tv) + " in total variation from T";
  return h;
}

template <class S>
Hypothesis<S> star_optimal(const Analysis<S>& a) {
  const auto& check = a.data_star_optimal;
  return hypothesis<S>("D* (" + a.data_star.source + ") is collected by an optimal policy", check.optimal,
                       check.witness);
}

template <class S>
Hypothesis<S> flagged_star_optimal(const Analysis<S>& a) {
  if (a.flagged.components.empty())
    return hypothesis<S>("D has a component flagged optimal (D*)", Truth::no, "no component is flagged optimal");
  return hypothesis<S>("D* (the components flagged optimal) is collected by an optimal policy",
                       a.flagged_optimal.optimal, a.flagged_optimal.witness);
}

template <class S>
Hypothesis<S> star_closed(const Analysis<S>& a) {
  return hypothesis<S>(
      "supp(P_D*(s_t)) contains the non-terminal s_{t+h} of D*'s segments (corrected, reports/errata.md)",
      a.star_closure_gap ? Truth::no : Truth::yes, a.star_closure_gap.value_or(""));
}

template <class S>
void unless_evaluated(Hypothesis<S>& h, const Analysis<S>& a, const char* quantity) {
  if (auto missing = a.missing({quantity})) h.holds = Truth::undecided, h.witness = "not evaluated: " + *missing;
}

template <class S>
Hypothesis<S> olc_constant(const std::string& who, bool strong, const OlcResult<S>& olc, const Analysis<S>& a) {
  auto h = constant_hypothesis<S>(who + (strong ? " strongly" : " weakly") + " eps_h-OLC (def:olc)",
                                  strong ? olc.strong_eps : olc.weak_eps, a.errors.probability);
  unless_evaluated(h, a, &olc == &a.olc ? "olc" : "olc_star");
  return h;
}

template <class S>
Hypothesis<S> chunk_support(const Analysis<S>& a) {
  auto h = hypothesis<S>("supp(P_D(s_t, a_{t:t+h})) contains supp(P_D*(s_t, a_{t:t+h}))",
                         a.chunk_support_gap ? Truth::no : Truth::yes, a.chunk_support_gap.value_or(""));
  unless_evaluated(h, a, "chunk_support");
  return h;
}

template <class S>
Truth through_ties(const Analysis<S>& a, bool fails) {
  if (!fails) return Truth::yes;
  return a.fixed_point.ties_certain ? Truth::no : Truth::undecided;
}

template <class S>
S value_error(const Analysis<S>& a, const S& solver, ValueSource source) {
  return a.errors.value(solver, source);
}

template <class S>
S unbounded() {
  return S(1e300);
}

template <class S>
Enclosed<S> reward_range(const Analysis<S>& a) {
  if (!a.scale.rescaled) return {S(1), S(0)};
  // range = hi - lo, each rounded from the input by at most rounding.reward.
  const S& range = a.scale.range;
  return {range, round_up<S>(exact_rational(unit_roundoff<S>() * abs_value(range)) +
                             Rational(2) * exact_rational(a.instance->mdp.rounding.reward))};
}

template <class S>
S gap_error(const Analysis<S>& a, const ExecutedValue<S>& e, ValueSource source) {
  return value_error(a, a.optimal.error_bound, value_source("V*")) + value_error(a, e.error_bound, source);
}

template <class S>
bool needs_missing(ResultRow<S>& row, const Analysis<S>& a, std::initializer_list<const char*> quantities) {
  auto missing = a.missing(quantities);
  if (!missing) return false;
  row.not_evaluated = "needs " + *missing;
  finish_row(row);
  return true;
}

OLC_FOR_EACH_SCALAR(OLC_COMMON_INSTANTIATIONS, )

}  // namespace olc::results
