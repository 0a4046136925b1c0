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
#include <set>
#include <vector>

#include "mdp/mdp.hpp"
#include "solvers/chunk_choice.hpp"
#include "solvers/optimal.hpp"

namespace olc {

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
                                                         const S& discount) {
  for (int s = 0; s < mdp.num_states(); ++s)
    if (mdp.is_terminal(s) && covered[static_cast<std::size_t>(s)].empty())
      covered[static_cast<std::size_t>(s)].push_back({S(0), discount, {{s, S(1)}}});
  return covered;
}

// Floating ends that agree within their error are one exact-looking point;
// then the uncovered states reachable from covered ones at decision points:
// through the covered options, and from uncovered states through any
// `steps` actions (1 for single-step policies, h for chunk completions).
template <class S>
void finish_executed_value(const Mdp<S>& mdp, const std::vector<std::vector<Option<S>>>& covered, int steps,
                           ExecutedValue<S>& out) {
  if constexpr (!is_exact<S>()) {
    for (std::size_t s = 0; s < out.lo.size(); ++s)
      if (abs_value(out.hi[s] - out.lo[s]) <= S(2) * out.error_bound + improvement_tolerance<S>())
        out.hi[s] = out.lo[s];
  }
  const auto n = static_cast<std::size_t>(mdp.num_states());
  std::vector<char> is_covered(n, 0), seen(n, 0);
  std::deque<int> queue;
  for (std::size_t s = 0; s < n; ++s)
    if (!covered[s].empty()) is_covered[s] = seen[s] = 1, queue.push_back(static_cast<int>(s));
  auto visit = [&](int t) {
    if (seen[static_cast<std::size_t>(t)]) return;
    seen[static_cast<std::size_t>(t)] = 1;
    queue.push_back(t);
    if (!is_covered[static_cast<std::size_t>(t)]) out.uncovered.push_back(t);
  };
  while (!queue.empty()) {
    const int s = queue.front();
    queue.pop_front();
    if (is_covered[static_cast<std::size_t>(s)]) {
      for (const auto& o : covered[static_cast<std::size_t>(s)])
        for (const auto& [t, p] : o.next)
          if (p != S(0)) visit(t);
    } else {  // where any `steps` actions can lead: a superset of where a completion's steps end
      std::set<int> layer{s};
      for (int k = 0; k < steps; ++k) {
        std::set<int> next;
        for (int x : layer)
          for (int a = 0; a < mdp.num_actions(); ++a)
            if (mdp.available(x, a))
              for (const auto& t : mdp.next(x, a)) next.insert(t.next);
        layer = std::move(next);
      }
      for (int t : layer) visit(t);
    }
  }
  std::sort(out.uncovered.begin(), out.uncovered.end());
}

}  // namespace detail

// A single-step policy executed closed loop: covered[s] lists the options the
// policy may take at s (one, or several on ties); an empty list marks s
// uncovered: any available action there.
template <class S>
ExecutedValue<S> executed_value(const Mdp<S>& mdp, const std::vector<std::vector<Option<S>>>& given) {
  const auto covered = detail::with_terminal_states(mdp, given, mdp.gamma);
  auto model = primitive_model(mdp);
  for (int s = 0; s < mdp.num_states(); ++s)
    if (!covered[static_cast<std::size_t>(s)].empty())
      model.options[static_cast<std::size_t>(s)] = covered[static_cast<std::size_t>(s)];
  ExecutedValue<S> out;
  auto lo = solve_semi_mdp(model, false);
  auto hi = solve_semi_mdp(model, true);
  out.lo = std::move(lo.value);
  out.hi = std::move(hi.value);
  out.error_bound = std::max(lo.error_bound, hi.error_bound);
  detail::finish_executed_value(mdp, covered, 1, out);
  return out;
}

// A chunk policy executed open-loop in chunks: covered[s] lists its chunk
// options at s (ties); at every uncovered state any chunk of A^h executed
// blind (solvers/chunk_choice.hpp): [lo, hi] are the min and max over those
// completions. Throws UndefinedQuantity where an uncovered state has no
// blind-executable chunk, ChunkLimitError past `max_nodes` prefixes.
template <class S>
ExecutedValue<S> chunk_executed_value(const Mdp<S>& mdp, int h, const std::vector<std::vector<Option<S>>>& given,
                                      std::uint64_t max_nodes, const char* what) {
  const auto covered = detail::with_terminal_states(mdp, given, power(mdp.gamma, h));
  bool all_covered = true;
  for (const auto& options : covered) all_covered = all_covered && !options.empty();
  ExecutedValue<S> out;
  if (all_covered) {
    SemiMdp<S> model{covered};
    auto lo = solve_semi_mdp(model, false);
    auto hi = solve_semi_mdp(model, true);
    out.lo = std::move(lo.value), out.hi = std::move(hi.value);
    out.error_bound = std::max(lo.error_bound, hi.error_bound);
  } else {
    auto lo = solve_chunk_choice(mdp, h, covered, false, max_nodes, what);
    auto hi = solve_chunk_choice(mdp, h, covered, true, max_nodes, what);
    out.lo = std::move(lo.value), out.hi = std::move(hi.value);
    out.error_bound = std::max(lo.error_bound, hi.error_bound);
  }
  detail::finish_executed_value(mdp, covered, h, out);
  return out;
}

// A closed-loop policy: at each covered state one of the listed actions
// (several on ties); elsewhere any action.
template <class S>
ExecutedValue<S> closed_loop_value(const Mdp<S>& mdp, const std::map<int, std::vector<int>>& actions) {
  std::vector<std::vector<Option<S>>> covered(static_cast<std::size_t>(mdp.num_states()));
  for (const auto& [s, list] : actions)
    for (int a : list) {
      Option<S> o{mdp.reward(s, a), mdp.gamma, {}};
      for (const auto& t : mdp.next(s, a)) o.next.push_back({t.next, t.probability});
      covered[static_cast<std::size_t>(s)].push_back(std::move(o));
    }
  return executed_value(mdp, covered);
}

// A chunk policy executed open-loop in chunks: at each covered state one of
// the listed chunks (several on ties); elsewhere any chunk (see
// chunk_executed_value). h = 0 takes the chunks' own length. Throws
// InputError for a listed chunk that cannot be executed blind.
template <class S>
ExecutedValue<S> chunk_policy_value(const Mdp<S>& mdp, const std::map<int, std::vector<std::vector<int>>>& chunks,
                                    int h = 0, std::uint64_t max_nodes = 50000000) {
  std::vector<std::vector<Option<S>>> covered(static_cast<std::size_t>(mdp.num_states()));
  for (const auto& [s, list] : chunks)
    for (const auto& chunk : list) {
      if (h == 0) h = static_cast<int>(chunk.size());
      auto o = blind_rollout(mdp, s, chunk);
      if (!o)
        throw UndefinedQuantity("a chunk chosen at state '" + mdp.state_names[static_cast<std::size_t>(s)] +
                                "' plays an action that is unavailable where blind execution reaches");
      covered[static_cast<std::size_t>(s)].push_back(std::move(*o));
    }
  if (h == 0) throw std::logic_error("chunk_policy_value: no chunk and no chunk length");
  return chunk_executed_value(mdp, h, covered, max_nodes, "V+_ac");
}

}  // namespace olc
