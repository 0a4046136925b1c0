// Exact segment distributions of D: P_D(s_{t+k}, a_{t+k} | s_t) and the
// open-loop P°_D of the Open-loop Trajectory definition, computed by forward
// recursions (for Markov behaviour on the pair (data state, open-loop state))
// without enumerating action chunks.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mdp/data.hpp"
#include "mdp/sparse_distribution.hpp"

namespace olc {

template <class S>
using StateActionDistribution = std::map<std::pair<int, int>, S>;

// Marginals of a segment given its start: state_action[k] = P(s_{t+k}, a_{t+k})
// for k < length, state[k] = P(s_{t+k}) for k <= length.
template <class S>
struct SegmentMarginals {
  std::vector<StateActionDistribution<S>> state_action;
  std::vector<StateDistribution<S>> state;
};

template <class S>
void add_to(std::map<int, S>& d, int key, const S& p) {
  auto [it, inserted] = d.try_emplace(key, p);
  if (!inserted) it->second += p;
}
template <class S, class K>
void add_to(std::map<K, S>& d, const K& key, const S& p) {
  auto [it, inserted] = d.try_emplace(key, p);
  if (!inserted) it->second += p;
}

// D_TV(p || q) = 1/2 sum |p - q|, for two containers sorted by key
// (std::map or SparseDistribution).
template <class P, class Q>
auto total_variation(const P& p, const Q& q) {
  using S = std::decay_t<decltype(p.begin()->second)>;
  S sum(0);
  auto i = p.begin();
  auto j = q.begin();
  while (i != p.end() || j != q.end()) {
    if (j == q.end() || (i != p.end() && i->first < j->first)) {
      sum += abs_value(i->second);
      ++i;
    } else if (i == p.end() || j->first < i->first) {
      sum += abs_value(j->second);
      ++j;
    } else {
      sum += abs_value(i->second - j->second);
      ++i;
      ++j;
    }
  }
  return sum / S(2);
}

template <class S>
S total_mass(const std::map<int, S>& d);

template <class S>
StateDistribution<S> scaled(const StateDistribution<S>& d, const S& factor);
template <class S>
SparseDistribution<S> scaled(const SparseDistribution<S>& d, const S& factor) {
  SparseDistribution<S> out;
  out.reserve(d.size());
  for (const auto& [k, p] : d) out.emplace_back(k, p * factor);
  return out;
}

// P_D(s_t) = sum_i w_i mu_i(s_t) / sum_i w_i.
template <class S>
StateDistribution<S> start_distribution(const DataDistribution<S>& data);

template <class S>
std::vector<int> support_states(const DataDistribution<S>& data);

// lambda_i(s) = w_i mu_i(s) / sum_j w_j mu_j(s): the component mixture given s_t.
template <class S>
std::vector<std::pair<int, S>> mixture_given_start(const DataDistribution<S>& data, int start);

namespace detail {

template <class S>
std::string policy_path(const Component<S>& c, const MarkovBehaviour<S>& b, int k);

template <class S>
const ActionDistribution<S>& policy_at(const Mdp<S>& mdp, const Component<S>& c, const MarkovBehaviour<S>& b, int k,
                                       int state, int start);

// Executing a component's actions blind reaches a state where the action is
// unavailable. For P°_D this makes the open-loop distribution undefined (a
// quantity, not an input error); for an open-loop component's own data it
// makes the data impossible under T (an input error).
template <class S>
[[noreturn]] void throw_blind_unavailable(const Mdp<S>& mdp, const Component<S>& c, int start, int k, int state,
                                          int action, bool the_data_itself = false);

// One step of T from a state distribution under a fixed action.
template <class S>
StateDistribution<S> step_blind(const Mdp<S>& mdp, const StateDistribution<S>& d, int action, const Component<S>& c,
                                int start, int k, bool the_data_itself = false);
template <class S>
SparseDistribution<S> step_blind(const Mdp<S>& mdp, const SparseDistribution<S>& d, int action, const Component<S>& c,
                                 int start, int k, bool the_data_itself = false);

template <class S>
const std::vector<int>& segments_from(const EmpiricalBehaviour<S>& b, int start);

template <class S>
S segment_weight_from(const EmpiricalBehaviour<S>& b, int start);

// Open-loop chunks and explicit segments are stored with the length the data
// was read with (max(h, n)); a walk `length` steps deep over those from
// `start` reads that many actions of each. Throws InputError naming the
// component when one is shorter (an h or n above the one the data was read with).
template <class S>
void require_members_cover(const Mdp<S>& mdp, const Component<S>& c, int start, int length);

// Compiled once per scalar in mdp/distributions.cpp.
#define OLC_DISTRIBUTIONS_DETAIL_INSTANTIATIONS(PREFIX, S)                                                             \
  PREFIX template std::string policy_path<S>(const Component<S>& c, const MarkovBehaviour<S>& b, int k);               \
  PREFIX template const ActionDistribution<S>& policy_at<S>(const Mdp<S>& mdp, const Component<S>& c,                  \
                                                            const MarkovBehaviour<S>& b, int k, int state, int start); \
  PREFIX template void throw_blind_unavailable<S>(const Mdp<S>& mdp, const Component<S>& c, int start, int k,          \
                                                  int state, int action, bool the_data_itself);                        \
  PREFIX template StateDistribution<S> step_blind<S>(const Mdp<S>& mdp, const StateDistribution<S>& d, int action,     \
                                                     const Component<S>& c, int start, int k, bool the_data_itself);   \
  PREFIX template SparseDistribution<S> step_blind<S>(const Mdp<S>& mdp, const SparseDistribution<S>& d, int action,   \
                                                      const Component<S>& c, int start, int k, bool the_data_itself);  \
  PREFIX template const std::vector<int>& segments_from<S>(const EmpiricalBehaviour<S>& b, int start);                 \
  PREFIX template S segment_weight_from<S>(const EmpiricalBehaviour<S>& b, int start);                                 \
  PREFIX template void require_members_cover<S>(const Mdp<S>& mdp, const Component<S>& c, int start, int length);
OLC_FOR_EACH_SCALAR(OLC_DISTRIBUTIONS_DETAIL_INSTANTIATIONS, extern)

}  // namespace detail

// Marginals of one component's segment of `length` steps from `start`. With
// `first_action`, the joint with the event a_t = first_action (unnormalised).
template <class S>
SegmentMarginals<S> component_marginals(const Mdp<S>& mdp, const Component<S>& c, int start, int length,
                                        std::optional<int> first_action = std::nullopt);

// The open-loop marginals P°_i of one component from `start`: draw the chunk
// a_{t:t+h} from the component's own segment distribution and execute it
// blind. For Markov behaviour, a recursion on the pair (data state x,
// open-loop state y): the data path generates the actions, y follows them.
// supported_chunks = |supp(P_D(a_{t:t+h} | s_t))| (count_supported_chunks)
// chooses between two recursions that give the same P°.
template <class S>
SegmentMarginals<S> component_open_loop_marginals(const Mdp<S>& mdp, const Component<S>& c, int start, int h,
                                                  std::uint64_t supported_chunks);

template <class S>
void accumulate(SegmentMarginals<S>& into, const SegmentMarginals<S>& m, const S& weight);

// P_D(s_{t+k}, a_{t+k} | s_t = start) for k < length: the mixture given s_t.
template <class S>
SegmentMarginals<S> data_marginals(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int length,
                                   std::optional<int> first_action = std::nullopt);

// P°_D(s_{t+k}, a_{t+k} | s_t = start) for k < h and P°_D(s_{t+h} | s_t).
// The chunk law is the mixture given s_t, and blind execution is linear in
// the chunk law, so P°_D is the same mixture of the components' P°.
template <class S>
SegmentMarginals<S> open_loop_marginals(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h);
template <class S>
SegmentMarginals<S> open_loop_marginals(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h,
                                        std::uint64_t supported_chunks);

// Compiled once per scalar in mdp/distributions.cpp.
#define OLC_DISTRIBUTIONS_INSTANTIATIONS(PREFIX, S)                                                                    \
  PREFIX template S total_mass<S>(const std::map<int, S>& d);                                                          \
  PREFIX template StateDistribution<S> scaled<S>(const StateDistribution<S>& d, const S& factor);                      \
  PREFIX template StateDistribution<S> start_distribution<S>(const DataDistribution<S>& data);                         \
  PREFIX template std::vector<int> support_states<S>(const DataDistribution<S>& data);                                 \
  PREFIX template std::vector<std::pair<int, S>> mixture_given_start<S>(const DataDistribution<S>& data, int start);   \
  PREFIX template SegmentMarginals<S> component_marginals<S>(const Mdp<S>& mdp, const Component<S>& c, int start,      \
                                                             int length, std::optional<int> first_action);             \
  PREFIX template SegmentMarginals<S> component_open_loop_marginals<S>(const Mdp<S>& mdp, const Component<S>& c,       \
                                                                       int start, int h, std::uint64_t chunks);        \
  PREFIX template void accumulate<S>(SegmentMarginals<S> & into, const SegmentMarginals<S>& m, const S& weight);       \
  PREFIX template SegmentMarginals<S> data_marginals<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, \
                                                        int length, std::optional<int> first_action);                  \
  PREFIX template SegmentMarginals<S> open_loop_marginals<S>(const Mdp<S>& mdp, const DataDistribution<S>& data,       \
                                                             int start, int h);                                        \
  PREFIX template SegmentMarginals<S> open_loop_marginals<S>(const Mdp<S>& mdp, const DataDistribution<S>& data,       \
                                                             int start, int h, std::uint64_t chunks);
OLC_FOR_EACH_SCALAR(OLC_DISTRIBUTIONS_INSTANTIATIONS, extern)

}  // namespace olc
