// The bodies of properties/open_loop_mix.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/open_loop_mix.hpp"

namespace olc {

template <class S>
OpenLoopMix<S> open_loop_mix(const Mdp<S>& mdp, const DataDistribution<S>& data, int h) {
  OpenLoopMix<S> out;
  out.star.json_path = out.open_loop.json_path = data.json_path;
  out.decomposable = true;
  S star_total(0), open_total(0);
  for (const auto& c : data.components) {
    if (c.weight == S(0)) continue;
    if (c.optimal == c.open_loop) {
      out.decomposable = false;
      if (out.not_decomposable.empty())
        out.not_decomposable = "component '" + c.name + "' is " +
                               (c.optimal ? "flagged both optimal and open_loop" : "neither optimal nor open_loop");
      continue;
    }
    if (c.optimal)
      out.star.components.push_back(c), star_total += c.weight;
    else
      out.open_loop.components.push_back(c), open_total += c.weight;
  }
  for (auto& c : out.star.components) c.weight /= star_total;
  for (auto& c : out.open_loop.components) c.weight /= open_total;
  if (!out.decomposable) return out;
  auto star_starts = start_distribution(out.star);
  auto open_starts = start_distribution(out.open_loop);
  bool first = true;
  for (int s : support_states(data)) {
    OpenLoopMixAtState<S> at;
    S all(0), star(0);
    for (const auto& c : data.components) {
      auto it = c.start.find(s);
      if (it == c.start.end()) continue;
      all += c.weight * it->second;
      if (c.optimal) star += c.weight * it->second;
    }
    at.beta = star / all;
    if (star_starts.count(s) && open_starts.count(s)) {
      std::set<std::vector<int>> in_star;
      for_each_supported_chunk(mdp, out.star, s, h, [&](const ChunkLeaf<S>& leaf) { in_star.insert(leaf.actions); });
      for_each_supported_chunk(mdp, out.open_loop, s, h, [&](const ChunkLeaf<S>& leaf) {
        if (in_star.count(leaf.actions)) at.alpha_hat += leaf.probability;
      });
      const S q = (S(1) - at.beta) * at.alpha_hat;
      if (q != S(0)) at.alpha = q / (at.beta + q);
    }
    if (first)
      out.beta = at.beta;
    else if (at.beta != out.beta)
      out.beta_constant = false;
    if (first || at.beta < out.beta_low) out.beta_low = at.beta, out.beta_low_state = s;
    if (first || at.beta > out.beta_high) out.beta_high = at.beta, out.beta_high_state = s;
    if (out.alpha_state < 0 || at.alpha > out.alpha) out.alpha = at.alpha, out.alpha_state = s;
    first = false;
    out.per_state.emplace(s, at);
  }
  if (out.alpha_state >= 0) out.beta = out.per_state.at(out.alpha_state).beta;
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_OPEN_LOOP_MIX_INSTANTIATIONS, )

}  // namespace olc
