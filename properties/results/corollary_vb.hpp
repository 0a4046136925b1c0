// corollary:vb (Optimality Gap for AC Policy): for D* collected by an optimal
// policy and weakly eps_h-OLC, for s_t in supp(P_D*(s_t)),
// V* - V*_ac <= V* - V~_ac <= gamma eps / ((1-gamma)(1-(1-eps)gamma^h)).
// Both inequalities are checked: the bound, and V*_ac >= V~_ac.
#pragma once

#include "properties/results/common.hpp"

namespace olc::results {

template <class S>
struct CorollaryVbHypotheses {
  Hypothesis<S> star_obeys_dynamics;  // assumption:data for D*
  Hypothesis<S> star_optimal;         // D* collected by an optimal policy
  Hypothesis<S> star_weak_olc;        // the computed weak eps_h of D*
  Hypothesis<S> star_closed;          // the correction (reports/errata.md)
  std::vector<Hypothesis<S>> list() const { return {star_obeys_dynamics, star_optimal, star_weak_olc, star_closed}; }
};

template <class S>
CorollaryVbHypotheses<S> corollary_vb_hypotheses(const Analysis<S>& a);

template <class S>
ResultRow<S> corollary_vb(const Analysis<S>& a);

// Compiled once per scalar in properties/results/corollary_vb.cpp.
#define OLC_COROLLARY_VB_INSTANTIATIONS(PREFIX, S)                                           \
  PREFIX template CorollaryVbHypotheses<S> corollary_vb_hypotheses<S>(const Analysis<S>& a); \
  PREFIX template ResultRow<S> corollary_vb<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_COROLLARY_VB_INSTANTIATIONS, extern)

}  // namespace olc::results
