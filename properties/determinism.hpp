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
Determinism<S> determinism(const Mdp<S>& mdp);

// Compiled once per scalar in properties/determinism.cpp.
#define OLC_DETERMINISM_INSTANTIATIONS(PREFIX, S) PREFIX template Determinism<S> determinism<S>(const Mdp<S>& mdp);
OLC_FOR_EACH_SCALAR(OLC_DETERMINISM_INSTANTIATIONS, extern)

}  // namespace olc
