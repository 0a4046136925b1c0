// The bodies of properties/determinism.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/determinism.hpp"

namespace olc {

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

OLC_FOR_EACH_SCALAR(OLC_DETERMINISM_INSTANTIATIONS, )

}  // namespace olc
