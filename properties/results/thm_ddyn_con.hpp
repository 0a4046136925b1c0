// thm:ddyn-con (Deterministic Dynamics are Weakly OLC): for eps-deterministic
// T, any data collected in the MDP is weakly eps_h-OLC for eps_h >=
// 3 (1 - (1-eps)^(h-1)). A statement about eps_h itself (no reward rescaling).
#pragma once

#include "properties/results/common.hpp"

namespace olc::results {

template <class S>
struct ThmDdynConHypotheses {
  Hypothesis<S> data_obeys_dynamics;  // "data collected from M" (assumption:data)
  Hypothesis<S> determinism;          // the least eps for which T is eps-deterministic
  std::vector<Hypothesis<S>> list() const { return {data_obeys_dynamics, determinism}; }
};

template <class S>
ThmDdynConHypotheses<S> thm_ddyn_con_hypotheses(const Analysis<S>& a);

template <class S>
ResultRow<S> thm_ddyn_con(const Analysis<S>& a);

// Compiled once per scalar in properties/results/thm_ddyn_con.cpp.
#define OLC_THM_DDYN_CON_INSTANTIATIONS(PREFIX, S)                                          \
  PREFIX template ThmDdynConHypotheses<S> thm_ddyn_con_hypotheses<S>(const Analysis<S>& a); \
  PREFIX template ResultRow<S> thm_ddyn_con<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_THM_DDYN_CON_INSTANTIATIONS, extern)

}  // namespace olc::results
