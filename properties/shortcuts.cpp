// The bodies of properties/shortcuts.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/shortcuts.hpp"

namespace olc {

template <class S>
Shortcuts<S> stochastic_shortcuts(const Mdp<S>& mdp, int h, const std::vector<S>& V, bool discounted) {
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

OLC_FOR_EACH_SCALAR(OLC_SHORTCUTS_INSTANTIATIONS, )

}  // namespace olc
