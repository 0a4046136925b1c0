// The bodies of mdp/distributions.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "mdp/distributions.hpp"

namespace olc {

template <class S>
S total_mass(const std::map<int, S>& d) {
  S sum(0);
  for (const auto& [k, p] : d) sum += p;
  return sum;
}

template <class S>
StateDistribution<S> scaled(const StateDistribution<S>& d, const S& factor) {
  StateDistribution<S> out;
  for (const auto& [k, p] : d) out.emplace(k, p * factor);
  return out;
}

template <class S>
StateDistribution<S> start_distribution(const DataDistribution<S>& data) {
  StateDistribution<S> out;
  S total(0);
  for (const auto& c : data.components) total += c.weight;
  for (const auto& c : data.components)
    for (const auto& [s, p] : c.start)
      if (c.weight * p != S(0)) add_to(out, s, c.weight * p / total);
  return out;
}

template <class S>
std::vector<int> support_states(const DataDistribution<S>& data) {
  std::vector<int> out;
  for (const auto& [s, p] : start_distribution(data)) out.push_back(s);
  return out;
}

template <class S>
std::vector<std::pair<int, S>> mixture_given_start(const DataDistribution<S>& data, int start) {
  std::vector<std::pair<int, S>> out;
  S total(0);
  for (std::size_t i = 0; i < data.components.size(); ++i) {
    const auto& c = data.components[i];
    auto it = c.start.find(start);
    if (it == c.start.end() || c.weight * it->second == S(0)) continue;
    out.push_back({static_cast<int>(i), c.weight * it->second});
    total += c.weight * it->second;
  }
  for (auto& [i, w] : out) w /= total;
  return out;
}

}  // namespace olc

namespace olc::detail {

template <class S>
std::string policy_path(const Component<S>& c, const MarkovBehaviour<S>& b, int k) {
  if (b.steps.size() == 1) return c.json_path + ".policy";
  return c.json_path + ".policy_steps[" + std::to_string(k % static_cast<int>(b.steps.size())) + "]";
}

template <class S>
const ActionDistribution<S>& policy_at(const Mdp<S>& mdp, const Component<S>& c, const MarkovBehaviour<S>& b, int k,
                                       int state, int start) {
  const auto& row = b.at_step(k).at_state[static_cast<std::size_t>(state)];
  if (row.empty())
    throw InputError(policy_path(c, b, k) + "." + mdp.state_names[static_cast<std::size_t>(state)],
                     "component '" + c.name + "' has no action distribution at state '" +
                         mdp.state_names[static_cast<std::size_t>(state)] + "', which its data reaches at step " +
                         std::to_string(k) + " from start state '" + mdp.state_names[static_cast<std::size_t>(start)] +
                         "'");
  return row;
}

template <class S>
[[noreturn]] void throw_blind_unavailable(const Mdp<S>& mdp, const Component<S>& c, int start, int k, int state,
                                          int action, bool the_data_itself) {
  const std::string what = "executing component '" + c.name + "''s actions open-loop from '" +
                           mdp.state_names[static_cast<std::size_t>(start)] + "' reaches state '" +
                           mdp.state_names[static_cast<std::size_t>(state)] + "' at step " + std::to_string(k) +
                           ", where its action '" + mdp.action_names[static_cast<std::size_t>(action)] +
                           "' is unavailable";
  if (the_data_itself) throw InputError(c.json_path, what + ": the data is impossible under T");
  throw UndefinedQuantity(c.json_path + ": " + what + ": the open-loop distribution P°_D is undefined");
}

template <class S>
StateDistribution<S> step_blind(const Mdp<S>& mdp, const StateDistribution<S>& d, int action, const Component<S>& c,
                                int start, int k, bool the_data_itself) {
  StateDistribution<S> next;
  for (const auto& [x, p] : d) {
    if (!mdp.available(x, action)) throw_blind_unavailable(mdp, c, start, k, x, action, the_data_itself);
    for (const auto& t : mdp.next(x, action)) add_to(next, t.next, p * t.probability);
  }
  return next;
}

template <class S>
const std::vector<int>& segments_from(const EmpiricalBehaviour<S>& b, int start) {
  static const std::vector<int> none;
  auto it = b.by_start.find(start);
  return it == b.by_start.end() ? none : it->second;
}

template <class S>
S segment_weight_from(const EmpiricalBehaviour<S>& b, int start) {
  S total(0);
  for (int i : segments_from(b, start)) total += b.segments[static_cast<std::size_t>(i)].weight;
  return total;
}

template <class S>
void require_members_cover(const Mdp<S>& mdp, const Component<S>& c, int start, int length) {
  const auto need = static_cast<std::size_t>(length);
  auto fail = [&](const char* what, std::size_t have) {
    throw InputError(c.json_path, std::string(what) + " from state " +
                                      quoted_name(mdp.state_names[static_cast<std::size_t>(start)]) + " has " +
                                      std::to_string(have) + " actions, fewer than the " + std::to_string(length) +
                                      " steps asked for (h or n above the max(h, n) the data was read with)");
  };
  if (const auto* o = std::get_if<OpenLoopBehaviour<S>>(&c.behaviour)) {
    for (const auto& chunk : o->chunks_at[static_cast<std::size_t>(start)])
      if (chunk.actions.size() < need) fail("a chunk", chunk.actions.size());
  } else if (const auto* e = std::get_if<EmpiricalBehaviour<S>>(&c.behaviour)) {
    for (int i : segments_from(*e, start)) {
      const auto& seg = e->segments[static_cast<std::size_t>(i)];
      if (seg.actions.size() < need || seg.states.size() < need + 1) fail("a segment", seg.actions.size());
    }
  }
}

OLC_FOR_EACH_SCALAR(OLC_DISTRIBUTIONS_DETAIL_INSTANTIATIONS, )

}  // namespace olc::detail

namespace olc {

template <class S>
SegmentMarginals<S> component_marginals(const Mdp<S>& mdp, const Component<S>& c, int start, int length,
                                        std::optional<int> first_action) {
  detail::require_members_cover(mdp, c, start, length);
  SegmentMarginals<S> m;
  m.state_action.resize(static_cast<std::size_t>(length));
  m.state.resize(static_cast<std::size_t>(length) + 1);
  std::visit(
      [&](const auto& b) {
        using B = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<B, MarkovBehaviour<S>>) {
          m.state[0][start] = S(1);
          for (int k = 0; k < length; ++k) {
            auto& sa = m.state_action[static_cast<std::size_t>(k)];
            auto& next = m.state[static_cast<std::size_t>(k) + 1];
            for (const auto& [x, p] : m.state[static_cast<std::size_t>(k)]) {
              for (const auto& [a, q] : detail::policy_at(mdp, c, b, k, x, start)) {
                if (k == 0 && first_action && a != *first_action) continue;
                S pq = p * q;
                if (pq == S(0)) continue;
                add_to(sa, std::pair{x, a}, pq);
                for (const auto& t : mdp.next(x, a)) add_to(next, t.next, pq * t.probability);
              }
            }
          }
        } else if constexpr (std::is_same_v<B, OpenLoopBehaviour<S>>) {
          for (const auto& chunk : b.chunks_at[static_cast<std::size_t>(start)]) {
            if (chunk.probability == S(0)) continue;
            if (first_action && chunk.actions[0] != *first_action) continue;
            StateDistribution<S> d{{start, chunk.probability}};
            add_to(m.state[0], start, chunk.probability);
            for (int k = 0; k < length; ++k) {
              int a = chunk.actions[static_cast<std::size_t>(k)];
              for (const auto& [x, p] : d) add_to(m.state_action[static_cast<std::size_t>(k)], std::pair{x, a}, p);
              d = detail::step_blind(mdp, d, a, c, start, k, true);
              for (const auto& [x, p] : d) add_to(m.state[static_cast<std::size_t>(k) + 1], x, p);
            }
          }
        } else {
          S total = detail::segment_weight_from(b, start);
          for (int i : detail::segments_from(b, start)) {
            const auto& seg = b.segments[static_cast<std::size_t>(i)];
            if (first_action && seg.actions[0] != *first_action) continue;
            S p = seg.weight / total;
            if (p == S(0)) continue;
            for (int k = 0; k < length; ++k)
              add_to(m.state_action[static_cast<std::size_t>(k)],
                     std::pair{seg.states[static_cast<std::size_t>(k)], seg.actions[static_cast<std::size_t>(k)]}, p);
            for (int k = 0; k <= length; ++k)
              add_to(m.state[static_cast<std::size_t>(k)], seg.states[static_cast<std::size_t>(k)], p);
          }
        }
      },
      c.behaviour);
  if (first_action) m.state[0] = {{start, total_mass(m.state[1])}};
  return m;
}

template <class S>
SegmentMarginals<S> component_open_loop_marginals(const Mdp<S>& mdp, const Component<S>& c, int start, int h) {
  if (!std::holds_alternative<MarkovBehaviour<S>>(c.behaviour)) {
    detail::require_members_cover(mdp, c, start, h);
    // Actions of a chunk or a segment do not depend on the open-loop states:
    // roll each one out blind.
    SegmentMarginals<S> m;
    m.state_action.resize(static_cast<std::size_t>(h));
    m.state.resize(static_cast<std::size_t>(h) + 1);
    auto roll_out = [&](const std::vector<int>& actions, const S& p) {
      StateDistribution<S> d{{start, p}};
      add_to(m.state[0], start, p);
      for (int k = 0; k < h; ++k) {
        int a = actions[static_cast<std::size_t>(k)];
        for (const auto& [y, q] : d) add_to(m.state_action[static_cast<std::size_t>(k)], std::pair{y, a}, q);
        d = detail::step_blind(mdp, d, a, c, start, k);
        for (const auto& [y, q] : d) add_to(m.state[static_cast<std::size_t>(k) + 1], y, q);
      }
    };
    if (const auto* o = std::get_if<OpenLoopBehaviour<S>>(&c.behaviour)) {
      for (const auto& chunk : o->chunks_at[static_cast<std::size_t>(start)])
        if (chunk.probability != S(0)) roll_out(chunk.actions, chunk.probability);
    } else {
      const auto& e = std::get<EmpiricalBehaviour<S>>(c.behaviour);
      S total = detail::segment_weight_from(e, start);
      for (int i : detail::segments_from(e, start)) {
        const auto& seg = e.segments[static_cast<std::size_t>(i)];
        if (seg.weight != S(0)) roll_out(seg.actions, seg.weight / total);
      }
    }
    return m;
  }
  const auto& b = std::get<MarkovBehaviour<S>>(c.behaviour);
  SegmentMarginals<S> m;
  m.state_action.resize(static_cast<std::size_t>(h));
  m.state.resize(static_cast<std::size_t>(h) + 1);
  // Hash maps keyed by (x << 32 | y): the pair sets are the hot loop at scale.
  auto key = [](int x, int y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
  };
  std::unordered_map<std::uint64_t, S> pair{{key(start, start), S(1)}};
  m.state[0][start] = S(1);
  for (int k = 0; k < h; ++k) {
    std::unordered_map<std::uint64_t, S> next;
    next.reserve(pair.size() * 8);
    std::unordered_map<std::uint64_t, S> state_action;
    for (const auto& [xy, p] : pair) {
      const int x = static_cast<int>(xy >> 32), y = static_cast<int>(xy & 0xffffffffu);
      for (const auto& [a, q] : detail::policy_at(mdp, c, b, k, x, start)) {
        S pq = p * q;
        if (pq == S(0)) continue;
        if (!mdp.available(y, a)) detail::throw_blind_unavailable(mdp, c, start, k, y, a);
        state_action[key(y, a)] += pq;
        if (k + 1 == h) {  // the last step needs only the law of y: no pairs
          for (const auto& ty : mdp.next(y, a))
            add_to(m.state[static_cast<std::size_t>(h)], ty.next, pq * ty.probability);
          continue;
        }
        for (const auto& tx : mdp.next(x, a)) {
          S px = pq * tx.probability;
          for (const auto& ty : mdp.next(y, a)) next[key(tx.next, ty.next)] += px * ty.probability;
        }
      }
    }
    for (const auto& [ya, p] : state_action)
      m.state_action[static_cast<std::size_t>(k)].emplace(
          std::pair{static_cast<int>(ya >> 32), static_cast<int>(ya & 0xffffffffu)}, p);
    pair = std::move(next);
    if (k + 1 < h)
      for (const auto& [xy, p] : pair)
        add_to(m.state[static_cast<std::size_t>(k) + 1], static_cast<int>(xy & 0xffffffffu), p);
  }
  return m;
}

template <class S>
void accumulate(SegmentMarginals<S>& into, const SegmentMarginals<S>& m, const S& weight) {
  if (into.state.empty()) {
    into.state_action.resize(m.state_action.size());
    into.state.resize(m.state.size());
  }
  for (std::size_t k = 0; k < m.state_action.size(); ++k)
    for (const auto& [key, p] : m.state_action[k]) add_to(into.state_action[k], key, p * weight);
  for (std::size_t k = 0; k < m.state.size(); ++k)
    for (const auto& [key, p] : m.state[k]) add_to(into.state[k], key, p * weight);
}

template <class S>
SegmentMarginals<S> data_marginals(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int length,
                                   std::optional<int> first_action) {
  SegmentMarginals<S> out;
  for (const auto& [i, lambda] : mixture_given_start(data, start))
    accumulate(out, component_marginals(mdp, data.components[static_cast<std::size_t>(i)], start, length, first_action),
               lambda);
  return out;
}

template <class S>
SegmentMarginals<S> open_loop_marginals(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h) {
  SegmentMarginals<S> out;
  for (const auto& [i, lambda] : mixture_given_start(data, start))
    accumulate(out, component_open_loop_marginals(mdp, data.components[static_cast<std::size_t>(i)], start, h), lambda);
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_DISTRIBUTIONS_INSTANTIATIONS, )

}  // namespace olc
