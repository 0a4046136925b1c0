// prop:comparetight (proof:comparetight, fig:ns-example).
//
// prop_comparetight_paper: the MDP of fig:ns-example. X --1, r=1--> Y,
// X --0, r=1-c2--> Z; Y --0, r=1--> Y, Y --1, r=0--> Y; Z absorbing with
// r = 1-c2. D: pi(X) = uniform, pi(Y) = 0 w.p. alpha, 1 w.p. 1-alpha (Z: 0),
// started in X, Y, Z (s_{t+n} lies in {Y, Z}). alpha and c2 are left to the
// caller: the proof's alpha = 1 - delta~/(gamma - gamma^n) makes the data
// only delta~/(1-gamma)-optimal (reports/errata/prop_comparetight.md).
//
// prop_comparetight: a reading that attains the statement on its whole range.
// Two changes: (1) X --0, r=1-c--> X (the loss recurs at every step, where
// the paper's single decision into Z can cost at most delta~/(1-gamma^n));
// (2) the data is step-indexed within the segment (non-Markov behaviour, as
// assumption:data allows): step 0 plays uniform at X and 0 at Y, step 1
// plays 1 at X and alpha-mixes at Y, later steps play 1 at X and 0 at Y. So
// only step 1 is sub-optimal: delta~_n = (1-alpha) gamma, i.e. alpha =
// 1 - delta~/gamma, and Qhat+_n(X,0) - Qhat+_n(X,1) = delta~ - c; with
// c = delta~ - (1-gamma) sigma, pi+_n(X) = 0 and V* - V+_n = c/(1-gamma).
// D* = pi*(X) = 1, pi*(Y) = 0 from X and Y.
#pragma once

#include <string>

#include "mdp/data.hpp"

namespace olc::constructions {

namespace detail {

template <class S>
DataDistribution<S> comparetight_data_star(int num_states, int x, int y) {
  DataDistribution<S> star;
  star.json_path = "data_star";
  Component<S> optimal;
  optimal.name = "pi*";
  optimal.json_path = "data_star.components[0]";
  optimal.weight = S(1);
  optimal.start[x] = S(1) / S(2);
  optimal.start[y] = S(1) / S(2);
  optimal.optimal = true;
  MarkovBehaviour<S> policy;
  policy.steps.resize(1);
  policy.steps[0].at_state.resize(static_cast<std::size_t>(num_states));
  policy.steps[0].at_state[static_cast<std::size_t>(x)] = {{1, S(1)}};
  policy.steps[0].at_state[static_cast<std::size_t>(y)] = {{0, S(1)}};
  optimal.behaviour = std::move(policy);
  star.components.push_back(std::move(optimal));
  return star;
}

}  // namespace detail

// Requires n >= 1, h >= 1, alpha in [0, 1], c2 in [0, 1].
template <class S>
Instance<S> prop_comparetight_paper(int n, int h, const S& gamma, const S& alpha, const S& c2) {
  enum { X, Y, Z };
  const S one(1), half = S(1) / S(2);
  Instance<S> instance;
  instance.h = h;
  instance.n = n;
  auto& mdp = instance.mdp = make_mdp<S>({"X", "Y", "Z"}, {"0", "1"}, gamma);
  set_transition(mdp, X, 1, Y, one), set_reward(mdp, X, 1, one);
  set_transition(mdp, X, 0, Z, one), set_reward(mdp, X, 0, one - c2);
  set_transition(mdp, Y, 0, Y, one), set_reward(mdp, Y, 0, one);
  set_transition(mdp, Y, 1, Y, one), set_reward(mdp, Y, 1, S(0));
  for (int a = 0; a < 2; ++a) set_transition(mdp, Z, a, Z, one), set_reward(mdp, Z, a, one - c2);
  Component<S> c;
  c.name = "pi";
  c.json_path = "data.components[0]";
  c.weight = one;
  for (int s : {int(X), int(Y), int(Z)}) c.start[s] = S(1) / S(3);
  MarkovBehaviour<S> policy;
  policy.steps.resize(1);
  auto& at = policy.steps[0].at_state;
  at.resize(3);
  at[X] = {{0, half}, {1, half}};
  at[Y] = {{0, alpha}, {1, one - alpha}};
  at[Z] = {{0, one}};
  c.behaviour = std::move(policy);
  instance.data.components.push_back(std::move(c));
  instance.data_star = detail::comparetight_data_star<S>(3, X, Y);
  return instance;
}

// Requires n >= 2, h >= 1, delta_tilde in (0, gamma), sigma in (0, delta_tilde/(1-gamma)).
template <class S>
Instance<S> prop_comparetight(int n, int h, const S& gamma, const S& delta_tilde, const S& sigma) {
  enum { X, Y };
  const S one(1), half = S(1) / S(2);
  const S alpha = one - delta_tilde / gamma, c = delta_tilde - (one - gamma) * sigma;
  Instance<S> instance;
  instance.h = h;
  instance.n = n;
  auto& mdp = instance.mdp = make_mdp<S>({"X", "Y"}, {"0", "1"}, gamma);
  set_transition(mdp, X, 1, Y, one), set_reward(mdp, X, 1, one);
  set_transition(mdp, X, 0, X, one), set_reward(mdp, X, 0, one - c);
  set_transition(mdp, Y, 0, Y, one), set_reward(mdp, Y, 0, one);
  set_transition(mdp, Y, 1, Y, one), set_reward(mdp, Y, 1, S(0));
  Component<S> component;
  component.name = "step-indexed behaviour";
  component.json_path = "data.components[0]";
  component.weight = one;
  component.start[X] = half;
  component.start[Y] = half;
  MarkovBehaviour<S> policy;
  const int length = n > h ? n : h;  // one policy per step of the segment, no cycling
  policy.steps.resize(static_cast<std::size_t>(length));
  for (int k = 0; k < length; ++k) {
    auto& at = policy.steps[static_cast<std::size_t>(k)].at_state;
    at.resize(2);
    at[X] = k == 0 ? ActionDistribution<S>{{0, half}, {1, half}} : ActionDistribution<S>{{1, one}};
    at[Y] = k == 1 ? ActionDistribution<S>{{0, alpha}, {1, one - alpha}} : ActionDistribution<S>{{0, one}};
  }
  component.behaviour = std::move(policy);
  instance.data.components.push_back(std::move(component));
  instance.data_star = detail::comparetight_data_star<S>(2, X, Y);
  return instance;
}

}  // namespace olc::constructions
