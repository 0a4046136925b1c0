// The supported action chunks of a start state, enumerated as a prefix tree:
// each prefix's forward quantities are computed once and shared by all the
// chunks that extend it. The walks keep an explicit stack of the prefix's
// levels (never a recursion h deep), and each level stores only its own
// forward distribution, so memory is linear in h.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mdp/distributions.hpp"
#include "mdp/run_control.hpp"

namespace olc {

template <class S>
struct ChunkLeaf {
  int start;
  std::vector<int> actions;  // a_{t:t+h}
  S probability;             // P_D(a_{t:t+h} | s_t)
  // joint[k](x) = P_D(s_{t+k} = x, a_{t:t+h} | s_t) for k = 0..h: conditioned
  // on the whole chunk (def:olc, eq:strongoc) once divided by `probability`.
  std::vector<SparseDistribution<S>> joint;
  // rollout[k] = T(s_{t+k} | s_t, a_{t:t+k}): the chunk executed blind, up to
  // the first step whose action is unavailable where it is played (h + 1
  // entries when the chunk executes blind; see require_blind).
  std::vector<SparseDistribution<S>> rollout;
};

// What a walk visited: prefix nodes below the root, and the entries of their
// data distributions (or explicit members) and blind distributions.
struct WalkSize {
  std::uint64_t nodes = 0, entries = 0;
};

// A limit on supported chunks (or chunk-search prefixes) was reached. The
// message says what was counted; how to raise the limit depends on the tool
// (chunk_limit_advice in mdp/chunk_limit.hpp), so it is not part of it.
struct ChunkLimitError : std::runtime_error {
  // The least limit that admits the instance when it was counted; above
  // max_chunks_flag when none the tools accept does; nullopt when unknown.
  std::optional<std::uint64_t> needed;
  explicit ChunkLimitError(const std::string& message, std::optional<std::uint64_t> needed_limit = std::nullopt)
      : std::runtime_error(shortened(message, 2000)), needed(needed_limit) {}
};

namespace detail {

// The k-th action of explicit member i (an open-loop chunk of `start`, or a
// segment) of a non-Markov component.
template <class S>
int member_action(const Component<S>& c, int start, int i, int k) {
  if (const auto* o = std::get_if<OpenLoopBehaviour<S>>(&c.behaviour))
    return o->chunks_at[static_cast<std::size_t>(start)][static_cast<std::size_t>(i)]
        .actions[static_cast<std::size_t>(k)];
  return std::get<EmpiricalBehaviour<S>>(c.behaviour)
      .segments[static_cast<std::size_t>(i)]
      .actions[static_cast<std::size_t>(k)];
}

// What one component knows at a node of the prefix tree (at depth k).
template <class S>
struct ComponentFrontier {
  int component;
  S lambda;
  SparseDistribution<S> forward;  // Markov: alpha_k(x) = P(s_k = x, a_{0:k}); empty otherwise
  std::vector<int> members;       // open-loop chunks / segments consistent with the prefix
  int parent = -1;                // its index in the frontier one level up (alpha_{k-1} is there)
};

// One node of the prefix tree on the walk's explicit stack: the frontier at
// depth k, the actions still to try below it.
template <class S>
struct ChunkLevel {
  std::vector<ComponentFrontier<S>> frontier;
  std::vector<int> actions;
  std::size_t next = 0;
};

template <class S>
struct ChunkWalker {
  const Mdp<S>& mdp;
  const DataDistribution<S>& data;
  int start, h;
  // Names a failed blind execution (P°_D, computed first, already checks it).
  Component<S> blind_chunk{"supported chunk", data.json_path, S(1), {}, false, false, {}};

  // Actions with positive probability after the prefix, in every component.
  std::vector<int> next_actions(const std::vector<ComponentFrontier<S>>& frontier, int k) const {
    std::vector<char> seen(static_cast<std::size_t>(mdp.num_actions()), 0);
    for (const auto& f : frontier) {
      const auto& c = data.components[static_cast<std::size_t>(f.component)];
      if (const auto* b = std::get_if<MarkovBehaviour<S>>(&c.behaviour)) {
        for (const auto& [x, p] : f.forward)
          for (const auto& [a, q] : policy_at(mdp, c, *b, k, x, start))
            if (q != S(0)) seen[static_cast<std::size_t>(a)] = 1;
      } else {
        for (int i : f.members) seen[static_cast<std::size_t>(member_action(c, start, i, k))] = 1;
      }
    }
    std::vector<int> out;
    for (int a = 0; a < mdp.num_actions(); ++a)
      if (seen[static_cast<std::size_t>(a)]) out.push_back(a);
    return out;
  }

  // The frontier after taking `action` at step k; components that cannot
  // produce it drop out.
  std::vector<ComponentFrontier<S>> extend(const std::vector<ComponentFrontier<S>>& frontier, int k, int action) const {
    std::vector<ComponentFrontier<S>> out;
    for (std::size_t index = 0; index < frontier.size(); ++index) {
      const auto& f = frontier[index];
      const auto& c = data.components[static_cast<std::size_t>(f.component)];
      ComponentFrontier<S> g{f.component, f.lambda, {}, {}, static_cast<int>(index)};
      if (const auto* b = std::get_if<MarkovBehaviour<S>>(&c.behaviour)) {
        auto& next = scratch_accumulator<S>(kForwardSlot, static_cast<std::size_t>(mdp.num_states()));
        for (const auto& [x, p] : f.forward)
          for (const auto& [a, q] : policy_at(mdp, c, *b, k, x, start))
            if (a == action && q != S(0)) {
              const S pq = p * q;
              for (const auto& t : mdp.next(x, a)) next.add(t.next, pq * t.probability);
            }
        g.forward = next.take();
        if (g.forward.empty()) continue;
      } else {  // open-loop chunks or segments: keep those that play `action` at step k
        for (int i : f.members)
          if (member_action(c, start, i, k) == action) g.members.push_back(i);
        if (g.members.empty()) continue;
      }
      out.push_back(std::move(g));
    }
    return out;
  }

  std::vector<ComponentFrontier<S>> root() const {
    std::vector<ComponentFrontier<S>> frontier;
    for (const auto& [i, lambda] : mixture_given_start(data, start)) {
      const auto& c = data.components[static_cast<std::size_t>(i)];
      require_members_cover(mdp, c, start, h);
      ComponentFrontier<S> f{i, lambda, {}, {}};
      if (std::holds_alternative<MarkovBehaviour<S>>(c.behaviour)) {
        f.forward = {{start, S(1)}};
      } else if (const auto* o = std::get_if<OpenLoopBehaviour<S>>(&c.behaviour)) {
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

  // into += d (sorted), moving d when into is empty: one component, no merge.
  static void add_joint(SparseDistribution<S>& into, SparseDistribution<S>&& d) {
    if (into.empty())
      into = std::move(d);
    else
      add_sorted(into, d, S(1));
  }

  // The leaf's joint P(s_k = x, chunk) summed over components; levels[k] is
  // the prefix tree's node at depth k on the path to the leaf (k = 0..h).
  void complete_leaf(const std::vector<ChunkLevel<S>>& levels, ChunkLeaf<S>& leaf) const {
    leaf.joint.assign(static_cast<std::size_t>(h) + 1, {});
    leaf.probability = S(0);
    for (const auto& f : levels[static_cast<std::size_t>(h)].frontier) {
      const auto& c = data.components[static_cast<std::size_t>(f.component)];
      if (const auto* b = std::get_if<MarkovBehaviour<S>>(&c.behaviour)) {
        // Backward: beta_k(x) = P(a_{k:h} = chunk_{k:h} | s_k = x), on supp(alpha_k),
        // held in a dense array over states; every list below follows the
        // sorted forward distributions, so it is sorted too.
        auto& beta = scratch_accumulator<S>(kBackwardSlot, static_cast<std::size_t>(mdp.num_states()));
        SparseDistribution<S> joint;
        joint.reserve(f.forward.size());
        for (const auto& [x, p] : f.forward) {
          beta.set(x, S(1));
          joint.emplace_back(x, f.lambda * p);
          leaf.probability += f.lambda * p;
        }
        add_joint(leaf.joint[static_cast<std::size_t>(h)], std::move(joint));
        SparseDistribution<S> previous;
        const ComponentFrontier<S>* at = &f;  // this component's node at depth k + 1
        for (int k = h - 1; k >= 0; --k) {
          at = &levels[static_cast<std::size_t>(k)].frontier[static_cast<std::size_t>(at->parent)];
          int a = leaf.actions[static_cast<std::size_t>(k)];
          previous.clear();
          joint.clear();
          for (const auto& [x, p] : at->forward) {
            S q(0);
            for (const auto& [b_action, prob] : policy_at(mdp, c, *b, k, x, start))
              if (b_action == a) q = prob;
            if (q == S(0)) continue;
            S sum(0);
            for (const auto& t : mdp.next(x, a))
              if (beta.contains(t.next)) sum += t.probability * beta.at(t.next);
            if (sum == S(0)) continue;
            previous.emplace_back(x, q * sum);
            joint.emplace_back(x, f.lambda * p * previous.back().second);
          }
          add_joint(leaf.joint[static_cast<std::size_t>(k)], std::move(joint));
          joint = SparseDistribution<S>();
          beta.clear();
          for (const auto& [x, value] : previous) beta.set(x, value);
        }
        beta.clear();
      } else {
        S p(0);
        if (const auto* o = std::get_if<OpenLoopBehaviour<S>>(&c.behaviour)) {
          // The component's data is its chunks executed blind.
          if (leaf.rollout.size() != static_cast<std::size_t>(h) + 1) {
            const int k = static_cast<int>(leaf.rollout.size()) - 1;
            step_blind(mdp, leaf.rollout.back(), leaf.actions[static_cast<std::size_t>(k)], c, start, k, true);
          }
          for (int i : f.members)
            p += o->chunks_at[static_cast<std::size_t>(start)][static_cast<std::size_t>(i)].probability;
          for (int k = 0; k <= h; ++k)
            add_sorted(leaf.joint[static_cast<std::size_t>(k)], leaf.rollout[static_cast<std::size_t>(k)],
                       f.lambda * p);
        } else {
          const auto& e = std::get<EmpiricalBehaviour<S>>(c.behaviour);
          S total = segment_weight_from(e, start);
          auto& sum = scratch_accumulator<S>(kForwardSlot, static_cast<std::size_t>(mdp.num_states()));
          for (int k = 0; k <= h; ++k) {
            for (int i : f.members) {
              const auto& seg = e.segments[static_cast<std::size_t>(i)];
              sum.add(seg.states[static_cast<std::size_t>(k)], f.lambda * seg.weight / total);
            }
            add_sorted(leaf.joint[static_cast<std::size_t>(k)], sum.take(), S(1));
          }
          for (int i : f.members) p += e.segments[static_cast<std::size_t>(i)].weight / total;
        }
        leaf.probability += f.lambda * p;
      }
    }
  }

  // Depth first over the prefix tree, children in action order, visiting
  // each leaf; leaf.actions and leaf.rollout follow the stack.
  template <class Visit>
  void walk(ChunkLeaf<S>& leaf, Visit& visit, WalkSize* size) const {
    std::vector<ChunkLevel<S>> levels;
    levels.push_back({root(), {}, 0});
    if (h > 0) levels.back().actions = next_actions(levels.back().frontier, 0);
    while (!levels.empty()) {
      const int k = static_cast<int>(levels.size()) - 1;
      if (k == h) {
        run_control().check();  // per supported chunk: the time limit and progress
        complete_leaf(levels, leaf);
        visit(static_cast<const ChunkLeaf<S>&>(leaf));
      }
      auto& top = levels.back();
      if (k == h || top.next == top.actions.size()) {
        levels.pop_back();
        if (k > 0) {
          if (leaf.rollout.size() == static_cast<std::size_t>(k) + 1) leaf.rollout.pop_back();
          leaf.actions.pop_back();
        }
        continue;
      }
      const int a = top.actions[top.next++];
      ChunkLevel<S> child{extend(top.frontier, k, a), {}, 0};
      leaf.actions.push_back(a);
      // Qhat+_ac needs P_D alone: a chunk that cannot execute blind is still
      // visited, with its rollout cut where blind execution fails.
      bool blind = leaf.rollout.size() == static_cast<std::size_t>(k) + 1;
      if (blind)
        for (const auto& [x, p] : leaf.rollout.back())
          if (!mdp.available(x, a)) blind = false;
      if (blind) leaf.rollout.push_back(step_blind(mdp, leaf.rollout.back(), a, blind_chunk, start, k));
      if (size) {
        ++size->nodes;
        for (const auto& f : child.frontier) size->entries += f.forward.size() + f.members.size();
        if (blind) size->entries += leaf.rollout.back().size();
      }
      if (k + 1 < h) child.actions = next_actions(child.frontier, k + 1);
      levels.push_back(std::move(child));  // `top` is invalid from here
    }
  }
};

}  // namespace detail

// Throws UndefinedQuantity (P°_D is undefined) unless the leaf's chunk
// executes blind, i.e. its rollout is complete.
template <class S>
void require_blind(const Mdp<S>& mdp, const DataDistribution<S>& data, const ChunkLeaf<S>& leaf, int h) {
  if (leaf.rollout.size() == static_cast<std::size_t>(h) + 1) return;
  const int k = static_cast<int>(leaf.rollout.size()) - 1;
  const detail::ChunkWalker<S> walker{mdp, data, leaf.start, h};
  detail::step_blind(mdp, leaf.rollout.back(), leaf.actions[static_cast<std::size_t>(k)], walker.blind_chunk,
                     leaf.start, k);
}

// Calls visit(const ChunkLeaf&) for every chunk in supp(P_D(a_{t:t+h} | s_t));
// adds what it walked to *size when given.
template <class S, class Visit>
void for_each_supported_chunk(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h, Visit&& visit,
                              WalkSize* size = nullptr) {
  detail::ChunkWalker<S> walker{mdp, data, start, h};
  ChunkLeaf<S> leaf;
  leaf.start = start;
  leaf.rollout.push_back({{start, S(1)}});
  walker.walk(leaf, visit, size);
}

// |supp(P_D(a_{t:t+h} | s_t))|, counted on supports alone with the prefix
// tree's nodes memoised by what they can still produce (the subset
// construction), so a count far beyond what could be enumerated is cheap.
// Saturates at the largest uint64. An explicit stack, h levels at most.
template <class S>
std::uint64_t count_supported_chunks(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h) {
  if (h == 0) return 1;  // the empty chunk
  detail::ChunkWalker<S> walker{mdp, data, start, h};
  using Key = std::vector<int>;
  using Frontier = std::vector<detail::ComponentFrontier<S>>;
  std::vector<std::map<Key, std::uint64_t>> memo(static_cast<std::size_t>(h) + 1);
  const std::uint64_t saturated = std::numeric_limits<std::uint64_t>::max();
  auto add = [&](std::uint64_t& total, std::uint64_t sub) {
    total = sub > saturated - total ? saturated : total + sub;
  };
  // Probabilities replaced by 1: only supports matter for the count.
  auto key_of = [](const Frontier& frontier) {
    Key key;
    for (const auto& f : frontier) {
      key.push_back(-1 - f.component);
      for (const auto& [x, p] : f.forward) key.push_back(x);
      for (int i : f.members) key.push_back(i);
    }
    return key;
  };
  auto supports_only = [](Frontier frontier) {
    for (auto& f : frontier)
      for (auto& [x, p] : f.forward) p = S(1);
    return frontier;
  };
  struct Node {
    Frontier frontier;
    Key key;
    std::vector<int> actions;
    std::size_t next = 0;
    std::uint64_t total = 0;
  };
  std::vector<Node> stack;
  auto push = [&](Frontier frontier, Key key, int k) {
    auto actions = walker.next_actions(frontier, k);
    stack.push_back({std::move(frontier), std::move(key), std::move(actions), 0, 0});
  };
  push(supports_only(walker.root()), {}, 0);
  while (true) {
    const int k = static_cast<int>(stack.size()) - 1;
    auto& top = stack.back();
    if (top.next == top.actions.size()) {
      const std::uint64_t total = top.total;
      memo[static_cast<std::size_t>(k)].emplace(std::move(top.key), total);
      stack.pop_back();
      if (stack.empty()) return total;
      add(stack.back().total, total);
      continue;
    }
    Frontier child = supports_only(walker.extend(top.frontier, k, top.actions[top.next++]));
    if (k + 1 == h) {
      add(top.total, 1);
      continue;
    }
    Key key = key_of(child);
    const auto& level = memo[static_cast<std::size_t>(k) + 1];
    if (auto it = level.find(key); it != level.end()) {
      add(top.total, it->second);
      continue;
    }
    push(std::move(child), std::move(key), k + 1);  // `top` is invalid from here
  }
}

}  // namespace olc
