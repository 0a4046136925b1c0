// V*, Q*: the optimal closed-loop values (over available actions only).
#pragma once

#include <vector>

#include "mdp/mdp.hpp"
#include "solvers/semi_mdp.hpp"

namespace olc {

template <class S>
struct OptimalValues {
  std::vector<S> V;                      // V*(s)
  std::vector<S> Q;                      // Q*(s, a) at mdp.index(s, a); unavailable actions hold 0
  std::vector<std::vector<int>> greedy;  // per state, every action attaining V*(s) (floating: within rounding)
  // Per state: every action listed in greedy certainly attains V*(s). Always
  // in exact mode; in the floating modes when the candidates within rounding
  // are indistinguishable (same reward and successor law), since the argmax
  // is among them.
  std::vector<char> greedy_certain;
  S error_bound{0};  // certified sup-norm error (floating modes)
};

// Two actions with the same reward and successor law have the same Q* in
// exact arithmetic, whatever the rounding.
template <class S>
bool same_action_data(const Mdp<S>& mdp, int s, int a, int b);

// The semi-MDP whose options are the primitive actions, tagged by action.
template <class S>
SemiMdp<S> primitive_model(const Mdp<S>& mdp, std::vector<std::vector<int>>* tags = nullptr);

template <class S>
OptimalValues<S> optimal_values(const Mdp<S>& mdp);

// Compiled once per scalar in solvers/optimal.cpp.
#define OLC_OPTIMAL_INSTANTIATIONS(PREFIX, S)                                                            \
  PREFIX template bool same_action_data<S>(const Mdp<S>& mdp, int s, int a, int b);                      \
  PREFIX template SemiMdp<S> primitive_model<S>(const Mdp<S>& mdp, std::vector<std::vector<int>>* tags); \
  PREFIX template OptimalValues<S> optimal_values<S>(const Mdp<S>& mdp);
OLC_FOR_EACH_SCALAR(OLC_OPTIMAL_INSTANTIATIONS, extern)

}  // namespace olc
