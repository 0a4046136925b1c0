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
  Hypothesis<S> star_closed;                               // the correction (reports/errata.md)
  S eps{0}, eps_error{0};                                  // the eps_h the bound is applied with
  std::vector<Hypothesis<S>> list() const {
    return {data_obeys_dynamics, star_obeys_dynamics, star_optimal, data_strong_olc,
            star_strong_olc,     chunk_support,       star_closed};
  }
};

template <class S>
ThmSuboptactHypotheses<S> thm_suboptact_hypotheses(const Analysis<S>& a);

// thm:suboptact's bound at the computed eps_h, in reward units, with its error;
// closed_form(gamma, eps) is generic over the scalar (set_bound).
template <class S, class F>
void set_eps_bound(Check<S>& check, const Analysis<S>& a, const ThmSuboptactHypotheses<S>& h, F closed_form) {
  set_bound(check, a, [&](const auto& g, const auto& x) { return closed_form(g, x[0]); }, {h.eps}, {h.eps_error},
            {S(0)}, {S(1)});
}

template <class S>
ResultRow<S> thm_suboptact(const Analysis<S>& a);

// Compiled once per scalar in properties/results/thm_suboptact.cpp.
#define OLC_THM_SUBOPTACT_INSTANTIATIONS(PREFIX, S)                                            \
  PREFIX template ThmSuboptactHypotheses<S> thm_suboptact_hypotheses<S>(const Analysis<S>& a); \
  PREFIX template ResultRow<S> thm_suboptact<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_THM_SUBOPTACT_INSTANTIATIONS, extern)

}  // namespace olc::results
