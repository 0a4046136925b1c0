// corollary:vbtight (proof:vbtight, fig:vb-example): the (3h-1)-state MDP
// X0, X1, A1, B1, ..., X_{h-1}, A_{h-1}, B_{h-1}, Z. From every layer-i state
// (X_i, and A_i, B_i for i >= 1), i < h-1, both actions lead to A_{i+1},
// X_{i+1}, B_{i+1} with probabilities delta/2, 1-delta, delta/2 whatever the
// action, so an open-loop chunk cannot react to the layer it is in. Rewards:
// 1 at X_i, r(A_i, a) = a, r(B_i, a) = 1-a. Last layer: X_{h-1} -> X0,
// A_{h-1}: 1 -> X0, 0 -> Z; B_{h-1}: 0 -> X0, 1 -> Z; Z absorbing, reward 0.
// D* is collected from X0 by pi*(X_i) = uniform, pi*(A_i) = 1, pi*(B_i) = 0;
// the proof finds eps_h = delta/2, so delta = 2 eps_h keeps all rational.
//
// Erratum (reports/errata/corollary_vbtight.md): the proof lists
// pi*(a=0 | B_i) = 1/2; action 1 at B_i earns 0 (and at B_{h-1} leads to Z),
// so an optimal policy has pi*(a=0 | B_i) = 1, which is what its own
// P_{D*} table (no mass on (B_i, 1)) uses.
#pragma once

#include <string>

#include "mdp/data.hpp"

namespace olc::constructions {

// Requires h >= 2 and delta in [0, 1].
template <class S>
Instance<S> corollary_vbtight(int h, const S& gamma, const S& delta) {
  std::vector<std::string> states{"X0"};
  for (int i = 1; i < h; ++i) {
    // append, not "X" + ...: GCC 12 at -O3 warns falsely (-Wstringop-overflow) there.
    states.push_back(std::string("X").append(std::to_string(i)));
    states.push_back(std::string("A").append(std::to_string(i)));
    states.push_back(std::string("B").append(std::to_string(i)));
  }
  states.push_back("Z");
  auto x = [](int i) { return i == 0 ? 0 : 3 * i - 2; };
  auto a_state = [](int i) { return 3 * i - 1; };
  auto b_state = [](int i) { return 3 * i; };
  const int z = 3 * h - 2;
  Instance<S> instance;
  instance.h = h;
  instance.n = h;
  auto& mdp = instance.mdp = make_mdp<S>(states, {"0", "1"}, gamma);
  const S one(1), zero(0), half = S(1) / S(2);
  auto layer = [&](int i) {
    std::vector<int> out{x(i)};
    if (i > 0) out.push_back(a_state(i)), out.push_back(b_state(i));
    return out;
  };
  for (int i = 0; i < h; ++i)
    for (int s : layer(i))
      for (int a = 0; a < 2; ++a) {
        if (i + 1 < h) {
          set_transition(mdp, s, a, a_state(i + 1), delta / S(2));
          set_transition(mdp, s, a, x(i + 1), one - delta);
          set_transition(mdp, s, a, b_state(i + 1), delta / S(2));
        }
        S r = one;
        if (i > 0 && s == a_state(i)) r = a == 1 ? one : zero;
        if (i > 0 && s == b_state(i)) r = a == 0 ? one : zero;
        set_reward(mdp, s, a, r);
      }
  // Last layer (fig:vb-example, right column).
  set_transition(mdp, x(h - 1), 0, x(0), one);
  set_transition(mdp, x(h - 1), 1, x(0), one);
  set_transition(mdp, a_state(h - 1), 1, x(0), one);
  set_transition(mdp, a_state(h - 1), 0, z, one);
  set_transition(mdp, b_state(h - 1), 0, x(0), one);
  set_transition(mdp, b_state(h - 1), 1, z, one);
  for (int a = 0; a < 2; ++a) set_transition(mdp, z, a, z, one), set_reward(mdp, z, a, zero);

  Component<S> optimal;
  optimal.name = "optimal policy pi*";
  optimal.json_path = "data.components[0]";
  optimal.weight = one;
  optimal.start[x(0)] = one;
  optimal.optimal = true;  // D* is D: the corollary clones the optimal data
  MarkovBehaviour<S> policy;
  policy.steps.resize(1);
  auto& at = policy.steps[0].at_state;
  at.resize(states.size());
  for (int i = 0; i < h; ++i) {
    at[static_cast<std::size_t>(x(i))] = {{0, half}, {1, half}};
    if (i > 0) {
      at[static_cast<std::size_t>(a_state(i))] = {{1, one}};
      at[static_cast<std::size_t>(b_state(i))] = {{0, one}};
    }
  }
  at[static_cast<std::size_t>(z)] = {{0, one}};
  optimal.behaviour = std::move(policy);
  instance.data.components.push_back(std::move(optimal));
  return instance;
}

}  // namespace olc::constructions
