// assumption:data: the data's states follow T, s_{t+k+1} ~ T(. | s_{t+k},
// a_{t+k}) given the whole history s_t, a_t, ..., s_{t+k}, a_{t+k}. Markov and
// open-loop components meet it by construction (their segments are rolled
// out in T). Explicit segments and episodes meet it only if, for every
// history the data has, the weighted frequencies of the next state equal T;
// the components with such data are pooled, since D's law given a history is
// their mixture (the rolled-out components contribute T itself).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "mdp/distributions.hpp"

namespace olc {

template <class S>
struct DataDynamics {
  bool empirical = false;  // some component is explicit segments or episodes
  S tv{0};                 // largest D_TV(P_D(s_{t+k+1} | history) || T(. | s_{t+k}, a_{t+k}))
  std::vector<int> history_states, history_actions;  // the history attaining it
  int step = -1;                                     // its k
};

template <class S>
DataDynamics<S> data_dynamics(const Mdp<S>& mdp, const DataDistribution<S>& data);

// Compiled once per scalar in properties/data_dynamics.cpp.
#define OLC_DATA_DYNAMICS_INSTANTIATIONS(PREFIX, S) \
  PREFIX template DataDynamics<S> data_dynamics<S>(const Mdp<S>& mdp, const DataDistribution<S>& data);
OLC_FOR_EACH_SCALAR(OLC_DATA_DYNAMICS_INSTANTIATIONS, extern)

}  // namespace olc
