// The bodies of properties/olc.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/olc.hpp"

namespace olc {

template <class S>
std::pair<S, int> weak_olc_at(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h) {
  auto data_m = data_marginals(mdp, data, start, h);
  auto open_m = open_loop_marginals(mdp, data, start, h);
  S best(0);
  int step = 0;
  for (int k = 1; k < h; ++k) {
    S tv = total_variation(open_m.state_action[static_cast<std::size_t>(k)],
                           data_m.state_action[static_cast<std::size_t>(k)]);
    if (tv > best) best = tv, step = k;
  }
  S tv = total_variation(open_m.state[static_cast<std::size_t>(h)], data_m.state[static_cast<std::size_t>(h)]);
  if (tv > best) best = tv, step = h;
  return {best, step};
}

template <class S>
void strong_chunk_terms_at(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h, OlcAtState<S>& at) {
  at.strong_eps = at.weak_eps;
  at.strong_step = at.weak_step;
  for_each_supported_chunk(mdp, data, start, h, [&](const ChunkLeaf<S>& leaf) {
    require_blind(mdp, data, leaf, h);
    for (int k = 1; k <= h; ++k) {
      S tv = total_variation(leaf.rollout[static_cast<std::size_t>(k)],
                             scaled(leaf.joint[static_cast<std::size_t>(k)], S(1) / leaf.probability));
      if (tv > at.strong_eps) {
        at.strong_eps = tv;
        at.strong_step = k;
        at.strong_chunk = leaf.actions;
      }
    }
  });
  at.strong_computed = true;
}

template <class S>
OlcResult<S> open_loop_consistency(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                   const OlcOptions& options) {
  OlcResult<S> result;
  if (options.strong) check_chunk_limit(mdp, data, h, options.max_chunks);
  const auto support = support_states(data);
  run_control().set_total(support.size());  // progress: P° per start state
  auto per_state = parallel_map<S>(support.size(), [&](std::size_t i) {
    OlcAtState<S> at;
    std::tie(at.weak_eps, at.weak_step) = weak_olc_at(mdp, data, support[i], h);
    if (options.strong) strong_chunk_terms_at(mdp, data, support[i], h, at);
    run_control().tick();
    return at;
  });
  for (std::size_t i = 0; i < support.size(); ++i) {
    const int s = support[i];
    auto& at = per_state[i];
    if (result.weak_state < 0 || at.weak_eps > result.weak_eps) result.weak_eps = at.weak_eps, result.weak_state = s;
    if (options.strong && (result.strong_state < 0 || at.strong_eps > result.strong_eps))
      result.strong_eps = at.strong_eps, result.strong_state = s;
    result.per_state.emplace(s, std::move(at));
  }
  result.strong_computed = options.strong;
  return result;
}

OLC_FOR_EACH_SCALAR(OLC_OLC_INSTANTIATIONS, )

}  // namespace olc
