// thm:optvar (Closed-loop AC Policy under Bounded OV), as corrected in
// reports/errata/thm_optvar.md: the printed min(thL, thG) term is false, and
// the proof needs D* (D's components flagged optimal) to cover where pi-bullet
// and D's segments go. Then on supp(P_D*(s_t)),
// V* - V-bullet <= (thL + thG) / ((1-gamma)(1-gamma^h)).
#pragma once

#include "properties/results/common.hpp"

namespace olc::results {

template <class S>
struct ThmOptvarHypotheses {
  Hypothesis<S> components_obey_dynamics;               // "each component satisfies assumption:data"
  Hypothesis<S> star_optimal;                           // D* = the flagged components, collected by an optimal policy
  Hypothesis<S> coverage;                               // added by the correction
  Hypothesis<S> local_variability, global_variability;  // theta_L, theta_G (def:opt-var)
  std::vector<Hypothesis<S>> list() const {
    return {components_obey_dynamics, star_optimal, coverage, local_variability, global_variability};
  }
};

template <class S>
ThmOptvarHypotheses<S> thm_optvar_hypotheses(const Analysis<S>& a);

template <class S>
ResultRow<S> thm_optvar(const Analysis<S>& a);

// Compiled once per scalar in properties/results/thm_optvar.cpp.
#define OLC_THM_OPTVAR_INSTANTIATIONS(PREFIX, S)                                         \
  PREFIX template ThmOptvarHypotheses<S> thm_optvar_hypotheses<S>(const Analysis<S>& a); \
  PREFIX template ResultRow<S> thm_optvar<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_THM_OPTVAR_INSTANTIATIONS, extern)

}  // namespace olc::results
