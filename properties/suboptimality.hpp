// How sub-optimal the data is for n-step returns: for (s_t, a_t) in
// supp(P_D(s_t, a_t)), the loss
//   L_n(s_t, a_t) = Q*(s_t, a_t) - E_D[R_{t:t+n} + gamma^n V*(s_{t+n}) | s_t, a_t];
// D is delta_n-sub-optimal (def:suboptdata) for delta_n = min L_n and
// delta~_n-optimal (def:suboptdata-complete) for delta~_n = max L_n.
// E_D given (s_t, a_t) is the joint with a_t = a (data_marginals with
// first_action) divided by P_D(a_t = a | s_t).
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "mdp/distributions.hpp"

namespace olc {

template <class S>
struct Suboptimality {
  std::map<std::pair<int, int>, S> loss;  // L_n(s, a) on supp(P_D(s_t, a_t))
  S delta{0};                             // delta_n = min L_n (def:suboptdata)
  std::pair<int, int> delta_at{-1, -1};
  S delta_tilde{0};  // delta~_n = max L_n (def:suboptdata-complete)
  std::pair<int, int> delta_tilde_at{-1, -1};
};

// V, Q: V* per state and Q* at mdp.index(s, a) (optimal_values(mdp).V / .Q).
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

}  // namespace olc
