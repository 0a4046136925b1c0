// thm:lottery (proof:lottery, fig:lottery-example). Rewards sit on the
// arrows of the figure: A --0--> B (delta) or the unlucky branch (1-delta),
// A --1--> C; B --0, r=1--> D, B --1--> Z; C --0--> Z, C --1, r=c~--> E;
// D (r=1), Z (r=0), E (r=c~) absorbing under both actions. D is collected
// by pi_D(A) = 0 w.p. theta, 1 w.p. 1-theta, pi_D(B) = 0, pi_D(C) = 1 and 0
// at D, Z, E. The proof's parameters: theta = 2 eps_h, delta = 1/2 (its
// smaller root of eps_h = 2 (1-delta) delta theta), c~ = c + 1/2. D* is
// pi*(A) = 1, pi*(C) = 1, pi*(E) = 0 from A (supported chunk (1, 1, 0, ..)),
// and from E, where it arrives at s_{t+h} (so supp(P_D*(s_t)) is closed).
//
// Erratum (reports/errata/thm_lottery.md): in the figure the unlucky branch
// of A --0--> ends in C, from which a closed-loop policy still takes C --1-->
// E, so V*(A) = gamma (delta + (1-delta) c~)/(1-gamma) > V*_ac(A) and the
// first equality of the statement fails. `corrected` sends it to a new dead
// end C' (both actions -> Z, reward 0; D plays 1 there, so the chunk (0, 0)
// still reveals the lucky branch): then V*(A) = V*_ac(A) = gamma c~/(1-gamma).
#pragma once

#include <string>

#include "mdp/data.hpp"

namespace olc::constructions {

struct LotteryParameters {
  int h = 2;
  bool corrected = true;  // false: the MDP of fig:lottery-example as drawn
};

// Requires h >= 2, eps in (0, 1/2), c in [0, 1/2).
template <class S>
Instance<S> thm_lottery(const LotteryParameters& p, const S& gamma, const S& eps, const S& c) {
  const S one(1), zero(0), half = S(1) / S(2);
  const S theta = S(2) * eps, delta = half, c_tilde = c + half;
  std::vector<std::string> states{"A", "B", "C", "D", "E", "Z"};
  if (p.corrected) states.push_back("C'");
  enum { A, B, C, D, E, Z, Cp };
  const int unlucky = p.corrected ? int(Cp) : int(C);
  Instance<S> instance;
  instance.h = p.h;
  instance.n = p.h;
  auto& mdp = instance.mdp = make_mdp<S>(states, {"0", "1"}, gamma);
  set_transition(mdp, A, 0, B, delta);
  set_transition(mdp, A, 0, unlucky, one - delta);
  set_transition(mdp, A, 1, C, one);
  set_transition(mdp, B, 0, D, one);
  set_reward(mdp, B, 0, one);
  set_transition(mdp, B, 1, Z, one);
  set_transition(mdp, C, 0, Z, one);
  set_transition(mdp, C, 1, E, one);
  set_reward(mdp, C, 1, c_tilde);
  for (int a = 0; a < 2; ++a) {
    set_transition(mdp, D, a, D, one), set_reward(mdp, D, a, one);
    set_transition(mdp, Z, a, Z, one), set_reward(mdp, Z, a, zero);
    set_transition(mdp, E, a, E, one), set_reward(mdp, E, a, c_tilde);
    if (p.corrected) set_transition(mdp, Cp, a, Z, one);
  }

  auto policy_at = [&](MarkovBehaviour<S>& b, int s, ActionDistribution<S> d) {
    b.steps[0].at_state[static_cast<std::size_t>(s)] = std::move(d);
  };
  Component<S> behaviour;
  behaviour.name = "pi_D";
  behaviour.json_path = "data.components[0]";
  behaviour.weight = one;
  // D, E, Z are reached at s_{t+h}; starting there too closes supp(P_D(s_t)).
  for (int s : {int(A), int(D), int(E), int(Z)}) behaviour.start[s] = S(1) / S(4);
  MarkovBehaviour<S> pi_d;
  pi_d.steps.resize(1);
  pi_d.steps[0].at_state.resize(states.size());
  policy_at(pi_d, A, {{0, theta}, {1, one - theta}});
  policy_at(pi_d, B, {{0, one}});
  policy_at(pi_d, C, {{1, one}});
  for (int s : {int(D), int(E), int(Z)}) policy_at(pi_d, s, {{0, one}});
  if (p.corrected) policy_at(pi_d, Cp, {{1, one}});
  behaviour.behaviour = std::move(pi_d);
  instance.data.components.push_back(std::move(behaviour));

  DataDistribution<S> star;
  star.json_path = "data_star";
  Component<S> optimal;
  optimal.name = "pi*";
  optimal.json_path = "data_star.components[0]";
  optimal.weight = one;
  optimal.start[A] = half;
  optimal.start[E] = half;
  optimal.optimal = true;
  MarkovBehaviour<S> pi_star;
  pi_star.steps.resize(1);
  pi_star.steps[0].at_state.resize(states.size());
  policy_at(pi_star, A, {{1, one}});
  policy_at(pi_star, C, {{1, one}});
  policy_at(pi_star, E, {{0, one}});
  optimal.behaviour = std::move(pi_star);
  star.components.push_back(std::move(optimal));
  instance.data_star = std::move(star);
  return instance;
}

}  // namespace olc::constructions
