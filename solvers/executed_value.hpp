// The true value of a policy executed in the MDP. Where execution reaches a
// state the data never covers, the policy says nothing there: the action is
// a free choice, and so is the choice among tied argmax options. The value is
// reported as the sound interval [lo, hi] over all those choices (exact where
// lo == hi), naming the uncovered states execution can reach.
#pragma once

#include <algorithm>
#include <deque>
#include <map>
#include <vector>

#include "mdp/mdp.hpp"
#include "solvers/optimal.hpp"

namespace olc {

template <class S>
struct ExecutedValue {
  std::vector<S> lo, hi;       // per state
  std::vector<int> uncovered;  // uncovered states reachable from the covered ones
  S error_bound{0};            // double: certified error of each end
  bool exact_at(int s) const { return lo[static_cast<std::size_t>(s)] == hi[static_cast<std::size_t>(s)]; }
};

// A chunk executed blind from `start`: reward sum_k gamma^k E[r(s_k, a_k)],
// discount gamma^len, law of s_{t+len}. nullopt if some reachable state lacks
// the action the chunk plays there.
template <class S>
std::optional<Option<S>> blind_rollout(const Mdp<S>& mdp, int start, const std::vector<int>& chunk) {
  std::map<int, S> d{{start, S(1)}};
  Option<S> o{S(0), S(1), {}};
  for (int a : chunk) {
    std::map<int, S> next;
    for (const auto& [x, p] : d) {
      if (!mdp.available(x, a)) return std::nullopt;
      o.reward += o.discount * p * mdp.reward(x, a);
      for (const auto& t : mdp.next(x, a)) {
        auto [it, inserted] = next.try_emplace(t.next, p * t.probability);
        if (!inserted) it->second += p * t.probability;
      }
    }
    o.discount *= mdp.gamma;
    d = std::move(next);
  }
  for (const auto& [x, p] : d) o.next.push_back({x, p});
  return o;
}

// covered[s] lists the options the policy may take at s (one, or several on
// ties); an empty list marks s uncovered: any available action there.
template <class S>
ExecutedValue<S> executed_value(const Mdp<S>& mdp, const std::vector<std::vector<Option<S>>>& covered) {
  auto model = primitive_model(mdp);
  std::vector<char> is_covered(static_cast<std::size_t>(mdp.num_states()), 0);
  for (int s = 0; s < mdp.num_states(); ++s)
    if (!covered[static_cast<std::size_t>(s)].empty()) {
      model.options[static_cast<std::size_t>(s)] = covered[static_cast<std::size_t>(s)];
      is_covered[static_cast<std::size_t>(s)] = 1;
    }
  ExecutedValue<S> out;
  auto lo = solve_semi_mdp(model, false);
  auto hi = solve_semi_mdp(model, true);
  out.lo = std::move(lo.value);
  out.hi = std::move(hi.value);
  out.error_bound = std::max(lo.error_bound, hi.error_bound);
  if constexpr (!is_exact<S>()) {
    // Floating ends that agree within their error are one exact-looking point.
    for (std::size_t s = 0; s < out.lo.size(); ++s)
      if (abs_value(out.hi[s] - out.lo[s]) <= S(2) * out.error_bound + improvement_tolerance<S>())
        out.hi[s] = out.lo[s];
  }
  // Uncovered states reachable from covered ones, through any option.
  std::vector<char> seen(is_covered);
  std::deque<int> queue;
  for (int s = 0; s < mdp.num_states(); ++s)
    if (is_covered[static_cast<std::size_t>(s)]) queue.push_back(s);
  while (!queue.empty()) {
    int s = queue.front();
    queue.pop_front();
    for (const auto& o : model.options[static_cast<std::size_t>(s)])
      for (const auto& [t, p] : o.next)
        if (p != S(0) && !seen[static_cast<std::size_t>(t)]) {
          seen[static_cast<std::size_t>(t)] = 1;
          queue.push_back(t);
          if (!is_covered[static_cast<std::size_t>(t)]) out.uncovered.push_back(t);
        }
  }
  std::sort(out.uncovered.begin(), out.uncovered.end());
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
// the listed chunks (several on ties). Throws InputError for a chunk that
// cannot be executed blind.
template <class S>
ExecutedValue<S> chunk_policy_value(const Mdp<S>& mdp, const std::map<int, std::vector<std::vector<int>>>& chunks) {
  std::vector<std::vector<Option<S>>> covered(static_cast<std::size_t>(mdp.num_states()));
  for (const auto& [s, list] : chunks)
    for (const auto& chunk : list) {
      auto o = blind_rollout(mdp, s, chunk);
      if (!o)
        throw InputError("data", "a chunk chosen at state '" + mdp.state_names[static_cast<std::size_t>(s)] +
                                     "' plays an action that is unavailable where blind execution reaches");
      covered[static_cast<std::size_t>(s)].push_back(std::move(*o));
    }
  return executed_value(mdp, covered);
}

}  // namespace olc
