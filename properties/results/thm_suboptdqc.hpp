// thm:suboptdqc (Optimality of Closed-loop Execution), as corrected in
// reports/errata/thm_suboptdqc.md: under thm:suboptact's hypotheses, and if
// closed-loop execution of pi-bullet from supp(P_D*(s_t)) stays in
// supp(P_D*(s_t)) (where the proof applies thm:suboptact again), then
// V* - V-bullet <= (the bound of thm:suboptact) / (1 - gamma).
#pragma once

#include "properties/results/thm_suboptact.hpp"

namespace olc::results {

template <class S>
struct ThmSuboptdqcHypotheses {
  ThmSuboptactHypotheses<S> suboptact;
  Hypothesis<S> execution_stays_in_star;  // the corrected statement's added hypothesis
  std::vector<Hypothesis<S>> list() const {
    auto out = suboptact.list();
    out.push_back(execution_stays_in_star);
    return out;
  }
};

template <class S>
ThmSuboptdqcHypotheses<S> thm_suboptdqc_hypotheses(const Analysis<S>& a);

template <class S>
ResultRow<S> thm_suboptdqc(const Analysis<S>& a);

// Compiled once per scalar in properties/results/thm_suboptdqc.cpp.
#define OLC_THM_SUBOPTDQC_INSTANTIATIONS(PREFIX, S)                                            \
  PREFIX template ThmSuboptdqcHypotheses<S> thm_suboptdqc_hypotheses<S>(const Analysis<S>& a); \
  PREFIX template ResultRow<S> thm_suboptdqc<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_THM_SUBOPTDQC_INSTANTIATIONS, extern)

}  // namespace olc::results
