// The bodies of mdp/data_index.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "mdp/data_index.hpp"

#include <algorithm>
#include <map>

#include "mdp/chunk_limit.hpp"
#include "mdp/parallel.hpp"
#include "mdp/run_control.hpp"
#include "mdp/text.hpp"

namespace olc {

template <class S>
S expected_return(const Mdp<S>& mdp, const SegmentMarginals<S>& m, int length) {
  S total(0), discount(1);
  for (int k = 0; k < length; ++k) {
    for (const auto& [xa, p] : m.state_action[static_cast<std::size_t>(k)])
      total += discount * p * mdp.reward(xa.first, xa.second);
    discount *= mdp.gamma;
  }
  return total;
}

namespace {

template <class S>
SparseDistribution<S> as_sparse(const StateDistribution<S>& d) {
  return {d.begin(), d.end()};
}

template <class S>
PartialReturn<S> partial_return(const Mdp<S>& mdp, const SegmentMarginals<S>& m, int length) {
  return {expected_return(mdp, m, length), as_sparse(m.state[static_cast<std::size_t>(length)])};
}

// The theory needs every s_{t+h} the data reaches to be a start state again,
// or terminal: names the states that are neither.
template <class S>
void require_closed(const Mdp<S>& mdp, const DataDistribution<S>& data, const DataIndex<S>& index) {
  std::map<int, int> outside;  // reached state -> a start state that reaches it
  for (const auto& at : index.at)
    for (const auto& [x, q] : at.data.end)
      if (q != S(0) && !index.start.count(x) && !mdp.is_terminal(x)) outside.emplace(x, at.state);
  if (outside.empty()) return;
  // A few examples, not all of them: the message stays one short line.
  std::string list;
  std::size_t shown = 0;
  for (const auto& [x, s] : outside) {
    if (shown++ == 5) {
      list += " and " + std::to_string(outside.size() - 5) + " more";
      break;
    }
    list += (list.empty() ? "" : ", ") + quoted_name(mdp.state_names[static_cast<std::size_t>(x)]) + " (reached from " +
            quoted_name(mdp.state_names[static_cast<std::size_t>(s)]) + ")";
  }
  throw InputError(data.json_path, "the data support is not closed: s_{t+h} = " + list +
                                       " is never a start state s_t of the data; the theory needs P_D(s_{t+h}) "
                                       "inside supp(P_D(s_t)). Add data starting there, or list the state in "
                                       "\"terminal\" if it ends episodes");
}

// P_D's h steps (the closure check reads them).
template <class S>
void index_data(const Mdp<S>& mdp, const DataDistribution<S>& data, const DataIndex<S>& index, IndexedStart<S>& at) {
  at.data = partial_return(mdp, data_marginals(mdp, data, at.state, index.h), index.h);
}

// The n-step segments by first action.
template <class S>
void index_first_actions(const Mdp<S>& mdp, const DataDistribution<S>& data, const DataIndex<S>& index,
                         IndexedStart<S>& at) {
  const auto first_step = data_marginals(mdp, data, at.state, 1);
  for (const auto& [xa, q] : first_step.state_action[0]) {
    if (q == S(0)) continue;
    const auto joint = data_marginals(mdp, data, at.state, index.n, xa.second);
    at.first_actions.push_back({xa.second, q, partial_return(mdp, joint, index.n)});
  }
}

// P°_D's h steps and the terms of def:olc.
template <class S>
void index_open_loop(const Mdp<S>& mdp, const DataDistribution<S>& data, const DataIndex<S>& index, IndexedStart<S>& at,
                     std::uint64_t supported_chunks) {
  const int h = index.h;
  const auto data_m = data_marginals(mdp, data, at.state, h);
  SegmentMarginals<S> open_m;
  try {
    open_m = open_loop_marginals(mdp, data, at.state, h, supported_chunks);
  } catch (const UndefinedQuantity& e) {
    at.open_loop_undefined = e.what();
    return;
  }
  at.open_loop = partial_return(mdp, open_m, h);
  for (int k = 1; k < h; ++k)
    at.weak_terms.push_back(total_variation(open_m.state_action[static_cast<std::size_t>(k)],
                                            data_m.state_action[static_cast<std::size_t>(k)]));
  at.weak_terms.push_back(
      total_variation(open_m.state[static_cast<std::size_t>(h)], data_m.state[static_cast<std::size_t>(h)]));
}

// One walk over the supported chunks: the chunk list and eq:strongoc's terms.
template <class S>
void index_chunks(const Mdp<S>& mdp, const DataDistribution<S>& data, const DataIndex<S>& index, IndexedStart<S>& at,
                  WalkSize& size) {
  const int h = index.h;
  bool strong = index.parts.strong;
  for_each_supported_chunk(
      mdp, data, at.state, h,
      [&](const ChunkLeaf<S>& leaf) {
        if (index.parts.chunks) {
          const S inverse = S(1) / leaf.probability;
          S reward(0), discount(1);
          for (int k = 0; k < h; ++k) {
            for (const auto& [x, q] : leaf.joint[static_cast<std::size_t>(k)])
              reward += discount * q * inverse * mdp.reward(x, leaf.actions[static_cast<std::size_t>(k)]);
            discount *= mdp.gamma;
          }
          at.chunks.push_back(
              {leaf.actions, leaf.probability, {reward, scaled(leaf.joint[static_cast<std::size_t>(h)], inverse)}});
        }
        if (!strong) return;
        try {
          require_blind(mdp, data, leaf, h);
        } catch (const UndefinedQuantity& e) {
          at.strong_undefined = e.what();
          strong = false;
          return;
        }
        for (int k = 1; k <= h; ++k) {
          S tv = total_variation(leaf.rollout[static_cast<std::size_t>(k)],
                                 scaled(leaf.joint[static_cast<std::size_t>(k)], S(1) / leaf.probability));
          if (tv > at.strong_eps) {
            at.strong_eps = tv;
            at.strong_step = k;
            at.strong_chunk = leaf.actions;
          }
        }
      },
      &size);
}

}  // namespace

template <class S>
DataIndex<S> build_data_index(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, int n, IndexParts parts,
                              std::uint64_t max_chunks) {
  DataIndex<S> index;
  index.h = h;
  index.n = n;
  index.parts = parts;
  if (parts.closed) index.parts.data = true;
  index.start = start_distribution(data);
  for (const auto& [s, p] : index.start) index.support.push_back(s);
  index.at.resize(index.support.size());
  for (std::size_t i = 0; i < index.support.size(); ++i) index.at[i].state = index.support[i];
  const bool walk = parts.strong || parts.chunks;
  const std::size_t starts = index.support.size();
  run_control().set_total(starts * (walk ? 3 : 2));  // progress: start states per pass
  // The data's own laws first: they hold the closure check and the input's
  // errors (a policy silent at a reached state); then the chunk counts and
  // their limit, before anything whose cost grows with the chunks.
  // Only P_D's end law is kept from the first pass: the marginals of every
  // start state at once would hold the whole depth-h reach in memory.
  if (index.parts.data)
    parallel_map<S>(starts, [&](std::size_t i) {
      index_data(mdp, data, index, index.at[i]);
      run_control().tick();
      return char(1);
    });
  if (parts.closed) require_closed(mdp, data, index);
  std::vector<std::uint64_t> counts;
  if (parts.open_loop || walk)
    counts =
        parallel_map<S>(starts, [&](std::size_t i) { return count_supported_chunks(mdp, data, index.support[i], h); });
  if (walk) index.supported_chunks = require_chunk_limit(mdp.state_names, index.support, counts, max_chunks);
  parallel_map<S>(starts, [&](std::size_t i) {
    if (parts.first_actions) index_first_actions(mdp, data, index, index.at[i]);
    if (parts.open_loop) index_open_loop(mdp, data, index, index.at[i], counts[i]);
    run_control().tick();
    return char(1);
  });
  if (!walk) return index;
  auto sizes = parallel_map<S>(starts, [&](std::size_t i) {
    WalkSize size;
    index_chunks(mdp, data, index, index.at[i], size);
    run_control().tick();
    return size;
  });
  for (const auto& size : sizes) index.prefix_nodes += size.nodes, index.entries += size.entries;
  return index;
}

OLC_FOR_EACH_SCALAR(OLC_DATA_INDEX_INSTANTIATIONS, )

}  // namespace olc
