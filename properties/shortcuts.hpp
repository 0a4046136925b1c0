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
Shortcuts<S> stochastic_shortcuts(const Mdp<S>& mdp, int h, const std::vector<S>& V, bool discounted = true) {
  const int n = mdp.num_states();
  std::vector<S> discount(static_cast<std::size_t>(h) + 1, S(1));
  for (int k = 1; k <= h; ++k)
    discount[static_cast<std::size_t>(k)] = discount[static_cast<std::size_t>(k) - 1] * mdp.gamma;
  // M[k][x] and the (action, next) attaining it.
  std::vector<std::vector<S>> M(static_cast<std::size_t>(h) + 1, std::vector<S>(static_cast<std::size_t>(n)));
  std::vector<std::vector<std::pair<int, int>>> arg(
      static_cast<std::size_t>(h), std::vector<std::pair<int, int>>(static_cast<std::size_t>(n), {-1, -1}));
  for (int x = 0; x < n; ++x)
    M[static_cast<std::size_t>(h)][static_cast<std::size_t>(x)] =
        (discounted ? discount[static_cast<std::size_t>(h)] : S(1)) * V[static_cast<std::size_t>(x)];
  for (int k = h - 1; k >= 0; --k)
    for (int x = 0; x < n; ++x) {
      bool first = true;
      S best(0);
      for (int a = 0; a < mdp.num_actions(); ++a) {
        if (!mdp.available(x, a)) continue;
        const S r = discount[static_cast<std::size_t>(k)] * mdp.reward(x, a);
        for (const auto& t : mdp.next(x, a)) {
          if (t.probability == S(0)) continue;
          S v = r + M[static_cast<std::size_t>(k) + 1][static_cast<std::size_t>(t.next)];
          if (first || v > best)
            best = v, first = false, arg[static_cast<std::size_t>(k)][static_cast<std::size_t>(x)] = {a, t.next};
        }
      }
      M[static_cast<std::size_t>(k)][static_cast<std::size_t>(x)] = best;
    }
  Shortcuts<S> out;
  out.discounted = discounted;
  int best_state = -1;
  for (int x = 0; x < n; ++x) {
    S adv = M[0][static_cast<std::size_t>(x)] - V[static_cast<std::size_t>(x)];
    out.per_state.push_back(adv);
    if (best_state < 0 || adv > out.theta) out.theta = adv, best_state = x;
  }
  if (best_state >= 0) {
    int x = best_state;
    out.witness.states.push_back(x);
    for (int k = 0; k < h; ++k) {
      auto [a, y] = arg[static_cast<std::size_t>(k)][static_cast<std::size_t>(x)];
      out.witness.actions.push_back(a);
      out.witness.states.push_back(y);
      x = y;
    }
  }
  return out;
}

}  // namespace olc
