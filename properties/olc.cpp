// The bodies of properties/olc.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/olc.hpp"

namespace olc {

template <class S>
OlcResult<S> open_loop_consistency(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                   const OlcOptions& options) {
  IndexParts parts;
  parts.closed = parts.data = parts.first_actions = false;
  parts.strong = options.strong;
  return open_loop_consistency(build_data_index(mdp, data, h, h, parts, options.max_chunks));
}

template <class S>
OlcResult<S> open_loop_consistency(const DataIndex<S>& index) {
  const bool strong = index.parts.strong;
  // The first start state (in support order) where P°_D or a chunk's blind
  // execution is undefined makes eps_h undefined.
  for (const auto& at : index.at) {
    if (!at.open_loop_undefined.empty()) throw UndefinedQuantity(at.open_loop_undefined);
    if (strong && !at.strong_undefined.empty()) throw UndefinedQuantity(at.strong_undefined);
  }
  OlcResult<S> result;
  for (const auto& entry : index.at) {
    const int s = entry.state;
    OlcAtState<S> at;
    // max over h' of the weak terms eq:weakoc (h' < h) and eq:weakoc2 (h' = h).
    for (std::size_t k = 0; k < entry.weak_terms.size(); ++k)
      if (entry.weak_terms[k] > at.weak_eps) at.weak_eps = entry.weak_terms[k], at.weak_step = static_cast<int>(k) + 1;
    at.strong_eps = at.weak_eps;
    at.strong_step = at.weak_step;
    // eq:strongoc: the chunk terms where they exceed the weak ones.
    if (strong && entry.strong_eps > at.strong_eps) {
      at.strong_eps = entry.strong_eps;
      at.strong_step = entry.strong_step;
      at.strong_chunk = entry.strong_chunk;
    }
    at.strong_computed = strong;
    if (result.weak_state < 0 || at.weak_eps > result.weak_eps) result.weak_eps = at.weak_eps, result.weak_state = s;
    if (strong && (result.strong_state < 0 || at.strong_eps > result.strong_eps))
      result.strong_eps = at.strong_eps, result.strong_state = s;
    result.per_state.emplace(s, std::move(at));
  }
  result.strong_computed = strong;
  return result;
}

OLC_FOR_EACH_SCALAR(OLC_OLC_INSTANTIATIONS, )

}  // namespace olc
