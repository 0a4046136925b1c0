// epsilon-deterministic dynamics (appendix:edyn, "Near-deterministic
// Dynamics"): T(.|s,a) = (1-eps) delta_{f(s,a)} + eps T~(.|s,a) with T~ a
// distribution. T~ >= 0 forces T(f(s,a)|s,a) >= 1-eps, so the least eps is
// max_{s,a} (1 - max_{s'} T(s'|s,a)), attained with f(s,a) = an argmax.
// Unavailable actions have no T and impose nothing.
#pragma once

#include <vector>

#include "mdp/mdp.hpp"
#include "mdp/scalar.hpp"

namespace olc {

template <class S>
struct Determinism {
  S eps{0};                     // the least eps for which T is eps-deterministic
  int state = -1, action = -1;  // a pair attaining eps (-1 when eps = 0 and nothing is available)
  std::vector<int> f;           // f(s,a) at mdp.index(s,a): the most likely successor (-1: unavailable)
  // T~(.|s,a) = (T - (1-eps) delta_f) / eps, defined when eps > 0.
  std::vector<std::pair<int, S>> residual(const Mdp<S>& mdp, int s, int a) const {
    std::vector<std::pair<int, S>> out;
    for (const auto& t : mdp.next(s, a)) {
      S p = t.probability - (t.next == f[mdp.index(s, a)] ? S(1) - eps : S(0));
      if (p != S(0)) out.push_back({t.next, p / eps});
    }
    return out;
  }
};

template <class S>
Determinism<S> determinism(const Mdp<S>& mdp) {
  Determinism<S> out;
  out.f.assign(static_cast<std::size_t>(mdp.num_states() * mdp.num_actions()), -1);
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a) {
      if (!mdp.available(s, a)) continue;
      const auto& row = mdp.next(s, a);
      std::size_t best = 0;
      for (std::size_t i = 1; i < row.size(); ++i)
        if (row[i].probability > row[best].probability) best = i;
      out.f[mdp.index(s, a)] = row[best].next;
      S eps = S(1) - row[best].probability;
      if (out.state < 0 || eps > out.eps) out.eps = eps, out.state = s, out.action = a;
    }
  return out;
}

}  // namespace olc
