// The bodies of properties/variability.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/variability.hpp"

namespace olc::detail {

template <class S>
void offer(Frontier<S>& into, int state, const SegmentPath<S>& hi, const SegmentPath<S>& lo) {
  auto it = into.find(state);
  if (it == into.end()) {
    into.emplace(state, Extremes<S>{hi, lo});
    return;
  }
  if (hi.value > it->second.max.value) it->second.max = hi;
  if (lo.value < it->second.min.value) it->second.min = lo;
}

template <class S>
SegmentPath<S> extended(const SegmentPath<S>& p, int action, int next, const S& reward) {
  SegmentPath<S> q = p;
  q.actions.push_back(action);
  q.states.push_back(next);
  q.value += reward;
  return q;
}

template <class S>
Frontier<S> start_frontier(int start) {
  SegmentPath<S> p{{start}, {}, S(0)};
  return {{start, Extremes<S>{p, p}}};
}

template <class S>
std::optional<Extremes<S>> close_frontier(const Frontier<S>& frontier, const S& gh, const std::vector<S>& V) {
  std::optional<Extremes<S>> out;
  for (const auto& [x, ext] : frontier) {
    const S tail = gh * V[static_cast<std::size_t>(x)];
    SegmentPath<S> hi = ext.max, lo = ext.min;
    hi.value += tail;
    lo.value += tail;
    if (!out) {
      out = Extremes<S>{hi, lo};
      continue;
    }
    if (hi.value > out->max.value) out->max = hi;
    if (lo.value < out->min.value) out->min = lo;
  }
  return out;
}

template <class S>
void merge_extremes(std::optional<Extremes<S>>& into, const std::optional<Extremes<S>>& e) {
  if (!e) return;
  if (!into) {
    into = e;
    return;
  }
  if (e->max.value > into->max.value) into->max = e->max;
  if (e->min.value < into->min.value) into->min = e->min;
}

template <class S>
std::vector<int> supported_actions(const ActionDistribution<S>& row) {
  std::vector<int> out;
  for (const auto& [a, q] : row)
    if (q != S(0)) out.push_back(a);
  return out;
}

template <class S>
Frontier<S> rollout_frontier(const Mdp<S>& mdp, int start, const std::vector<int>& actions, int h) {
  auto frontier = start_frontier<S>(start);
  S discount(1);
  for (int k = 0; k < h; ++k) {
    const int a = actions[static_cast<std::size_t>(k)];
    frontier = step_frontier(mdp, frontier, discount,
                             [&](int x) { return mdp.available(x, a) ? std::vector<int>{a} : std::vector<int>{}; });
    discount *= mdp.gamma;
  }
  return frontier;
}

template <class S>
SegmentPath<S> segment_path(const Mdp<S>& mdp, const Segment<S>& seg, int h, const S& gh, const std::vector<S>& V) {
  SegmentPath<S> p;
  S discount(1);
  for (int k = 0; k < h; ++k) {
    p.states.push_back(seg.states[static_cast<std::size_t>(k)]);
    p.actions.push_back(seg.actions[static_cast<std::size_t>(k)]);
    p.value += discount * mdp.reward(seg.states[static_cast<std::size_t>(k)], seg.actions[static_cast<std::size_t>(k)]);
    discount *= mdp.gamma;
  }
  p.states.push_back(seg.states[static_cast<std::size_t>(h)]);
  p.value += gh * V[static_cast<std::size_t>(seg.states[static_cast<std::size_t>(h)])];
  return p;
}

template <class S>
std::map<int, Extremes<S>> local_extremes(const Mdp<S>& mdp, const Component<S>& c, int start, int h,
                                          const std::vector<S>& V) {
  std::map<int, Extremes<S>> out;
  const S gh = power(mdp.gamma, h);
  if (const auto* b = std::get_if<MarkovBehaviour<S>>(&c.behaviour)) {
    const auto first = supported_actions(policy_at(mdp, c, *b, 0, start, start));
    for (int a0 : first) {
      auto frontier = start_frontier<S>(start);
      S discount(1);
      for (int k = 0; k < h; ++k) {
        frontier = step_frontier(mdp, frontier, discount, [&](int x) {
          if (k == 0) return std::vector<int>{a0};
          return supported_actions(policy_at(mdp, c, *b, k, x, start));
        });
        discount *= mdp.gamma;
      }
      if (auto e = close_frontier(frontier, gh, V)) out.emplace(a0, *e);
    }
  } else if (const auto* o = std::get_if<OpenLoopBehaviour<S>>(&c.behaviour)) {
    std::map<int, std::optional<Extremes<S>>> by_first;
    for (const auto& chunk : o->chunks_at[static_cast<std::size_t>(start)]) {
      if (chunk.probability == S(0)) continue;
      merge_extremes(by_first[chunk.actions[0]], close_frontier(rollout_frontier(mdp, start, chunk.actions, h), gh, V));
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
        merge_extremes(cur, one);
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

template <class S>
GlobalVariability<S> global_variability(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                        const std::vector<S>& V, std::uint64_t max_chunks) {
  check_chunk_limit(mdp, data, h, max_chunks);
  GlobalVariability<S> out;
  for (int s : support_states(data)) {
    detail::GlobalWalker<S> walker{mdp, data, V, s, h, power(mdp.gamma, h), out};
    std::vector<int> chunk;
    walker.walk(walker.root(), chunk, S(1));
  }
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_VARIABILITY_INSTANTIATIONS, )

}  // namespace olc
