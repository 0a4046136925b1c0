// The true value of a policy executed in the MDP. Where execution reaches a
// state the data never covers, the policy says nothing there: what it does
// there is a free choice, and so is the choice among tied argmax options. The
// value is the sound interval [lo, hi] over all those choices (exact where
// lo == hi), naming the uncovered states execution can reach. The free choice
// is of the policy's own class (docs/values.md): a single action for
// single-step policies (V-bullet, V+_n), a whole chunk executed blind for
// chunk policies (V_ac, V~_ac, V+_ac).
#pragma once

#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mdp/limits.hpp"
#include "mdp/mdp.hpp"
#include "solvers/chunk_choice.hpp"
#include "solvers/optimal.hpp"

namespace olc {

// How a chunk policy goes on at a state the data never starts from, where
// the paper is silent (docs/values.md): a whole chunk of the executed length
// played blind (the default), or a single action, then the policy again.
enum class Completion { chunk, action };
inline const char* completion_name(Completion c) { return c == Completion::chunk ? "chunk" : "action"; }
inline std::optional<Completion> parse_completion(const std::string& text) {
  if (text == "chunk") return Completion::chunk;
  if (text == "action") return Completion::action;
  return std::nullopt;
}
inline Completion other_completion(Completion c) {
  return c == Completion::chunk ? Completion::action : Completion::chunk;
}

template <class S>
struct ExecutedValue {
  std::vector<S> lo, hi;       // per state
  std::vector<int> uncovered;  // uncovered states reachable from the covered ones
  S error_bound{0};            // double: certified error of each end
  bool exact_at(int s) const { return lo[static_cast<std::size_t>(s)] == hi[static_cast<std::size_t>(s)]; }
};

namespace detail {

// Terminal states are covered by definition: absorbing with reward 0, one
// option whatever the policy (`discount` is that of the policy's steps).
template <class S>
std::vector<std::vector<Option<S>>> with_terminal_states(const Mdp<S>& mdp, std::vector<std::vector<Option<S>>> covered,
                                                         const S& discount);

// Floating ends that agree within their error are one exact-looking point;
// then the uncovered states reachable from covered ones at decision points:
// through the covered options, and from uncovered states through any
// `steps` actions (1 for single-step policies, h for chunk completions).
template <class S>
void finish_executed_value(const Mdp<S>& mdp, const std::vector<std::vector<Option<S>>>& covered, int steps,
                           ExecutedValue<S>& out);

// Compiled once per scalar in solvers/executed_value.cpp.
#define OLC_EXECUTED_VALUE_DETAIL_INSTANTIATIONS(PREFIX, S)                                                            \
  PREFIX template std::vector<std::vector<Option<S>>> with_terminal_states<S>(                                         \
      const Mdp<S>& mdp, std::vector<std::vector<Option<S>>> covered, const S& discount);                              \
  PREFIX template void finish_executed_value<S>(const Mdp<S>& mdp, const std::vector<std::vector<Option<S>>>& covered, \
                                                int steps, ExecutedValue<S>& out);
OLC_FOR_EACH_SCALAR(OLC_EXECUTED_VALUE_DETAIL_INSTANTIATIONS, extern)

}  // namespace detail

// A single-step policy executed closed loop: covered[s] lists the options the
// policy may take at s (one, or several on ties); an empty list marks s
// uncovered: any available action there.
template <class S>
ExecutedValue<S> executed_value(const Mdp<S>& mdp, const std::vector<std::vector<Option<S>>>& given);

// A chunk policy executed open-loop in chunks: covered[s] lists its chunk
// options at s (ties); at every uncovered state any chunk of A^h executed
// blind (solvers/chunk_choice.hpp), or with Completion::action any single
// action: [lo, hi] are the min and max over those completions. Throws
// UndefinedQuantity where an uncovered state has no blind-executable chunk,
// ChunkLimitError past `max_nodes` prefixes.
template <class S>
ExecutedValue<S> chunk_executed_value(const Mdp<S>& mdp, int h, const std::vector<std::vector<Option<S>>>& given,
                                      std::uint64_t max_nodes, const char* what,
                                      Completion completion = Completion::chunk);

// Whether two values of one policy differ at one of `states` (their ends,
// beyond twice their certified errors in the floating modes).
template <class S>
bool values_differ(const ExecutedValue<S>& a, const ExecutedValue<S>& b, const std::vector<int>& states) {
  const S tolerance = S(2) * (a.error_bound + b.error_bound);
  for (int s : states) {
    const auto i = static_cast<std::size_t>(s);
    if (abs_value(a.lo[i] - b.lo[i]) > tolerance || abs_value(a.hi[i] - b.hi[i]) > tolerance) return true;
  }
  return false;
}

// A closed-loop policy: at each covered state one of the listed actions
// (several on ties); elsewhere any action.
template <class S>
ExecutedValue<S> closed_loop_value(const Mdp<S>& mdp, const std::map<int, std::vector<int>>& actions);

// A chunk policy executed open-loop in chunks: at each covered state one of
// the listed chunks (several on ties); elsewhere any chunk (see
// chunk_executed_value). h = 0 takes the chunks' own length. Throws
// InputError for a listed chunk that cannot be executed blind.
template <class S>
ExecutedValue<S> chunk_policy_value(const Mdp<S>& mdp, const std::map<int, std::vector<std::vector<int>>>& chunks,
                                    int h = 0, std::uint64_t max_nodes = Limits{}.max_prefix_nodes(),
                                    Completion completion = Completion::chunk);

// Compiled once per scalar in solvers/executed_value.cpp.
#define OLC_EXECUTED_VALUE_INSTANTIATIONS(PREFIX, S)                                                                 \
  PREFIX template ExecutedValue<S> executed_value<S>(const Mdp<S>& mdp,                                              \
                                                     const std::vector<std::vector<Option<S>>>& given);              \
  PREFIX template ExecutedValue<S> chunk_executed_value<S>(                                                          \
      const Mdp<S>& mdp, int h, const std::vector<std::vector<Option<S>>>& given, std::uint64_t max_nodes,           \
      const char* what, Completion completion);                                                                      \
  PREFIX template ExecutedValue<S> closed_loop_value<S>(const Mdp<S>& mdp,                                           \
                                                        const std::map<int, std::vector<int>>& actions);             \
  PREFIX template ExecutedValue<S> chunk_policy_value<S>(const Mdp<S>& mdp,                                          \
                                                         const std::map<int, std::vector<std::vector<int>>>& chunks, \
                                                         int h, std::uint64_t max_nodes, Completion completion);
OLC_FOR_EACH_SCALAR(OLC_EXECUTED_VALUE_INSTANTIATIONS, extern)

}  // namespace olc
