// The bodies of properties/suboptimality.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/suboptimality.hpp"

namespace olc {

template <class S>
Suboptimality<S> data_suboptimality(const Mdp<S>& mdp, const DataDistribution<S>& data, int n, const std::vector<S>& V,
                                    const std::vector<S>& Q) {
  IndexParts parts;
  parts.closed = parts.data = parts.open_loop = false;
  return data_suboptimality(mdp, build_data_index(mdp, data, n, n, parts), V, Q);
}

template <class S>
Suboptimality<S> data_suboptimality(const Mdp<S>& mdp, const DataIndex<S>& index, const std::vector<S>& V,
                                    const std::vector<S>& Q) {
  Suboptimality<S> out;
  const S gn = power(mdp.gamma, index.n);
  bool first = true;
  for (const auto& at : index.at) {
    const int s = at.state;
    for (const auto& segment : at.first_actions) {
      const int a = segment.action;
      S value = segment.given.reward;
      for (const auto& [y, p] : segment.given.end) value += gn * p * V[static_cast<std::size_t>(y)];
      S loss = Q[mdp.index(s, a)] - value / segment.probability;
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
