// The values of the theory: the
// behaviour chunk value Vhat_ac and its policy's true value V_ac
// (thm:bcvbias), the chunked Bellman optimality fixed point Qhat+_ac / pi+_ac
// (eq:acp), the optimal open-loop chunk value V*_ac (corollary:vb), and the
// uncorrected n-step fixed point Qhat+_n / pi+_n (eq:nsp).
#pragma once

#include <map>
#include <vector>

#include "mdp/chunk_limit.hpp"
#include "mdp/chunk_tree.hpp"
#include "mdp/data_index.hpp"
#include "mdp/limits.hpp"
#include "mdp/parallel.hpp"
#include "solvers/executed_value.hpp"

namespace olc {

namespace detail {

template <class S>
std::vector<std::pair<int, S>> as_list(const StateDistribution<S>& d, const S& scale = S(1));
template <class S>
std::vector<std::pair<int, S>> as_list(const SparseDistribution<S>& d, const S& scale = S(1));

template <class S>
void require_inside(const Mdp<S>& mdp, const std::map<int, S>& starts, int from, const SparseDistribution<S>& reached,
                    int length, const char* what);

template <class S>
std::map<int, S> restrict_to(const std::vector<S>& value, const std::map<int, S>& keys);

// Compiled once per scalar in solvers/chunk_values.cpp.
#define OLC_CHUNK_VALUES_DETAIL_INSTANTIATIONS(PREFIX, S)                                                     \
  PREFIX template std::vector<std::pair<int, S>> as_list<S>(const StateDistribution<S>& d, const S& scale);   \
  PREFIX template std::vector<std::pair<int, S>> as_list<S>(const SparseDistribution<S>& d, const S& scale);  \
  PREFIX template void require_inside<S>(const Mdp<S>& mdp, const std::map<int, S>& starts, int from,         \
                                         const SparseDistribution<S>& reached, int length, const char* what); \
  PREFIX template std::map<int, S> restrict_to<S>(const std::vector<S>& value, const std::map<int, S>& keys);
OLC_FOR_EACH_SCALAR(OLC_CHUNK_VALUES_DETAIL_INSTANTIATIONS, extern)

}  // namespace detail

// thm:bcvbias: Vhat_ac(s) = E_{P_D(.|s)}[R_{t:t+h} + gamma^h Vhat_ac(s_{t+h})] on supp(P_D(s_t)).
// Each value below reads D's index (mdp/data_index.hpp) when given one built
// with the parts it needs; the forms taking D build that index first.
template <class S>
std::map<int, S> behaviour_chunk_value(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                       S* error_bound = nullptr);
template <class S>
std::map<int, S> behaviour_chunk_value(const Mdp<S>& mdp, const DataIndex<S>& index, S* error_bound = nullptr);

// thm:bcvbias: V_ac, the true value of s_t -> P_D(a_{t:t+h} | s_t) executed
// open-loop in chunks: one chunk step is P°_D.
template <class S>
ExecutedValue<S> cloned_chunk_policy_value(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                           std::uint64_t max_nodes = Limits{}.max_prefix_nodes(),
                                           const char* what = "V_ac", Completion completion = Completion::chunk);
template <class S>
ExecutedValue<S> cloned_chunk_policy_value(const Mdp<S>& mdp, const DataIndex<S>& index,
                                           std::uint64_t max_nodes = Limits{}.max_prefix_nodes(),
                                           const char* what = "V_ac", Completion completion = Completion::chunk);

template <class S>
struct ChunkEntry {
  std::vector<int> actions;
  S probability;      // P_D(chunk | s_t)
  S q;                // Qhat+_ac(s_t, chunk)
  Option<S> nominal;  // E_D[R | s_t, chunk], gamma^h, P_D(s_{t+h} | s_t, chunk)
};

template <class S>
struct ChunkedFixedPoint {
  // Per start state, every supported chunk with its Qhat+_ac (ChunkEntry::q).
  std::map<int, std::vector<ChunkEntry<S>>> chunks;
  std::map<int, std::vector<std::vector<int>>> best;  // pi+_ac: every tied argmax chunk
  std::map<int, S> V;                                 // Vhat+_ac
  S error_bound{0};
  // Every listed tie is certainly a tie: always in exact mode; in the floating
  // modes when the chunks tied within rounding have the same nominal option.
  // Else `best` may hold near-ties too (a superset of the exact ties).
  bool ties_certain = true;
};

// Qhat+_ac(s, .) by chunk, built on demand from the entries (a map per chunk
// for every state would cost more than the chunks' own actions).
template <class S>
std::map<std::vector<int>, S> qhat_by_chunk(const ChunkedFixedPoint<S>& fp, int s) {
  std::map<std::vector<int>, S> out;
  if (auto it = fp.chunks.find(s); it != fp.chunks.end())
    for (const auto& e : it->second) out.emplace(e.actions, e.q);
  return out;
}

// eq:acp: Qhat+_ac(s, c) = E_{P_D(.|s, c)}[R_{t:t+h} + gamma^h max_{c'} Qhat+_ac(s_{t+h}, c')]
// over c in supp(P_D(a_{t:t+h} | s_t)).
template <class S>
ChunkedFixedPoint<S> chunked_fixed_point(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                         std::uint64_t max_chunks = Limits{}.max_chunks);
// Reads and releases the index's chunk lists (built with parts.chunks).
template <class S>
ChunkedFixedPoint<S> chunked_fixed_point(const Mdp<S>& mdp, DataIndex<S>& index);

// pi-bullet (thm:suboptdqc): the first action of every tied pi+_ac chunk.
inline std::map<int, std::vector<int>> first_actions(const std::map<int, std::vector<std::vector<int>>>& chunks) {
  std::map<int, std::vector<int>> out;
  for (const auto& [s, list] : chunks) {
    auto& firsts = out[s];
    for (const auto& c : list)
      if (std::find(firsts.begin(), firsts.end(), c.front()) == firsts.end()) firsts.push_back(c.front());
  }
  return out;
}

template <class S>
struct OptimalChunkValues {
  std::vector<S> V;                    // V*_ac(s)
  std::vector<std::vector<int>> best;  // an optimal chunk per state
  std::uint64_t nodes = 0;             // prefix-tree nodes visited (pruning effect)
  // Floating modes: the evaluation's certified error plus what the improvement
  // tolerance can leave unimproved, tolerance / (1 - gamma^h).
  S error_bound{0};
};

// corollary:vb: V*_ac, the best stationary policy over all A^h chunks executed
// open-loop: the chunk-choice semi-MDP with every state free
// (solvers/chunk_choice.hpp).
template <class S>
OptimalChunkValues<S> optimal_chunk_value(const Mdp<S>& mdp, int h,
                                          std::uint64_t max_nodes = Limits{}.max_prefix_nodes());

template <class S>
struct NStepFixedPoint {
  std::map<std::pair<int, int>, S> Q;    // Qhat+_n on supp(P_D(s_t, a_t))
  std::map<int, std::vector<int>> best;  // pi+_n: every tied argmax action
  std::map<int, S> V;                    // Vhat+_n
  S error_bound{0};
  bool ties_certain = true;  // as ChunkedFixedPoint::ties_certain
};

// eq:nsp: Qhat+_n(s, a) = E_{P_D(.|s, a)}[R_{t:t+n} + gamma^n max_a' Qhat+_n(s_{t+n}, a')].
template <class S>
NStepFixedPoint<S> nstep_fixed_point(const Mdp<S>& mdp, const DataDistribution<S>& data, int n);
template <class S>
NStepFixedPoint<S> nstep_fixed_point(const Mdp<S>& mdp, const DataIndex<S>& index);

// Compiled once per scalar in solvers/chunk_values.cpp.
#define OLC_CHUNK_VALUES_INSTANTIATIONS(PREFIX, S)                                                                     \
  PREFIX template std::map<int, S> behaviour_chunk_value<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, \
                                                            S* error_bound);                                           \
  PREFIX template std::map<int, S> behaviour_chunk_value<S>(const Mdp<S>& mdp, const DataIndex<S>& index,              \
                                                            S* error_bound);                                           \
  PREFIX template ExecutedValue<S> cloned_chunk_policy_value<S>(                                                       \
      const Mdp<S>& mdp, const DataIndex<S>& index, std::uint64_t max_nodes, const char* what, Completion completion); \
  PREFIX template ChunkedFixedPoint<S> chunked_fixed_point<S>(const Mdp<S>& mdp, DataIndex<S>& index);                 \
  PREFIX template NStepFixedPoint<S> nstep_fixed_point<S>(const Mdp<S>& mdp, const DataIndex<S>& index);               \
  PREFIX template ExecutedValue<S> cloned_chunk_policy_value<S>(const Mdp<S>& mdp, const DataDistribution<S>& data,    \
                                                                int h, std::uint64_t max_nodes, const char* what,      \
                                                                Completion completion);                                \
  PREFIX template ChunkedFixedPoint<S> chunked_fixed_point<S>(const Mdp<S>& mdp, const DataDistribution<S>& data,      \
                                                              int h, std::uint64_t max_chunks);                        \
  PREFIX template OptimalChunkValues<S> optimal_chunk_value<S>(const Mdp<S>& mdp, int h, std::uint64_t max_nodes);     \
  PREFIX template NStepFixedPoint<S> nstep_fixed_point<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int n);
OLC_FOR_EACH_SCALAR(OLC_CHUNK_VALUES_INSTANTIATIONS, extern)

}  // namespace olc
