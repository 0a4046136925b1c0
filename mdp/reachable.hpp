// The states the data can reach, and the instance they induce. Every quantity
// of the paper at a state s (V*, Q*, Vhat_ac, V_ac, V+_ac, V*_ac, ..., the
// data's laws P_D and P°_D) is a fixed point or an expectation over paths
// that start at s and follow T under some actions, so it depends only on the
// states reachable from s; the closure of the data's states under every
// action is therefore closed for all of them, and the analysis of the
// induced instance gives the same value at each of its states.
#pragma once

#include <vector>

#include "mdp/data.hpp"

namespace olc {

// Every state that appears in D or D* (when given): each component's start
// states and every state of an explicit segment (any position), ascending,
// without repeats.
template <class S>
std::vector<int> data_states(const Instance<S>& instance);

// reached[s] != 0 iff s is reachable from `from` under any action of the MDP
// (`from` itself included): a breadth-first search over the positive
// transitions, iterative.
template <class S>
std::vector<char> reachable_states(const Mdp<S>& mdp, const std::vector<int>& from);

// The closure of the data: the states reachable from data_states(instance),
// ascending.
template <class S>
std::vector<int> data_closure(const Instance<S>& instance);

// The instance induced by `kept` (ascending, closed under T for every
// action): its states renumbered 0, 1, ... in the order of `kept`, with the
// same names, actions, rewards, gamma, terminal flags, h, n, D and D*.
// Keeping the order keeps every iteration over states, hence every tie-break,
// as on the whole instance.
template <class S>
Instance<S> induced_instance(const Instance<S>& instance, const std::vector<int>& kept);

// Compiled once per scalar in mdp/reachable.cpp.
#define OLC_REACHABLE_INSTANTIATIONS(PREFIX, S)                                                           \
  PREFIX template std::vector<int> data_states<S>(const Instance<S>& instance);                           \
  PREFIX template std::vector<char> reachable_states<S>(const Mdp<S>& mdp, const std::vector<int>& from); \
  PREFIX template std::vector<int> data_closure<S>(const Instance<S>& instance);                          \
  PREFIX template Instance<S> induced_instance<S>(const Instance<S>& instance, const std::vector<int>& kept);
OLC_FOR_EACH_SCALAR(OLC_REACHABLE_INSTANTIATIONS, extern)

}  // namespace olc
