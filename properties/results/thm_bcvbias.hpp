// thm:bcvbias (AC Value Bias): under weak eps_h-OLC of D, for s_t in
// supp(P_D(s_t)), |V_ac - Vhat_ac| <= gamma eps / ((1-gamma)(1-(1-eps)gamma^h)).
#pragma once

#include "properties/results/common.hpp"

namespace olc::results {

template <class S>
struct ThmBcvbiasHypotheses {
  Hypothesis<S> data_obeys_dynamics;  // assumption:data
  Hypothesis<S> weak_olc;             // the computed weak eps_h of D
  std::vector<Hypothesis<S>> list() const { return {data_obeys_dynamics, weak_olc}; }
};

template <class S>
ThmBcvbiasHypotheses<S> thm_bcvbias_hypotheses(const Analysis<S>& a);

template <class S>
ResultRow<S> thm_bcvbias(const Analysis<S>& a);

// Compiled once per scalar in properties/results/thm_bcvbias.cpp.
#define OLC_THM_BCVBIAS_INSTANTIATIONS(PREFIX, S)                                          \
  PREFIX template ThmBcvbiasHypotheses<S> thm_bcvbias_hypotheses<S>(const Analysis<S>& a); \
  PREFIX template ResultRow<S> thm_bcvbias<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_THM_BCVBIAS_INSTANTIATIONS, extern)

}  // namespace olc::results
