// One index of a data distribution D: what every stage of the analysis reads
// of D at each start state s_t, computed once (in parallel over start states)
// and then only read. No stage outside the index recomputes a support, a
// marginal or a chunk count of D it was given an index for
// (docs/architecture.md, "The data's index").
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mdp/chunk_tree.hpp"
#include "mdp/distributions.hpp"
#include "mdp/limits.hpp"

namespace olc {

// What a segment of D collects while it runs, and where it ends:
// sum_k gamma^k E[r(s_{t+k}, a_{t+k})] and the law of s_{t+length}.
template <class S>
struct PartialReturn {
  S reward{0};
  SparseDistribution<S> end;
};

// One supported chunk of a start state: P_D(chunk | s_t) and, given the chunk,
// its partial return and P_D(s_{t+h} | s_t, chunk) (eq:acp's nominal option).
template <class S>
struct IndexedChunk {
  std::vector<int> actions;
  S probability;
  PartialReturn<S> given;
};

// The n-step segment with its first action (Qhat+_n, delta_n). `given` holds
// the joint with the event a_t = action, unnormalised (its reward and law sum
// to P_D(a_t = action | s_t) times the conditional ones): the two users
// divide by `probability` where their formulas do.
template <class S>
struct IndexedFirstAction {
  int action;
  S probability;  // P_D(a_t = action | s_t)
  PartialReturn<S> given;
};

// Everything indexed at one start state. A part that does not exist there
// (P°_D undefined, ...) keeps the reason in its *_undefined string.
template <class S>
struct IndexedStart {
  int state = -1;
  PartialReturn<S> data;  // h steps of P_D (Vhat_ac's option)
  // h steps of P°_D (V_ac's option) and the terms of def:olc: weak_terms[k - 1]
  // = D_TV(P°_D(s_{t+k}, a_{t+k}) || P_D(...)) for k < h, and the state term at k = h.
  PartialReturn<S> open_loop;
  std::vector<S> weak_terms;
  std::string open_loop_undefined;
  std::vector<IndexedFirstAction<S>> first_actions;  // n steps, by first action
  // eq:strongoc's chunk terms: the largest and where (empty chunk: every term is 0).
  S strong_eps{0};
  int strong_step = 0;
  std::vector<int> strong_chunk;
  std::string strong_undefined;
  std::vector<IndexedChunk<S>> chunks;  // supp(P_D(a_{t:t+h} | s_t)), in action order
};

// Which parts to build. The chunk parts need a chunk walk per start state.
struct IndexParts {
  bool closed = true;  // require the support closed (check_support_closed's InputError)
  bool data = true;    // IndexedStart::data
  bool first_actions = true;
  bool open_loop = true;  // open_loop and weak_terms
  bool strong = false;    // the strong terms
  bool chunks = false;    // the chunk list
};

template <class S>
struct DataIndex {
  int h = 0, n = 0;
  IndexParts parts;
  StateDistribution<S> start;          // P_D(s_t)
  std::vector<int> support;            // supp(P_D(s_t)), ascending
  std::vector<IndexedStart<S>> at;     // aligned with support
  std::uint64_t supported_chunks = 0;  // counted when a chunk part is built
  // The work measure W: prefix nodes of the open-loop walks, and the entries of
  // their data and blind distributions.
  std::uint64_t prefix_nodes = 0, entries = 0;
};

// sum_k gamma^k sum_{x,a} P(s_k = x, a_k = a) r(x, a), from segment marginals.
template <class S>
S expected_return(const Mdp<S>& mdp, const SegmentMarginals<S>& m, int length);

// Builds the parts asked for, in the order the checks stand: the support's
// closure (InputError), the chunk limit (ChunkLimitError), then the rest.
template <class S>
DataIndex<S> build_data_index(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, int n, IndexParts parts,
                              std::uint64_t max_chunks = Limits{}.max_chunks);

// Compiled once per scalar in mdp/data_index.cpp.
#define OLC_DATA_INDEX_INSTANTIATIONS(PREFIX, S)                                                                     \
  PREFIX template S expected_return<S>(const Mdp<S>& mdp, const SegmentMarginals<S>& m, int length);                 \
  PREFIX template struct DataIndex<S>;                                                                               \
  PREFIX template DataIndex<S> build_data_index<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, int n, \
                                                   IndexParts parts, std::uint64_t max_chunks);
OLC_FOR_EACH_SCALAR(OLC_DATA_INDEX_INSTANTIATIONS, extern)

}  // namespace olc
