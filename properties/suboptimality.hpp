// How sub-optimal the data is for n-step returns: for (s_t, a_t) in
// supp(P_D(s_t, a_t)), the loss
//   L_n(s_t, a_t) = Q*(s_t, a_t) - E_D[R_{t:t+n} + gamma^n V*(s_{t+n}) | s_t, a_t];
// D is delta_n-sub-optimal (def:suboptdata) for delta_n = min L_n and
// delta~_n-optimal (def:suboptdata-complete) for delta~_n = max L_n.
// E_D given (s_t, a_t) is the joint with a_t = a (data_marginals with
// first_action) divided by P_D(a_t = a | s_t).
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "mdp/data_index.hpp"
#include "mdp/distributions.hpp"

namespace olc {

template <class S>
struct Suboptimality {
  std::map<std::pair<int, int>, S> loss;  // L_n(s, a) on supp(P_D(s_t, a_t))
  S delta{0};                             // delta_n = min L_n (def:suboptdata)
  std::pair<int, int> delta_at{-1, -1};
  S delta_tilde{0};  // delta~_n = max L_n (def:suboptdata-complete)
  std::pair<int, int> delta_tilde_at{-1, -1};
};

// V, Q: V* per state and Q* at mdp.index(s, a) (optimal_values(mdp).V / .Q).
template <class S>
Suboptimality<S> data_suboptimality(const Mdp<S>& mdp, const DataDistribution<S>& data, int n, const std::vector<S>& V,
                                    const std::vector<S>& Q);
// From D's index (built with first_actions, over n steps).
template <class S>
Suboptimality<S> data_suboptimality(const Mdp<S>& mdp, const DataIndex<S>& index, const std::vector<S>& V,
                                    const std::vector<S>& Q);

// Compiled once per scalar in properties/suboptimality.cpp.
#define OLC_SUBOPTIMALITY_INSTANTIATIONS(PREFIX, S)                                                                 \
  PREFIX template Suboptimality<S> data_suboptimality<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int n, \
                                                         const std::vector<S>& V, const std::vector<S>& Q);         \
  PREFIX template Suboptimality<S> data_suboptimality<S>(const Mdp<S>& mdp, const DataIndex<S>& index,              \
                                                         const std::vector<S>& V, const std::vector<S>& Q);
OLC_FOR_EACH_SCALAR(OLC_SUBOPTIMALITY_INSTANTIATIONS, extern)

}  // namespace olc
