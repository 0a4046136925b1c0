// thm:suboptact (AC Q-Learning under Strong OLC): if D and D* are strongly
// eps_h-OLC and supp(P_D(s_t, a_{t:t+h})) contains supp(P_D*(s_t, a_{t:t+h})),
// then on supp(P_D*(s_t)), V* - V+_ac <= eps gamma/(1-gamma) [2/(1-(1-2eps)gamma^h)
// + 1/(1-(1-eps)gamma^h)]. D* is data of an optimal policy (the paper's
// notation); eps is the larger of the two computed strong eps_h.
#pragma once

#include "properties/results/common.hpp"

namespace olc::results {

template <class S>
struct ThmSuboptactHypotheses {
  Hypothesis<S> data_obeys_dynamics, star_obeys_dynamics;  // assumption:data
  Hypothesis<S> star_optimal;                              // D* collected by an optimal policy
  Hypothesis<S> data_strong_olc, star_strong_olc;          // the computed strong eps_h of D and D*
  Hypothesis<S> chunk_support;                             // supp(D) contains supp(D*), per chunk
  S eps{0}, eps_error{0};                                  // the eps_h the bound is applied with
  std::vector<Hypothesis<S>> list() const {
    return {data_obeys_dynamics, star_obeys_dynamics, star_optimal, data_strong_olc, star_strong_olc, chunk_support};
  }
};

template <class S>
ThmSuboptactHypotheses<S> thm_suboptact_hypotheses(const Analysis<S>& a) {
  ThmSuboptactHypotheses<S> h{obeys_dynamics(a, false),
                              obeys_dynamics(a, true),
                              star_optimal(a),
                              olc_constant("D", true, a.olc, a),
                              olc_constant("D*", true, a.olc_star, a),
                              chunk_support(a)};
  h.eps = std::max(a.olc.strong_eps, a.olc_star.strong_eps);
  h.eps_error = a.errors.probability;
  return h;
}

// thm:suboptact's bound at the computed eps_h, in reward units, with its error.
template <class S, class F>
void set_eps_bound(Check<S>& check, const Analysis<S>& a, const ThmSuboptactHypotheses<S>& h, F closed_form) {
  set_bound(check, a, [&](const std::vector<S>& x) { return closed_form(x[0]); }, {h.eps}, {h.eps_error}, {S(0)},
            {S(1)});
}

template <class S>
ResultRow<S> thm_suboptact(const Analysis<S>& a) {
  const S gamma = a.instance->mdp.gamma;
  const int h = a.instance->h;
  ResultRow<S> row;
  row.label = "thm:suboptact";
  row.statement = "V* - V+_ac <= eps gamma/(1-gamma) [2/(1-(1-2eps)gamma^h) + 1/(1-(1-eps)gamma^h)]";
  if (needs_missing(row, a, {"olc", "olc_star", "Vhat+_ac", "V+_ac", "chunk_support"})) return row;
  const auto hypotheses = thm_suboptact_hypotheses(a);
  row.hypotheses = hypotheses.list();
  Check<S> check;
  check.claim = "V* - V+_ac <= bound on supp(P_D*(s_t))";
  set_eps_bound(check, a, hypotheses, [&](const S& eps) { return bounds::suboptact(gamma, h, eps); });
  check.actual_error = gap_error(a, a.v_plus_ac);
  if (!evaluate_check(check, support_states(a.data_star.data), all_hold(row.hypotheses),
                      gap_to_optimal(a, a.v_plus_ac)))
    row.not_evaluated = "no state in scope";
  row.checks.push_back(check);
  finish_row(row);
  return row;
}

}  // namespace olc::results
