// Optimality variability (def:opt-var): for an event X, the spread
//   max_{supp(P(. | X))} [R_{t:t+h} + gamma^h V*(s_{t+h})] - min_{supp(P(. | X))} [...]
// over the SUPPORTED segments, not an expectation. thm:optvar uses it twice:
//   local  theta^L: per component D_i, X = (s_t, a_t), (s_t, a_t) in supp(P_{D_i}(s_t, a_t));
//   global theta^G: for the whole mixture D, X = (s_t, a_{t:t+h}), over supp(P_D(s_t, a_{t:t+h})).
// The least theta for which the definition holds is the largest spread; each
// comes with a witness (the event and the two segments attaining max and min).
//
// Segments are not listed one by one: a supported segment of a Markov
// component is a path whose every step has pi_k(a | x) > 0 and T(y | x, a) > 0,
// so the extremes over all of them are a forward dynamic programme over
// (step, state) that keeps, per reached state, the best and the worst partial
// return with the path attaining it (polynomial in S, A, h). Open-loop chunks
// are rolled out through every T-possible path; explicit segments are taken as
// they are. Global variability walks the supported chunks as a prefix tree
// (like mdp/chunk_tree.hpp) carrying the same per-component frontiers.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "mdp/chunk_tree.hpp"
#include "properties/olc.hpp"

namespace olc {

// One supported segment (s_t, a_t, ..., s_{t+h}) and its R_{t:t+h} + gamma^h V*(s_{t+h}).
template <class S>
struct SegmentPath {
  std::vector<int> states;   // h + 1
  std::vector<int> actions;  // h
  S value{0};
};

template <class S>
struct VariabilityWitness {
  int component = -1;          // local: the component D_i; global: -1 (the mixture)
  int start = -1;              // s_t
  std::vector<int> condition;  // local: {a_t}; global: the chunk a_{t:t+h}
  S spread{0};
  SegmentPath<S> max_path, min_path;
};

template <class S>
struct LocalVariability {
  S theta{0};                     // max over components and (s_t, a_t): the least theta^L
  VariabilityWitness<S> witness;  // attains theta (component -1 when no component has data)
  std::vector<S> per_component;   // the least theta^L of each component alone
  std::vector<VariabilityWitness<S>> per_component_witness;
};

template <class S>
struct GlobalVariability {
  S theta{0};  // the least theta^G
  VariabilityWitness<S> witness;
  std::uint64_t chunks = 0;  // supported (s_t, chunk) pairs visited
};

namespace detail {

// The best and worst segment, spelled out (a witness).
template <class S>
struct Extremes {
  SegmentPath<S> max, min;
};

// The paths of the dynamic programme as a tree of steps with parent
// pointers: extending a path by a step is O(1) (a copy of the path per step
// made the paths quadratic in h); a path is spelled out only for a witness.
struct PathStep {
  int parent;  // -1: the path's first state s_t
  int action;  // the action played at the parent's state (-1 at s_t)
  int state;
};
using PathSteps = std::vector<PathStep>;

// A path by its partial return and its last step.
template <class S>
struct PathEnd {
  S value;
  int step;
};

// The best and worst partial return of the paths reaching one state.
template <class S>
struct Ends {
  PathEnd<S> max, min;
};

template <class S>
using Frontier = std::map<int, Ends<S>>;

inline int add_step(PathSteps& steps, int parent, int action, int state) {
  steps.push_back({parent, action, state});
  return static_cast<int>(steps.size()) - 1;
}

// The best and worst extension reaching one next state, while a step runs.
template <class S>
struct StepBest {
  S hi, lo;
  int hi_parent, hi_action, lo_parent, lo_action;
};

// Per-thread scratch of step_frontier: a dense array over next states with a
// stamp per entry (the current step's entries) and the states touched.
template <class S>
struct StepScratch {
  std::vector<StepBest<S>> best;
  std::vector<std::uint32_t> stamp;
  std::uint32_t generation = 0;
  std::vector<int> touched;
  void begin(std::size_t n) {
    if (best.size() < n) best.resize(n), stamp.resize(n, 0);
    touched.clear();
    if (++generation == 0) std::fill(stamp.begin(), stamp.end(), 0), generation = 1;
  }
};

// At most one action: what a chunk's prefix allows at a state (no allocation).
struct ActionOrNone {
  int action = -1;
  const int* begin() const { return &action; }
  const int* end() const { return &action + (action >= 0 ? 1 : 0); }
};

// One step of the dynamic programme: from every frontier state, the actions
// `allowed(state)` says are supported (each with the paths it extends), then
// every T-possible next state. Steps are added for the extremes kept only.
template <class S, class Allowed>
Frontier<S> step_frontier(const Mdp<S>& mdp, PathSteps& steps, const Frontier<S>& frontier, const S& discount,
                          Allowed&& allowed) {
  thread_local StepScratch<S> scratch;
  scratch.begin(static_cast<std::size_t>(mdp.num_states()));
  for (const auto& [x, ends] : frontier)
    for (int a : allowed(x)) {
      const S r = discount * mdp.reward(x, a);
      for (const auto& t : mdp.next(x, a)) {
        if (t.probability == S(0)) continue;
        S hi = ends.max.value + r, lo = ends.min.value + r;
        const auto y = static_cast<std::size_t>(t.next);
        if (scratch.stamp[y] != scratch.generation) {  // the first offered wins ties
          scratch.stamp[y] = scratch.generation;
          scratch.touched.push_back(t.next);
          scratch.best[y] = StepBest<S>{std::move(hi), std::move(lo), ends.max.step, a, ends.min.step, a};
          continue;
        }
        auto& b = scratch.best[y];
        if (hi > b.hi) b.hi = std::move(hi), b.hi_parent = ends.max.step, b.hi_action = a;
        if (lo < b.lo) b.lo = std::move(lo), b.lo_parent = ends.min.step, b.lo_action = a;
      }
    }
  std::sort(scratch.touched.begin(), scratch.touched.end());
  Frontier<S> next;
  for (int y : scratch.touched) {
    auto& b = scratch.best[static_cast<std::size_t>(y)];
    const int hi_step = add_step(steps, b.hi_parent, b.hi_action, y);
    const int lo_step = b.lo_parent == b.hi_parent && b.lo_action == b.hi_action
                            ? hi_step
                            : add_step(steps, b.lo_parent, b.lo_action, y);
    next.emplace_hint(next.end(), y, Ends<S>{{std::move(b.hi), hi_step}, {std::move(b.lo), lo_step}});
  }
  return next;
}

template <class S>
Frontier<S> start_frontier(PathSteps& steps, int start);

// Adds gamma^h V*(s_{t+h}) and returns the overall (max, min) ends, or
// nullopt on an empty frontier.
template <class S>
std::optional<Ends<S>> close_frontier(const Frontier<S>& frontier, const S& gh, const std::vector<S>& V);

// Keeps in `into` the larger max and the smaller min of the two (Ends or
// Extremes: anything with max.value and min.value).
template <class MaxMin>
void merge_max_min(std::optional<MaxMin>& into, const std::optional<MaxMin>& e) {
  if (!e) return;
  if (!into) {
    into = e;
    return;
  }
  if (e->max.value > into->max.value) into->max = e->max;
  if (e->min.value < into->min.value) into->min = e->min;
}

// The path ending at `end`, states and actions from s_t on.
template <class S>
SegmentPath<S> spelled_out(const PathSteps& steps, const PathEnd<S>& end);

template <class S>
Extremes<S> spelled_out(const PathSteps& steps, const Ends<S>& ends);

template <class S>
std::vector<int> supported_actions(const ActionDistribution<S>& row);

// A chunk (or its first h actions) rolled out through every T-possible path.
template <class S>
Frontier<S> rollout_frontier(const Mdp<S>& mdp, PathSteps& steps, int start, const std::vector<int>& actions, int h);

// An explicit segment's first h steps added to `steps`, with R_{t:t+h} + gamma^h V*(s_{t+h}).
template <class S>
PathEnd<S> segment_end(const Mdp<S>& mdp, PathSteps& steps, const Segment<S>& seg, int h, const S& gh,
                       const std::vector<S>& V);

template <class S>
SegmentPath<S> segment_path(const Mdp<S>& mdp, const Segment<S>& seg, int h, const S& gh, const std::vector<S>& V);

// Local variability of one component at one start state: per supported first
// action a_t, the extremes over the component's supported segments.
template <class S>
std::map<int, Extremes<S>> local_extremes(const Mdp<S>& mdp, const Component<S>& c, int start, int h,
                                          const std::vector<S>& V);

// What one component knows at a node of the chunk prefix tree.
template <class S>
struct VariabilityFrontier {
  int component;
  Frontier<S> paths;         // Markov and open-loop: the paths consistent with the prefix
  std::vector<int> members;  // open-loop chunks / segments consistent with the prefix
};

template <class S>
struct GlobalWalker {
  const Mdp<S>& mdp;
  const DataDistribution<S>& data;
  const std::vector<S>& V;
  int start, h;
  S gh;
  GlobalVariability<S>& result;
  PathSteps steps;  // the paths of every frontier on the walk's stack

  std::vector<int> next_actions(const std::vector<VariabilityFrontier<S>>& frontier, int k) const {
    std::vector<char> seen(static_cast<std::size_t>(mdp.num_actions()), 0);
    for (const auto& f : frontier) {
      const auto& c = data.components[static_cast<std::size_t>(f.component)];
      if (const auto* b = std::get_if<MarkovBehaviour<S>>(&c.behaviour)) {
        for (const auto& [x, e] : f.paths)
          for (int a : supported_actions(policy_at(mdp, c, *b, k, x, start))) seen[static_cast<std::size_t>(a)] = 1;
      } else {
        for (int i : f.members) seen[static_cast<std::size_t>(member_action(c, start, i, k))] = 1;
      }
    }
    std::vector<int> out;
    for (int a = 0; a < mdp.num_actions(); ++a)
      if (seen[static_cast<std::size_t>(a)]) out.push_back(a);
    return out;
  }

  std::vector<VariabilityFrontier<S>> extend(const std::vector<VariabilityFrontier<S>>& frontier, int k, int action,
                                             const S& discount) {
    std::vector<VariabilityFrontier<S>> out;
    for (const auto& f : frontier) {
      const auto& c = data.components[static_cast<std::size_t>(f.component)];
      VariabilityFrontier<S> g{f.component, {}, {}};
      if (const auto* b = std::get_if<MarkovBehaviour<S>>(&c.behaviour)) {
        g.paths = step_frontier(mdp, steps, f.paths, discount, [&](int x) {
          for (const auto& [a, q] : policy_at(mdp, c, *b, k, x, start))
            if (a == action && q != S(0)) return ActionOrNone{a};
          return ActionOrNone{};
        });
        if (g.paths.empty()) continue;
      } else if (std::holds_alternative<OpenLoopBehaviour<S>>(c.behaviour)) {
        for (int i : f.members)
          if (member_action(c, start, i, k) == action) g.members.push_back(i);
        if (g.members.empty()) continue;
        // Blind execution: every T-possible path (P_{D°}(. | s_t, chunk) is the rollout).
        g.paths = step_frontier(mdp, steps, f.paths, discount, [&](int x) {
          return mdp.available(x, action) ? ActionOrNone{action} : ActionOrNone{};
        });
      } else {
        for (int i : f.members)
          if (member_action(c, start, i, k) == action) g.members.push_back(i);
        if (g.members.empty()) continue;
      }
      out.push_back(std::move(g));
    }
    return out;
  }

  std::vector<VariabilityFrontier<S>> root() {
    std::vector<VariabilityFrontier<S>> frontier;
    for (const auto& [i, lambda] : mixture_given_start(data, start)) {
      const auto& c = data.components[static_cast<std::size_t>(i)];
      require_members_cover(mdp, c, start, h);
      VariabilityFrontier<S> f{i, {}, {}};
      if (std::holds_alternative<MarkovBehaviour<S>>(c.behaviour)) {
        f.paths = start_frontier<S>(steps, start);
      } else if (const auto* o = std::get_if<OpenLoopBehaviour<S>>(&c.behaviour)) {
        f.paths = start_frontier<S>(steps, start);
        const auto& chunks = o->chunks_at[static_cast<std::size_t>(start)];
        for (std::size_t j = 0; j < chunks.size(); ++j)
          if (chunks[j].probability != S(0)) f.members.push_back(static_cast<int>(j));
      } else {
        const auto& e = std::get<EmpiricalBehaviour<S>>(c.behaviour);
        for (int j : segments_from(e, start))
          if (e.segments[static_cast<std::size_t>(j)].weight != S(0)) f.members.push_back(j);
      }
      frontier.push_back(std::move(f));
    }
    return frontier;
  }

  void leaf(const std::vector<VariabilityFrontier<S>>& frontier, const std::vector<int>& chunk) {
    std::optional<Ends<S>> all;
    for (const auto& f : frontier) {
      const auto& c = data.components[static_cast<std::size_t>(f.component)];
      if (const auto* e = std::get_if<EmpiricalBehaviour<S>>(&c.behaviour)) {
        for (int i : f.members) {
          const auto end = segment_end(mdp, steps, e->segments[static_cast<std::size_t>(i)], h, gh, V);
          merge_max_min(all, std::optional<Ends<S>>(Ends<S>{end, end}));
        }
      } else {
        merge_max_min(all, close_frontier(f.paths, gh, V));
      }
    }
    ++result.chunks;
    if (!all) return;
    const S spread = all->max.value - all->min.value;
    if (result.witness.start < 0 || spread > result.theta) {
      result.theta = spread;
      result.witness = {-1, start, chunk, spread, spelled_out(steps, all->max), spelled_out(steps, all->min)};
    }
  }

  // Depth first, children in action order, on an explicit stack of the
  // prefix's levels (h of them: never a recursion h deep).
  void walk(const std::vector<VariabilityFrontier<S>>& frontier, std::vector<int>& chunk, const S& discount) {
    struct Level {
      std::vector<VariabilityFrontier<S>> frontier;
      S discount;
      std::vector<int> actions;
      std::size_t next = 0;
      std::size_t steps_before = 0;  // `steps` holds the level's paths past this
    };
    std::vector<Level> levels;
    const auto depth = [&] { return static_cast<int>(chunk.size()); };
    levels.push_back(
        {frontier, discount, depth() < h ? next_actions(frontier, depth()) : std::vector<int>{}, 0, steps.size()});
    while (!levels.empty()) {
      auto& top = levels.back();
      const int k = depth();
      if (k == h) leaf(top.frontier, chunk);
      if (k == h || top.next == top.actions.size()) {
        steps.resize(top.steps_before);
        levels.pop_back();
        if (!levels.empty()) chunk.pop_back();
        continue;
      }
      const int a = top.actions[top.next++];
      const std::size_t steps_before = steps.size();
      auto child = extend(top.frontier, k, a, top.discount);
      if (child.empty()) {
        steps.resize(steps_before);
        continue;
      }
      const S next_discount = top.discount * mdp.gamma;
      auto actions = k + 1 < h ? next_actions(child, k + 1) : std::vector<int>{};
      chunk.push_back(a);
      levels.push_back(
          {std::move(child), next_discount, std::move(actions), 0, steps_before});  // `top` is invalid from here
    }
  }
};

// Compiled once per scalar in properties/variability.cpp.
#define OLC_VARIABILITY_DETAIL_INSTANTIATIONS(PREFIX, S)                                                            \
  PREFIX template Frontier<S> start_frontier<S>(PathSteps & steps, int start);                                      \
  PREFIX template std::optional<Ends<S>> close_frontier<S>(const Frontier<S>& frontier, const S& gh,                \
                                                           const std::vector<S>& V);                                \
  PREFIX template SegmentPath<S> spelled_out<S>(const PathSteps& steps, const PathEnd<S>& end);                     \
  PREFIX template Extremes<S> spelled_out<S>(const PathSteps& steps, const Ends<S>& ends);                          \
  PREFIX template PathEnd<S> segment_end<S>(const Mdp<S>& mdp, PathSteps& steps, const Segment<S>& seg, int h,      \
                                            const S& gh, const std::vector<S>& V);                                  \
  PREFIX template std::vector<int> supported_actions<S>(const ActionDistribution<S>& row);                          \
  PREFIX template Frontier<S> rollout_frontier<S>(const Mdp<S>& mdp, PathSteps& steps, int start,                   \
                                                  const std::vector<int>& actions, int h);                          \
  PREFIX template SegmentPath<S> segment_path<S>(const Mdp<S>& mdp, const Segment<S>& seg, int h, const S& gh,      \
                                                 const std::vector<S>& V);                                          \
  PREFIX template std::map<int, Extremes<S>> local_extremes<S>(const Mdp<S>& mdp, const Component<S>& c, int start, \
                                                               int h, const std::vector<S>& V);
OLC_FOR_EACH_SCALAR(OLC_VARIABILITY_DETAIL_INSTANTIATIONS, extern)

}  // namespace detail

// theta^L (condition 1 of thm:optvar) for every component of `data`.
// V: V* per state (optimal_values(mdp).V).
template <class S>
LocalVariability<S> local_variability(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                      const std::vector<S>& V);

// theta^G (condition 2 of thm:optvar): the mixture conditioned on (s_t, a_{t:t+h}).
// Enumerates the supported chunks; throws ChunkLimitError past max_chunks.
template <class S>
GlobalVariability<S> global_variability(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                        const std::vector<S>& V, std::uint64_t max_chunks = Limits{}.max_chunks);
// The same for the D an index was built of (with a chunk part: its support
// and chunk limit are already known).
template <class S>
GlobalVariability<S> global_variability(const Mdp<S>& mdp, const DataDistribution<S>& data, const DataIndex<S>& index,
                                        const std::vector<S>& V);

// Compiled once per scalar in properties/variability.cpp.
#define OLC_VARIABILITY_INSTANTIATIONS(PREFIX, S)                                                                     \
  PREFIX template LocalVariability<S> local_variability<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, \
                                                           const std::vector<S>& V);                                  \
  PREFIX template GlobalVariability<S> global_variability<S>(                                                         \
      const Mdp<S>& mdp, const DataDistribution<S>& data, int h, const std::vector<S>& V, std::uint64_t max_chunks);  \
  PREFIX template GlobalVariability<S> global_variability<S>(const Mdp<S>& mdp, const DataDistribution<S>& data,      \
                                                             const DataIndex<S>& index, const std::vector<S>& V);
OLC_FOR_EACH_SCALAR(OLC_VARIABILITY_INSTANTIATIONS, extern)

}  // namespace olc
