// The bodies of properties/variability.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/variability.hpp"

#include <algorithm>

namespace olc::detail {

template <class S>
Frontier<S> start_frontier(PathSteps& steps, int start) {
  const int first = add_step(steps, -1, -1, start);
  return {{start, Ends<S>{{S(0), first}, {S(0), first}}}};
}

template <class S>
std::optional<Ends<S>> close_frontier(const Frontier<S>& frontier, const S& gh, const std::vector<S>& V) {
  std::optional<Ends<S>> out;
  for (const auto& [x, ends] : frontier) {
    const S tail = gh * V[static_cast<std::size_t>(x)];
    merge_max_min(out, std::optional<Ends<S>>(
                           Ends<S>{{ends.max.value + tail, ends.max.step}, {ends.min.value + tail, ends.min.step}}));
  }
  return out;
}

template <class S>
SegmentPath<S> spelled_out(const PathSteps& steps, const PathEnd<S>& end) {
  SegmentPath<S> p;
  for (int i = end.step; i >= 0; i = steps[static_cast<std::size_t>(i)].parent) {
    const auto& step = steps[static_cast<std::size_t>(i)];
    p.states.push_back(step.state);
    if (step.parent >= 0) p.actions.push_back(step.action);
  }
  std::reverse(p.states.begin(), p.states.end());
  std::reverse(p.actions.begin(), p.actions.end());
  p.value = end.value;
  return p;
}

template <class S>
Extremes<S> spelled_out(const PathSteps& steps, const Ends<S>& ends) {
  return {spelled_out(steps, ends.max), spelled_out(steps, ends.min)};
}

template <class S>
std::vector<int> supported_actions(const ActionDistribution<S>& row) {
  std::vector<int> out;
  for (const auto& [a, q] : row)
    if (q != S(0)) out.push_back(a);
  return out;
}

template <class S>
Frontier<S> rollout_frontier(const Mdp<S>& mdp, PathSteps& steps, int start, const std::vector<int>& actions, int h) {
  auto frontier = start_frontier<S>(steps, start);
  S discount(1);
  for (int k = 0; k < h; ++k) {
    const int a = actions[static_cast<std::size_t>(k)];
    frontier = step_frontier(mdp, steps, frontier, discount,
                             [&](int x) { return mdp.available(x, a) ? std::vector<int>{a} : std::vector<int>{}; });
    discount *= mdp.gamma;
  }
  return frontier;
}

template <class S>
PathEnd<S> segment_end(const Mdp<S>& mdp, PathSteps& steps, const Segment<S>& seg, int h, const S& gh,
                       const std::vector<S>& V) {
  PathEnd<S> end{S(0), add_step(steps, -1, -1, seg.states[0])};
  S discount(1);
  for (int k = 0; k < h; ++k) {
    const int x = seg.states[static_cast<std::size_t>(k)], a = seg.actions[static_cast<std::size_t>(k)];
    end.value += discount * mdp.reward(x, a);
    end.step = add_step(steps, end.step, a, seg.states[static_cast<std::size_t>(k) + 1]);
    discount *= mdp.gamma;
  }
  end.value += gh * V[static_cast<std::size_t>(seg.states[static_cast<std::size_t>(h)])];
  return end;
}

template <class S>
SegmentPath<S> segment_path(const Mdp<S>& mdp, const Segment<S>& seg, int h, const S& gh, const std::vector<S>& V) {
  PathSteps steps;
  const auto end = segment_end(mdp, steps, seg, h, gh, V);
  return spelled_out(steps, end);
}

template <class S>
std::map<int, Extremes<S>> local_extremes(const Mdp<S>& mdp, const Component<S>& c, int start, int h,
                                          const std::vector<S>& V) {
  require_members_cover(mdp, c, start, h);
  std::map<int, Extremes<S>> out;
  const S gh = power(mdp.gamma, h);
  if (const auto* b = std::get_if<MarkovBehaviour<S>>(&c.behaviour)) {
    const auto first = supported_actions(policy_at(mdp, c, *b, 0, start, start));
    for (int a0 : first) {
      PathSteps steps;
      auto frontier = start_frontier<S>(steps, start);
      S discount(1);
      for (int k = 0; k < h; ++k) {
        frontier = step_frontier(mdp, steps, frontier, discount, [&](int x) {
          if (k == 0) return std::vector<int>{a0};
          return supported_actions(policy_at(mdp, c, *b, k, x, start));
        });
        discount *= mdp.gamma;
      }
      if (auto e = close_frontier(frontier, gh, V)) out.emplace(a0, spelled_out(steps, *e));
    }
  } else if (const auto* o = std::get_if<OpenLoopBehaviour<S>>(&c.behaviour)) {
    std::map<int, std::optional<Extremes<S>>> by_first;
    for (const auto& chunk : o->chunks_at[static_cast<std::size_t>(start)]) {
      if (chunk.probability == S(0)) continue;
      PathSteps steps;
      if (auto e = close_frontier(rollout_frontier(mdp, steps, start, chunk.actions, h), gh, V))
        merge_max_min(by_first[chunk.actions[0]], std::optional<Extremes<S>>(spelled_out(steps, *e)));
    }
    for (const auto& [a, e] : by_first)
      if (e) out.emplace(a, *e);
  } else {
    const auto& e = std::get<EmpiricalBehaviour<S>>(c.behaviour);
    for (int i : segments_from(e, start)) {
      const auto& seg = e.segments[static_cast<std::size_t>(i)];
      if (seg.weight == S(0)) continue;
      auto p = segment_path(mdp, seg, h, gh, V);
      std::optional<Extremes<S>> one = Extremes<S>{p, p};
      auto it = out.find(seg.actions[0]);
      if (it == out.end())
        out.emplace(seg.actions[0], *one);
      else {
        std::optional<Extremes<S>> cur = it->second;
        merge_max_min(cur, one);
        it->second = *cur;
      }
    }
  }
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_VARIABILITY_DETAIL_INSTANTIATIONS, )

}  // namespace olc::detail

namespace olc {

template <class S>
LocalVariability<S> local_variability(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                      const std::vector<S>& V) {
  LocalVariability<S> out;
  for (std::size_t i = 0; i < data.components.size(); ++i) {
    const auto& c = data.components[i];
    S theta(0);
    VariabilityWitness<S> witness;
    for (const auto& [s, p] : c.start) {
      if (c.weight * p == S(0)) continue;
      for (const auto& [a, e] : detail::local_extremes(mdp, c, s, h, V)) {
        const S spread = e.max.value - e.min.value;
        if (witness.start < 0 || spread > theta) {
          theta = spread;
          witness = {static_cast<int>(i), s, {a}, spread, e.max, e.min};
        }
      }
    }
    out.per_component.push_back(theta);
    out.per_component_witness.push_back(witness);
    if (witness.start >= 0 && (out.witness.start < 0 || theta > out.theta)) out.theta = theta, out.witness = witness;
  }
  return out;
}

namespace {
template <class S>
GlobalVariability<S> global_variability_over(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                             const std::vector<int>& support, const std::vector<S>& V) {
  GlobalVariability<S> out;
  for (int s : support) {
    detail::GlobalWalker<S> walker{mdp, data, V, s, h, power(mdp.gamma, h), out, {}};
    std::vector<int> chunk;
    walker.walk(walker.root(), chunk, S(1));
  }
  return out;
}
}  // namespace

template <class S>
GlobalVariability<S> global_variability(const Mdp<S>& mdp, const DataDistribution<S>& data, const DataIndex<S>& index,
                                        const std::vector<S>& V) {
  return global_variability_over(mdp, data, index.h, index.support, V);
}

template <class S>
GlobalVariability<S> global_variability(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                        const std::vector<S>& V, std::uint64_t max_chunks) {
  check_chunk_limit(mdp, data, h, max_chunks);
  return global_variability_over(mdp, data, h, support_states(data), V);
}

OLC_FOR_EACH_SCALAR(OLC_VARIABILITY_INSTANTIATIONS, )

}  // namespace olc
