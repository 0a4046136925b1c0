// thm:optvar as corrected (reports/errata/thm_optvar.md): an instance family
// that meets every hypothesis, the coverage included (D* starts at every
// state), and whose V*(X) - V-bullet(X) tends to the corrected bound
// (thL + thG)/((1-gamma)(1-gamma^h)) as delta2, D*'s share of the castle's
// chunks and the slack tend to 0.
//
// The castle of thm:optvartight (states X, Y) gives the underestimation
// V* - Vhat+_ac -> thG/(1-gamma^h) at X. The overestimation
// Vhat+_ac - V* -> thL/(1-gamma^h) comes from a lottery state L whose lucky
// branch is a corridor K_1 .. K_{h-1} of h - 1 states leading back to L:
// each lucky chunk from L ends at L again, so the overestimation compounds
// with gamma^h per chunk (a chain of overestimation stages closed into a loop).
// The lottery's price at L is fair (epsilon = delta2 thL): playing it or not
// is optimal at L, so D* (collected by an optimal policy, starting at every
// state, as the coverage needs) declines it; D's segments from K_1, which
// end just after L's action, then carry no variability, and the lottery's
// thL appears only in D△'s local variability, where condition 1 allows it.
// (The covered flower of thm_optvartight.hpp reaches only thL (1 + gamma^h):
// its lucky branch is optimal there, so D* plays it and its loop ends the
// chain after two stages.)
//
// The MDP, castle(m) = X w.p. (1 - delta) m, Y w.p. delta m, delta = 1/2, b = 1/2:
//   X: 0 r=b castle | 1 r=b-c1 castle | 2 r=b-c2/2 -> K_1 w.p. delta2, else castle
//   Y: 1 r=b castle | 0 r=b-c1 castle | 3 r=b-c2/2 -> K_1 w.p. delta2, else castle
//   K_j: 3 r=b+beta -> K_{j+1} (K_{h-1} -> L)
//   L: 0 r=b castle (safe) | 2 r=b-epsilon -> K_1 w.p. delta2, else castle (the lottery)
//   any other action: r=0 -> castle (never optimal; P°_D executes every chunk blind).
// Data, D = alpha [(1 - varsigma) D* + varsigma D♢] + (1 - alpha) D△, step-indexed with cycle h:
//   D* (optimal): X -> 0, Y -> 1, K_j -> 3, L -> 0; starts uniformly at every state;
//   D♢: step 0 as D*, steps 1..h-1 X -> 1, Y -> 0 (the castle's worse actions); from X, Y;
//   D△: step 0 X -> 2, Y -> 3, L -> 2; steps 1..h-1 X -> 0, Y -> 1, K_j -> 3; from X, Y, L.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "constructions/thm_optvartight.hpp"
#include "mdp/data.hpp"

namespace olc::constructions {

// h > 1, gamma in (0, 1), theta_local, theta_global > 0; delta2 in (0, 1);
// star_share in (0, 1), D*'s share of each castle chunk at X (the rest is
// D♢'s); slack > 0, how far c2/2 stays below the largest value at which
// pi+_ac still picks the lucky chunk at X.
template <class S>
struct OptvarCoveredLoopParameters {
  int h = 2;
  S gamma, theta_local, theta_global, delta2, star_share, slack;
};

template <class S>
struct OptvarCoveredLoopInternals {
  int h = 2;
  S gamma, delta, delta2, c1, c2, beta, epsilon, varsigma, alpha, base;
};

// With G = gamma^h, W = gamma - G, q = star_share:
//   beta = (1-gamma) thL / W      the corridor's bonus: local variability thL at (X, 2), (Y, 3), (L, 2)
//   c1 = (1-gamma) thG / W        the castle's global variability thG
//   epsilon = delta2 thL          the fair price of L's lottery (gamma delta2 (V*(K_1) - V*(X)))
//   varsigma = 2(1-q)/(q(h+2) + 2(1-q))  D* starts at h + 2 states, D♢ at 2, their chunk laws at X agree
//   c2/2 = (thL - G epsilon + (1-q) thG)/(1-G) - slack   (pi+_ac(X) the lucky chunk while slack > 0)
template <class S>
OptvarCoveredLoopInternals<S> optvar_covered_loop_internals(const OptvarCoveredLoopParameters<S>& p) {
  const S one(1), two(2), half(1, 2);
  const S& g = p.gamma;
  const S& q = p.star_share;
  const S G = power(g, p.h), W = g - G;
  OptvarCoveredLoopInternals<S> in;
  in.h = p.h;
  in.gamma = g;
  in.delta = half;
  in.delta2 = p.delta2;
  in.beta = (one - g) * p.theta_local / W;
  in.c1 = (one - g) * p.theta_global / W;
  in.epsilon = p.delta2 * p.theta_local;
  in.varsigma = two * (one - q) / (q * S(p.h + 2) + two * (one - q));
  in.alpha = half;
  in.base = half;
  in.c2 = two * ((p.theta_local - G * in.epsilon + (one - q) * p.theta_global) / (one - G) - p.slack);
  return in;
}

// The largest theta_L + theta_G for which every reward stays in [0, 1]
// (c2/2 <= (thL + thG)/(1-G) <= b and beta, c1 <= 1 - b, b = 1/2):
// min((1-G)/2, W/(2(1-gamma))).
template <class S>
S optvar_covered_loop_theta_top(const S& gamma, int h) {
  const S G = power(gamma, h);
  return std::min((S(1) - G) / S(2), (gamma - G) / (S(2) * (S(1) - gamma)));
}

// The family at closeness k >= 1: delta2 = (1-gamma)/(8k), q = 1/(8k),
// slack = (thL + thG)/(8k(1-G)); each costs at most about 1/(8k) of the
// corrected bound, so V*(X) - V-bullet(X) > (1 - 1/k) (the corrected bound).
template <class S>
OptvarCoveredLoopParameters<S> optvar_covered_loop_at_closeness(int h, const S& gamma, const S& theta_local,
                                                                const S& theta_global, int k) {
  OptvarCoveredLoopParameters<S> p;
  p.h = h;
  p.gamma = gamma;
  p.theta_local = theta_local;
  p.theta_global = theta_global;
  const S eighth_k(1, 8 * k);
  p.delta2 = (S(1) - gamma) * eighth_k;
  p.star_share = eighth_k;
  p.slack = (theta_local + theta_global) * eighth_k / (S(1) - power(gamma, h));
  return p;
}

// The family's V*(X) - V-bullet(X), derived in reports/errata/thm_optvar.md
// (the construction never uses it; the tests and the sweep compare the
// kernel's value with it): with G = gamma^h, epsilon = delta2 thL,
//   Delta = V*(X) - Q*(X, 2) = (thL + thG - q thG - epsilon - (1-G) slack)/(1-G),
//   V*(X) - V-bullet(X) = Delta (1 - G delta2) / (1 - G delta2 - gamma (1 - delta2)).
template <class S>
S optvar_covered_loop_gap(const OptvarCoveredLoopParameters<S>& p) {
  const S one(1);
  const S& g = p.gamma;
  const S G = power(g, p.h);
  const S epsilon = p.delta2 * p.theta_local;
  const S one_step =
      (p.theta_local + p.theta_global - p.star_share * p.theta_global - epsilon - (one - G) * p.slack) / (one - G);
  return one_step * (one - G * p.delta2) / (one - G * p.delta2 - g * (one - p.delta2));
}

template <class S>
Instance<S> thm_optvar_covered_loop(const OptvarCoveredLoopInternals<S>& in) {
  const int h = in.h;
  // X, Y, K_1 .. K_{h-1}, L.
  constexpr int X = 0, Y = 1;
  const int first_corridor = 2, L = h + 1;
  std::vector<std::string> states{"X", "Y"};
  for (int j = 1; j < h; ++j) states.push_back("K" + std::to_string(j));
  states.push_back("L");
  Instance<S> instance;
  instance.h = h;
  instance.n = h;
  auto& mdp = instance.mdp = make_mdp<S>(states, {"0", "1", "2", "3"}, in.gamma);
  const S one(1), two(2), zero(0);
  const S& b = in.base;
  auto castle = [&](int s, int a, const S& mass) { set_castle_transition(mdp, s, a, mass, in.delta); };
  add_optvar_castle(mdp, in.delta, b, in.c1);
  auto lottery = [&](int s, int a, const S& reward) {
    set_transition(mdp, s, a, first_corridor, in.delta2);
    castle(s, a, one - in.delta2);
    set_reward(mdp, s, a, reward);
  };
  lottery(X, 2, b - in.c2 / two);
  lottery(Y, 3, b - in.c2 / two);
  lottery(L, 2, b - in.epsilon);
  castle(L, 0, one);
  set_reward(mdp, L, 0, b);
  for (int j = first_corridor; j < L; ++j) {
    set_transition(mdp, j, 3, j + 1, one);
    set_reward(mdp, j, 3, b + in.beta);
  }
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < 4; ++a)
      if (!mdp.available(s, a)) {
        castle(s, a, one);
        set_reward(mdp, s, a, zero);
      }

  auto step = [&](const std::vector<std::pair<int, int>>& plays) {
    return deterministic_step<S>(states.size(), plays);
  };
  std::vector<std::pair<int, int>> corridor;
  for (int j = first_corridor; j < L; ++j) corridor.emplace_back(j, 3);
  auto with_corridor = [&](std::vector<std::pair<int, int>> plays) {
    plays.insert(plays.end(), corridor.begin(), corridor.end());
    return plays;
  };
  auto component = [&](std::string name, const S& weight, const std::vector<int>& starts) {
    return uniform_start_component(std::move(name), weight, starts, instance.data);
  };
  std::vector<int> every_state;
  for (int s = 0; s < mdp.num_states(); ++s) every_state.push_back(s);

  Component<S> star = component("D* (optimal)", in.alpha * (one - in.varsigma), every_state);
  star.optimal = true;
  MarkovBehaviour<S> pi_star;
  pi_star.steps.push_back(step(with_corridor({{X, 0}, {Y, 1}, {L, 0}})));
  star.behaviour = std::move(pi_star);
  instance.data.components.push_back(std::move(star));

  Component<S> diamond = component("D-diamond", in.alpha * in.varsigma, {X, Y});
  MarkovBehaviour<S> pi_diamond;
  pi_diamond.steps.push_back(step({{X, 0}, {Y, 1}}));
  for (int k = 1; k < h; ++k) pi_diamond.steps.push_back(step({{X, 1}, {Y, 0}}));
  diamond.behaviour = std::move(pi_diamond);
  instance.data.components.push_back(std::move(diamond));

  Component<S> triangle = component("D-triangle (lotteries)", one - in.alpha, {X, Y, L});
  MarkovBehaviour<S> pi_triangle;
  pi_triangle.steps.push_back(step({{X, 2}, {Y, 3}, {L, 2}}));
  for (int k = 1; k < h; ++k) pi_triangle.steps.push_back(step(with_corridor({{X, 0}, {Y, 1}})));
  triangle.behaviour = std::move(pi_triangle);
  instance.data.components.push_back(std::move(triangle));
  return instance;
}

template <class S>
Instance<S> thm_optvar_covered_loop(const OptvarCoveredLoopParameters<S>& p) {
  return thm_optvar_covered_loop(optvar_covered_loop_internals(p));
}

}  // namespace olc::constructions
