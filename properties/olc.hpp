// Weak and strong epsilon_h-open-loop consistency (def:olc) as the least
// epsilon for which the definition holds, per start state and overall.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mdp/chunk_tree.hpp"
#include "mdp/parallel.hpp"

namespace olc {

template <class S>
struct OlcAtState {
  S weak_eps{0};
  int weak_step = 0;  // h' attaining weak_eps (0: every term is 0)
  S strong_eps{0};    // max(weak_eps, the chunk terms of eq:strongoc)
  int strong_step = 0;
  std::vector<int> strong_chunk;  // empty when the weak term attains strong_eps
  bool strong_computed = false;
};

template <class S>
struct OlcResult {
  std::map<int, OlcAtState<S>> per_state;  // keyed by start state in supp(P_D(s_t))
  S weak_eps{0};
  int weak_state = -1;
  S strong_eps{0};
  int strong_state = -1;
  bool strong_computed = false;
};

// max over h' of the weak terms eq:weakoc (h' < h) and eq:weakoc2 (h' = h).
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

// The chunk terms of eq:strongoc at one start state: max over supported chunks
// and h' = 1..h of D_TV(T(s_{t+h'} | s_t, a_{t:t+h'}) || P_D(s_{t+h'} | s_t, a_{t:t+h})).
template <class S>
void strong_chunk_terms_at(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h, OlcAtState<S>& at) {
  at.strong_eps = at.weak_eps;
  at.strong_step = at.weak_step;
  for_each_supported_chunk(mdp, data, start, h, [&](const ChunkLeaf<S>& leaf) {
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

struct OlcOptions {
  bool strong = true;
  std::uint64_t max_chunks = 1000000;  // over all start states
};

// The largest --max-chunks the tools accept.
constexpr std::uint64_t max_chunks_flag = std::uint64_t{1} << 62;

// Total supported (s_t, chunk) pairs; throws ChunkLimitError past the limit.
template <class S>
std::uint64_t check_chunk_limit(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, std::uint64_t max_chunks) {
  std::uint64_t total = 0, largest = 0;
  int largest_state = -1;
  const std::uint64_t saturated = std::numeric_limits<std::uint64_t>::max();
  for (int s : support_states(data)) {
    std::uint64_t n = count_supported_chunks(mdp, data, s, h);
    total = n > saturated - total ? saturated : total + n;
    if (n > largest) largest = n, largest_state = s;
  }
  if (total > max_chunks) {
    auto count = [&](std::uint64_t n) { return n == saturated ? std::string("more than 1.8e19") : std::to_string(n); };
    throw ChunkLimitError("the data supports " + count(total) + " (s_t, chunk) pairs (the most, " + count(largest) +
                          ", at state '" + mdp.state_names[static_cast<std::size_t>(largest_state)] +
                          "'), more than the limit of " + std::to_string(max_chunks) +
                          (total > max_chunks_flag ? "; lower h (no --max-chunks reaches it)"
                                                   : "; raise it with --max-chunks " + count(total)));
  }
  return total;
}

template <class S>
OlcResult<S> open_loop_consistency(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                   const OlcOptions& options = {}) {
  OlcResult<S> result;
  if (options.strong) check_chunk_limit(mdp, data, h, options.max_chunks);
  const auto support = support_states(data);
  auto per_state = parallel_map<S>(support.size(), [&](std::size_t i) {
    OlcAtState<S> at;
    std::tie(at.weak_eps, at.weak_step) = weak_olc_at(mdp, data, support[i], h);
    if (options.strong) strong_chunk_terms_at(mdp, data, support[i], h, at);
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

}  // namespace olc
