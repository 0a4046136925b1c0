// The bodies of properties/suboptimality.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/suboptimality.hpp"

namespace olc {

template <class S>
Suboptimality<S> data_suboptimality(const Mdp<S>& mdp, const DataDistribution<S>& data, int n, const std::vector<S>& V,
                                    const std::vector<S>& Q) {
  Suboptimality<S> out;
  const S gn = power(mdp.gamma, n);
  bool first = true;
  for (int s : support_states(data)) {
    auto first_step = data_marginals(mdp, data, s, 1);
    for (const auto& [xa, q] : first_step.state_action[0]) {
      if (q == S(0)) continue;
      const int a = xa.second;
      auto joint = data_marginals(mdp, data, s, n, a);
      S value(0), discount(1);
      for (int k = 0; k < n; ++k) {
        for (const auto& [ya, p] : joint.state_action[static_cast<std::size_t>(k)])
          value += discount * p * mdp.reward(ya.first, ya.second);
        discount *= mdp.gamma;
      }
      for (const auto& [y, p] : joint.state[static_cast<std::size_t>(n)])
        value += gn * p * V[static_cast<std::size_t>(y)];
      S loss = Q[mdp.index(s, a)] - value / q;
      if (first || loss < out.delta) out.delta = loss, out.delta_at = {s, a};
      if (first || loss > out.delta_tilde) out.delta_tilde = loss, out.delta_tilde_at = {s, a};
      first = false;
      out.loss.emplace(std::pair{s, a}, loss);
    }
  }
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_SUBOPTIMALITY_INSTANTIATIONS, )

}  // namespace olc
