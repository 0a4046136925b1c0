// thm:bcvbiastight (proof:bcvbiastight, fig:wcbcvbias): the 2h-state MDP
// X0, X1, X~1, ..., X_{h-1}, X~_{h-1}, Z with D collected by the optimal
// policy pi(X_i) = 1, pi(X~_i) = 0 from X0. eps_h = 2 delta (1 - delta).
//
// Erratum (reports/errata/thm_bcvbiastight.md): the delta-branch T(X~_{i+1} | X_i, a) is
// stated for i in {1, ..., h-2}; it must include i = 0 (X0 -> X~1 with
// probability delta, as the figure draws it), or T(.|X0, a) is not a
// distribution (and sending X0 -> X1 surely misses the bound).
#pragma once

#include <string>

#include "mdp/data.hpp"

namespace olc::constructions {

struct BcvbiasTightParameters {
  int h = 2;
  bool nominal_above_true = true;  // Vhat_ac - V_ac > 0 as written; false flips the rewards
};

// Requires h >= 2 (the theorem's h > 1) and delta in [0, 1].
template <class S>
Instance<S> thm_bcvbiastight(const BcvbiasTightParameters& p, const S& gamma, const S& delta) {
  const int h = p.h;
  std::vector<std::string> states{"X0"};
  for (int i = 1; i < h; ++i) {
    // append, not "X" + ...: GCC 12 at -O3 warns falsely (-Wstringop-overflow) there.
    states.push_back(std::string("X").append(std::to_string(i)));
    states.push_back(std::string("X~").append(std::to_string(i)));
  }
  states.push_back("Z");
  auto x = [](int i) { return i == 0 ? 0 : 2 * i - 1; };
  auto x_tilde = [](int i) { return 2 * i; };
  const int z = 2 * h - 1;
  Instance<S> instance;
  instance.h = h;
  instance.n = h;
  auto& mdp = instance.mdp = make_mdp<S>(states, {"0", "1"}, gamma);
  const S one(1), zero(0);
  const S hi = p.nominal_above_true ? one : zero, lo = one - hi;
  for (int a = 0; a < 2; ++a) {
    for (int i = 0; i + 1 < h; ++i) {
      std::vector<int> from{x(i)};
      if (i > 0) from.push_back(x_tilde(i));  // X~0 does not exist
      for (int f : from) {
        set_transition(mdp, f, a, x(i + 1), one - delta);
        set_transition(mdp, f, a, x_tilde(i + 1), delta);
      }
    }
    set_transition(mdp, z, a, z, one);
  }
  set_transition(mdp, x_tilde(h - 1), 1, z, one);
  set_transition(mdp, x(h - 1), 0, z, one);
  set_transition(mdp, x_tilde(h - 1), 0, x(0), one);
  set_transition(mdp, x(h - 1), 1, x(0), one);
  for (int i = 0; i < h; ++i) {
    set_reward(mdp, x(i), 1, hi);
    set_reward(mdp, x(i), 0, lo);
    if (i > 0) {
      set_reward(mdp, x_tilde(i), 0, hi);
      set_reward(mdp, x_tilde(i), 1, lo);
    }
  }
  // "Flip the reward value" flips Z too (0 -> 1): only then does the flipped
  // instance attain V_ac - Vhat_ac = gamma eps / ((1-gamma)(1-(1-eps)gamma^h)).
  set_reward(mdp, z, 0, lo);
  set_reward(mdp, z, 1, lo);
  Component<S> optimal;
  optimal.name = "optimal policy";
  optimal.json_path = "data.components[0]";
  optimal.weight = one;
  optimal.start[x(0)] = one;
  optimal.optimal = true;
  MarkovBehaviour<S> policy;
  policy.steps.resize(1);
  policy.steps[0].at_state.resize(states.size());
  for (int i = 0; i < h; ++i) {
    policy.steps[0].at_state[static_cast<std::size_t>(x(i))] = {{1, one}};
    if (i > 0) policy.steps[0].at_state[static_cast<std::size_t>(x_tilde(i))] = {{0, one}};
  }
  policy.steps[0].at_state[static_cast<std::size_t>(z)] = {{0, one}};
  optimal.behaviour = std::move(policy);
  instance.data.components.push_back(std::move(optimal));
  return instance;
}

}  // namespace olc::constructions
