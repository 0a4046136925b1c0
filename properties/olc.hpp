// Weak and strong epsilon_h-open-loop consistency (def:olc) as the least
// epsilon for which the definition holds, per start state and overall.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mdp/chunk_limit.hpp"
#include "mdp/chunk_tree.hpp"
#include "mdp/data_index.hpp"
#include "mdp/limits.hpp"
#include "mdp/parallel.hpp"
#include "mdp/run_control.hpp"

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

struct OlcOptions {
  bool strong = true;
  std::uint64_t max_chunks = Limits{}.max_chunks;  // over all start states
};

template <class S>
OlcResult<S> open_loop_consistency(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                   const OlcOptions& options = {});
// From D's index (built with open_loop; strong when it holds the strong terms).
template <class S>
OlcResult<S> open_loop_consistency(const DataIndex<S>& index);

// Compiled once per scalar in properties/olc.cpp.
#define OLC_OLC_INSTANTIATIONS(PREFIX, S)                                                                          \
  PREFIX template OlcResult<S> open_loop_consistency<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, \
                                                        const OlcOptions& options);                                \
  PREFIX template OlcResult<S> open_loop_consistency<S>(const DataIndex<S>& index);
OLC_FOR_EACH_SCALAR(OLC_OLC_INSTANTIATIONS, extern)

}  // namespace olc
