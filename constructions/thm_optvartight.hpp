// thm:optvartight (proof:optvartight): the castle (lemma:optvar-1,
// fig:optvartight-p1: states X, Y, actions 0, 1) and the flower
// (lemma:optvar-2, fig:optvartight-p2a: states C~, D~, X~, actions 2, 3),
// with D = alpha [(1 - varsigma) D* + varsigma D♢] + (1 - alpha) D△.
//
// The MDP (every castle action: X w.p. 1 - delta, Y w.p. delta; b = base reward, 1/2 in the paper):
//   X: 0 r=b | 1 r=b-c1 | 2 r=b-c2/2 -> C~ w.p. delta2, else castle | 3 r=0 -> castle
//   Y: 1 r=b | 0 r=b-c1 | 3 r=b-c2/2 -> C~ w.p. delta2, else castle | 2 r=0 -> castle
//   C~: 2 r=b+c3/2 -> C~ | exit r=b+c3/2 -> X~
//   D~: 2 r=b+c4/2 -> D~ | exit r=b+c4/2 -> X~
//   X~: 0 r=b -> X | 2 r=b -> D~ w.p. delta2, X w.p. 1 - delta2
//   any other action at C~, D~, X~: r=0 -> castle (as X --3-->)
// exit = action 3 (the figure has 0; see below).
// Data (step-indexed, cycle h):
//   D*  (optimal): X -> 0, Y -> 1, from X and Y;
//   D♢: step 0 as D*, steps 1..h-1 X -> 1, Y -> 0 (the worse castle actions), from X and Y;
//   D△: step 0 X -> 2, Y -> 3, X~/C~/D~ -> 2; steps 1..h-2 X -> 0, Y -> 1, C~/D~ -> 2;
//       step h-1 as 1..h-2 but C~/D~ -> exit; from X, Y, X~, C~, D~.
//
// Readings (reports/errata/thm_optvartight.md): the mixture weights sum to 1
// only as alpha [...] + (1 - alpha) D△; D♢ must play the optimal action at
// step 0 (else no chunk is shared with D* and the castle has no global
// variability); varsigma must be close to 1, not small; the lucky branch
// (C~, D~) shifts V*, V-bullet and the local variabilities by O(delta2),
// which c2, c3, c4 below absorb exactly; D△ also starts at C~ and D~, so
// that pi-bullet is defined wherever it goes (V-bullet exact); C~ and D~ exit
// with action 3, not 0: with 0 the lucky chunk executed blind earns the castle
// optimum b at its last step, and V* - V+_ac >= c/(1-gamma) fails for c near
// the top of its range (the crude bound of lemma:optvar-2 part 3 counts
// delta/2 per step); for h = 2 the chunk (2, 0) would also coincide with
// (2, 0) through X, giving D global variability theta_L.
#pragma once

#include <algorithm>
#include <optional>
#include <string>

#include "mdp/data.hpp"

namespace olc::constructions {

// The result's parameters: h > 1, gamma in (0, 1), theta_G, theta_L in
// (0, (gamma - gamma^h)/(4(1 - gamma))], c in [0, (gamma - gamma^h)/(4(1 - gamma^h))),
// sigma in (0, min(theta_G, theta_L)/(1 - gamma)).
template <class S>
struct OptvarTightParameters {
  int h = 2;
  S gamma, theta_local, theta_global, c, sigma;
  // The local variability of D△ at (X~, 2); the paper takes min(theta_L, theta_G).
  // Any value in (0, theta_L] meets the hypotheses; theta_L breaks thm:optvar
  // when theta_L > theta_G (reports/errata/thm_optvar.md).
  std::optional<S> theta_far;
};

template <class S>
struct OptvarTightInternals {
  int h = 2;
  S gamma;
  S delta, delta2, c1, c2, c3, c4, varsigma, alpha, base;
  int exit_action = 3;
  // D* starts at every state (X~, C~, D~ playing 2, optimal there): the
  // coverage the proof of thm:optvar needs (reports/errata/thm_optvar.md).
  bool star_everywhere = false;
};

// Closed forms for the internals (derivation in reports/errata/thm_optvartight.md),
// with A = b/(1-gamma), W = gamma - gamma^h, G = gamma^h, theta4 = theta_far:
//   c1 = (1-gamma) thG / W                 castle: global variability thG
//   c4 = 2(1-gamma) theta4 / (W + gamma G delta2), e = gamma delta2 c4 / (2(1-gamma)) = V*(X~) - A
//   c3 = 2(1-gamma)(thL - G e) / W         local variability thL at (X, 2)
//   Delta = thL + (thG + G theta4)/(1-G), Delta~ = sigma (1-gamma)
//   c2 = gamma delta2 c3/(1-gamma) + 2 (1 - gamma + gamma delta2)(Delta - Delta~)/(1-gamma)
//        so that V*(X) - V-bullet(X) = (Delta - Delta~)/(1-gamma)
//   varsigma halfway between (1-G)(A - Vhat+(X))/thG and 1 (pi+ prefers the flower chunk)
//   delta2 = min(delta~2 / h, Delta~/(2 gamma K)), delta~2 = (W - 4c(1-G))/(2 - 3G + gamma) (the paper's),
//        K = thL/W + Delta/(1-gamma) + G theta4/(W(1-G)) (keeps varsigma < 1)
//   b = 1/2 when the rewards then stay in [0, 1], else 1 - max(c3, c4)/2 (widens the range).
template <class S>
OptvarTightInternals<S> optvartight_internals(const OptvarTightParameters<S>& p) {
  const S one(1), two(2), half(1, 2);
  const S& g = p.gamma;
  const S G = power(g, p.h), W = g - G;
  const S theta4 = p.theta_far ? *p.theta_far : std::min(p.theta_local, p.theta_global);
  const S Delta = p.theta_local + (p.theta_global + G * theta4) / (one - G);
  const S Delta_t = p.sigma * (one - g);
  OptvarTightInternals<S> in;
  in.h = p.h;
  in.gamma = g;
  in.delta = half;
  const S delta2_tilde = (W - S(4) * p.c * (one - G)) / (two - S(3) * G + g);
  const S K = p.theta_local / W + Delta / (one - g) + G * theta4 / (W * (one - G));
  in.delta2 = std::min(delta2_tilde / S(p.h), Delta_t / (two * g * K));
  in.c1 = (one - g) * p.theta_global / W;
  in.c4 = two * (one - g) * theta4 / (W + g * G * in.delta2);
  const S e = g * in.delta2 * in.c4 / (two * (one - g));
  in.c3 = two * (one - g) * (p.theta_local - G * e) / W;
  in.c2 = g * in.delta2 * in.c3 / (one - g) + two * (one - g + g * in.delta2) * (Delta - Delta_t) / (one - g);
  // Vhat+(X) - A does not depend on b.
  const S over = -in.c2 / two + in.c3 * W / (two * (one - g)) + G * in.c4 * W / (two * (one - g) * (one - G));
  const S varsigma_min = (one - G) * (-over) / p.theta_global;
  in.varsigma = (one + std::max(varsigma_min, S(0))) / two;
  in.alpha = half;
  in.base = half;
  auto fits = [&](const S& b) {
    return b - in.c1 >= S(0) && b - in.c2 / two >= S(0) && b + in.c3 / two <= one && b + in.c4 / two <= one;
  };
  if (!fits(half)) {
    const S raised = one - std::max(in.c3, in.c4) / two;
    if (fits(raised)) in.base = raised;
  }
  in.exit_action = 3;
  return in;
}

// The same MDP with D* at every state (star_everywhere) and the local
// variability theta_L of D* at (X~, 2) (c4 = 2(1-gamma) thL / gamma); c2 as
// large as pi+_ac still prefers the lucky chunk at X. Then every hypothesis
// of thm:optvar holds, supp(P_D*(s_t)) is every state, and
//   V*(X) - V-bullet(X) -> thL (1 + gamma^h) + thG/(1-gamma^h), over (1 - gamma),
// which exceeds the stated bound when thL > thG/(1-gamma^h)
// (reports/errata/thm_optvar.md). delta2 and the slack Delta~ are inputs.
template <class S>
OptvarTightInternals<S> optvar_covered_counterexample(int h, const S& gamma, const S& theta_local,
                                                      const S& theta_global, const S& slack, const S& delta2) {
  const S one(1), two(2), half(1, 2);
  const S G = power(gamma, h), W = gamma - G;
  OptvarTightInternals<S> in;
  in.h = h;
  in.gamma = gamma;
  in.delta = half;
  in.delta2 = delta2;
  in.c1 = (one - gamma) * theta_global / W;
  in.c4 = two * (one - gamma) * theta_local / gamma;
  const S e = gamma * delta2 * in.c4 / (two * (one - gamma));
  in.c3 = two * (one - gamma) * (theta_local - G * e) / W;
  // Vhat+(X~) = A + thL (D*'s own lucky chunk (2, ..., 2) at X~); pi+_ac
  // prefers the flower at X while c2/2 < thL (1 + G) - G e + varsigma thG/(1-G).
  in.c2 = two * (theta_local * (one + G) - G * e + theta_global / (one - G) - slack);
  in.varsigma = one - slack * (one - G) / (two * theta_global);
  in.alpha = half;
  in.base = half;
  in.exit_action = 3;
  in.star_everywhere = true;
  return in;
}

// lemma:optvar-1's castle (fig:optvartight-p1) on states X = 0, Y = 1: every
// castle action goes to X w.p. 1 - delta and Y w.p. delta; pi*(X) = 0 and
// pi*(Y) = 1 earn b, the other action b - c1. Shared with
// thm_optvar_covered_loop.hpp.
template <class S>
void set_castle_transition(Mdp<S>& mdp, int s, int a, const S& mass, const S& delta) {
  set_transition(mdp, s, a, 0, mass * (S(1) - delta));
  set_transition(mdp, s, a, 1, mass * delta);
}

template <class S>
void add_optvar_castle(Mdp<S>& mdp, const S& delta, const S& b, const S& c1) {
  for (int s : {0, 1})
    for (int a : {0, 1}) set_castle_transition(mdp, s, a, S(1), delta);
  set_reward(mdp, 0, 0, b);
  set_reward(mdp, 0, 1, b - c1);
  set_reward(mdp, 1, 1, b);
  set_reward(mdp, 1, 0, b - c1);
}

// One deterministic step of a Markov behaviour: (state, action) pairs.
template <class S>
StepPolicy<S> deterministic_step(std::size_t num_states, const std::vector<std::pair<int, int>>& plays) {
  StepPolicy<S> p;
  p.at_state.resize(num_states);
  for (auto [s, a] : plays) p.at_state[static_cast<std::size_t>(s)] = {{a, S(1)}};
  return p;
}

// A component of `data` (its next one) starting uniformly at `starts`.
template <class S>
Component<S> uniform_start_component(std::string name, const S& weight, const std::vector<int>& starts,
                                     const DataDistribution<S>& data) {
  Component<S> c;
  c.name = std::move(name);
  c.json_path = "data.components[" + std::to_string(data.components.size()) + "]";
  c.weight = weight;
  for (int s : starts) c.start[s] = S(1) / S(static_cast<int>(starts.size()));
  return c;
}

template <class S>
Instance<S> thm_optvartight(const OptvarTightInternals<S>& in) {
  const int h = in.h;
  enum { X, Y, C, D, XT };
  const std::vector<std::string> states{"X", "Y", "C~", "D~", "X~"};
  Instance<S> instance;
  instance.h = h;
  instance.n = h;
  auto& mdp = instance.mdp = make_mdp<S>(states, {"0", "1", "2", "3"}, in.gamma);
  const S one(1), two(2), zero(0);
  const S& b = in.base;
  auto castle = [&](int s, int a, const S& mass) { set_castle_transition(mdp, s, a, mass, in.delta); };
  // Castle (fig:optvartight-p1): pi*(X) = 0, pi*(Y) = 1 earn b; the other action b - c1.
  add_optvar_castle(mdp, in.delta, b, in.c1);
  // Flower (fig:optvartight-p2a): X --2--> and Y --3--> the node r = (1-c2)/2,
  // which reaches C~ w.p. delta2; X --3--> and Y --2--> the node r = 0.
  for (auto [s, a] : {std::pair{X, 2}, std::pair{Y, 3}}) {
    set_transition(mdp, s, a, C, in.delta2);
    castle(s, a, one - in.delta2);
    set_reward(mdp, s, a, b - in.c2 / two);
  }
  for (auto [s, a] : {std::pair{X, 3}, std::pair{Y, 2}}) castle(s, a, one);
  set_transition(mdp, C, 2, C, one);
  set_transition(mdp, C, in.exit_action, XT, one);
  set_reward(mdp, C, 2, b + in.c3 / two);
  set_reward(mdp, C, in.exit_action, b + in.c3 / two);
  set_transition(mdp, D, 2, D, one);
  set_transition(mdp, D, in.exit_action, XT, one);
  set_reward(mdp, D, 2, b + in.c4 / two);
  set_reward(mdp, D, in.exit_action, b + in.c4 / two);
  set_transition(mdp, XT, 0, X, one);
  set_reward(mdp, XT, 0, b);
  set_transition(mdp, XT, 2, D, in.delta2);
  set_transition(mdp, XT, 2, X, one - in.delta2);
  set_reward(mdp, XT, 2, b);
  // Actions the figures leave undefined (at C~, D~, X~) behave like the r = 0
  // node: P°_D needs every supported chunk executable blind (the castle chunk
  // (2, 0, ...) from X may be in C~ at step 1), and they are never optimal.
  for (int s : {C, D, XT})
    for (int a = 0; a < 4; ++a)
      if (!mdp.available(s, a)) castle(s, a, one);

  auto step = [&](const std::vector<std::pair<int, int>>& plays) {
    return deterministic_step<S>(states.size(), plays);
  };
  auto component = [&](std::string name, const S& weight, const std::vector<int>& starts) {
    return uniform_start_component(std::move(name), weight, starts, instance.data);
  };
  Component<S> star = in.star_everywhere ? component("D* (optimal)", in.alpha * (one - in.varsigma), {X, Y, C, D, XT})
                                         : component("D* (optimal)", in.alpha * (one - in.varsigma), {X, Y});
  star.optimal = true;
  MarkovBehaviour<S> pi_star;
  pi_star.steps.push_back(in.star_everywhere ? step({{X, 0}, {Y, 1}, {C, 2}, {D, 2}, {XT, 2}})
                                             : step({{X, 0}, {Y, 1}}));
  star.behaviour = std::move(pi_star);
  instance.data.components.push_back(std::move(star));

  Component<S> diamond = component("D-diamond", in.alpha * in.varsigma, {X, Y});
  MarkovBehaviour<S> pi_diamond;
  pi_diamond.steps.push_back(step({{X, 0}, {Y, 1}}));
  for (int k = 1; k < h; ++k) pi_diamond.steps.push_back(step({{X, 1}, {Y, 0}}));
  diamond.behaviour = std::move(pi_diamond);
  instance.data.components.push_back(std::move(diamond));

  Component<S> triangle = component("D-triangle (cycling)", one - in.alpha, {X, Y, XT, C, D});
  MarkovBehaviour<S> pi_triangle;
  pi_triangle.steps.push_back(step({{X, 2}, {Y, 3}, {XT, 2}, {C, 2}, {D, 2}}));
  for (int k = 1; k + 1 < h; ++k) pi_triangle.steps.push_back(step({{X, 0}, {Y, 1}, {C, 2}, {D, 2}}));
  pi_triangle.steps.push_back(step({{X, 0}, {Y, 1}, {C, in.exit_action}, {D, in.exit_action}}));
  triangle.behaviour = std::move(pi_triangle);
  instance.data.components.push_back(std::move(triangle));
  return instance;
}

template <class S>
Instance<S> thm_optvartight(const OptvarTightParameters<S>& p) {
  return thm_optvartight(optvartight_internals(p));
}

}  // namespace olc::constructions
