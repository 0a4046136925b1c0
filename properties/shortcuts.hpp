// Stochastic shortcuts (def:ss): M is free of theta_h-stochastic shortcuts if
//   R_{t:t+h} + gamma^h V*(s_{t+h}) - V*(s_t) <= theta_h
// for every T-possible path s_t, a_t, ..., s_{t+h} (prod_k T(s_{t+k+1} | s_{t+k}, a_{t+k}) > 0,
// every action available). The least such theta_h is the largest advantage
// of a path, with the path as witness.
//
// def:ss as printed has V*(s_{t+h}) without gamma^h; the proof of
// lemma:ss-bound uses the discounted form, and only that form can vanish
// ("as alpha, theta -> 0" in appendix:ssf): see reports/errata/def_ss.md.
// Both are computed; `discounted` selects which.
//
// Backward dynamic programme over (step, state) with the discount counted
// from s_t: M_h(x) = c V*(x) with c = gamma^h (or 1), M_k(x) = max over
// available a and T-possible y of gamma^k r(x, a) + M_{k+1}(y).
#pragma once

#include <vector>

#include "mdp/mdp.hpp"
#include "mdp/scalar.hpp"

namespace olc {

template <class S>
struct ShortcutPath {
  std::vector<int> states;   // h + 1
  std::vector<int> actions;  // h
};

template <class S>
struct Shortcuts {
  S theta{0};                // the least theta_h: max over paths of the advantage
  ShortcutPath<S> witness;   // a path attaining it
  std::vector<S> per_state;  // max over paths from s_t of R + c V*(s_{t+h}) - V*(s_t)
  bool discounted = true;
};

template <class S>
Shortcuts<S> stochastic_shortcuts(const Mdp<S>& mdp, int h, const std::vector<S>& V, bool discounted = true);

// Compiled once per scalar in properties/shortcuts.cpp.
#define OLC_SHORTCUTS_INSTANTIATIONS(PREFIX, S)                                                           \
  PREFIX template Shortcuts<S> stochastic_shortcuts<S>(const Mdp<S>& mdp, int h, const std::vector<S>& V, \
                                                       bool discounted);
OLC_FOR_EACH_SCALAR(OLC_SHORTCUTS_INSTANTIATIONS, extern)

}  // namespace olc
