// thm:compare (action chunking vs n-step returns), as corrected in
// reports/errata/thm_compare.md: the stated hypotheses (D strongly OLC, state
// supports) are not enough; with thm:suboptact's (D and D* strongly eps-OLC,
// chunk supports, D* optimal) and D delta_n-sub-optimal (def:suboptdata, n > 1),
// V+_ac - Vhat+_n >= delta_n / (1 - gamma^n) - (the bound of thm:suboptact).
#pragma once

#include "properties/results/thm_suboptact.hpp"

namespace olc::results {

template <class S>
struct ThmCompareHypotheses {
  ThmSuboptactHypotheses<S> suboptact;
  Hypothesis<S> backup_longer_than_one;  // def:suboptdata needs n > 1
  Hypothesis<S> suboptimality;           // the computed delta_n of D
  std::vector<Hypothesis<S>> list() const {
    auto out = suboptact.list();
    out.push_back(backup_longer_than_one);
    out.push_back(suboptimality);
    return out;
  }
};

template <class S>
ThmCompareHypotheses<S> thm_compare_hypotheses(const Analysis<S>& a);

template <class S>
ResultRow<S> thm_compare(const Analysis<S>& a);

// Compiled once per scalar in properties/results/thm_compare.cpp.
#define OLC_THM_COMPARE_INSTANTIATIONS(PREFIX, S)                                          \
  PREFIX template ThmCompareHypotheses<S> thm_compare_hypotheses<S>(const Analysis<S>& a); \
  PREFIX template ResultRow<S> thm_compare<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_THM_COMPARE_INSTANTIATIONS, extern)

}  // namespace olc::results
