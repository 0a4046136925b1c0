// thm:ssf-bound (Closed-loop Execution in the Absence of Stochastic
// Shortcuts): D alpha-open-loop mixed (Open-loop Data Mix: P_D(.|s_t) =
// beta P_D*(.|s_t) + (1-beta) P_D°(.|s_t) with ONE beta in [0, 1), D* optimal,
// D° strongly OLC) and M free of theta_h-stochastic shortcuts give, on
// supp(P_D*(s_t)), V* - V-bullet <= alpha/((1-gamma)^2 (1-gamma^h (1-alpha)))
// + theta gamma^h/((1-gamma)(1-gamma^h)). D* and D° are the components
// flagged optimal and open_loop.
#pragma once

#include "properties/results/common.hpp"

namespace olc::results {

template <class S>
struct ThmSsfBoundHypotheses {
  Hypothesis<S> data_obeys_dynamics;   // assumption:data
  Hypothesis<S> decomposable;          // every component is flagged optimal or open_loop, D* and D° both present
  Hypothesis<S> star_optimal;          // D* collected by an optimal policy
  Hypothesis<S> open_loop_consistent;  // D° strongly 0-OLC ("strongly open-loop consistent")
  Hypothesis<S> one_beta;              // the mixture weight of D* given s_t is one beta < 1 at every s_t
  Hypothesis<S> alpha;                 // the least alpha of eq:ssf-bound-c2 (with that beta)
  Hypothesis<S> shortcuts;             // the least theta_h of def:ss
  std::vector<Hypothesis<S>> list() const {
    return {data_obeys_dynamics, decomposable, star_optimal, open_loop_consistent, one_beta, alpha, shortcuts};
  }
};

template <class S>
ThmSsfBoundHypotheses<S> thm_ssf_bound_hypotheses(const Analysis<S>& a);

template <class S>
ResultRow<S> thm_ssf_bound(const Analysis<S>& a);

// Compiled once per scalar in properties/results/thm_ssf_bound.cpp.
#define OLC_THM_SSF_BOUND_INSTANTIATIONS(PREFIX, S)                                           \
  PREFIX template ThmSsfBoundHypotheses<S> thm_ssf_bound_hypotheses<S>(const Analysis<S>& a); \
  PREFIX template ResultRow<S> thm_ssf_bound<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_THM_SSF_BOUND_INSTANTIATIONS, extern)

}  // namespace olc::results
