// The bodies of mdp/distributions.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "mdp/distributions.hpp"

#include "mdp/chunk_tree.hpp"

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
SparseDistribution<S> step_blind(const Mdp<S>& mdp, const SparseDistribution<S>& d, int action, const Component<S>& c,
                                 int start, int k, bool the_data_itself) {
  auto& next = scratch_accumulator<S>(kForwardSlot, static_cast<std::size_t>(mdp.num_states()));
  for (const auto& [x, p] : d) {
    if (!mdp.available(x, action)) {
      next.clear();
      throw_blind_unavailable(mdp, c, start, k, x, action, the_data_itself);
    }
    for (const auto& t : mdp.next(x, action)) next.add(t.next, p * t.probability);
  }
  return next.take();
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
          // A dense accumulator over states; the pairs come in state order
          // (the map's), so both maps are written in key order.
          auto& next = scratch_accumulator<S>(kMarginalSlot, static_cast<std::size_t>(mdp.num_states()));
          m.state[0][start] = S(1);
          for (int k = 0; k < length; ++k) {
            auto& sa = m.state_action[static_cast<std::size_t>(k)];
            for (const auto& [x, p] : m.state[static_cast<std::size_t>(k)]) {
              for (const auto& [a, q] : detail::policy_at(mdp, c, b, k, x, start)) {
                if (k == 0 && first_action && a != *first_action) continue;
                S pq = p * q;
                if (pq == S(0)) continue;
                const std::size_t before = sa.size();
                auto it = sa.emplace_hint(sa.end(), std::pair{x, a}, pq);
                if (sa.size() == before) it->second += pq;
                for (const auto& t : mdp.next(x, a)) next.add(t.next, pq * t.probability);
              }
            }
            auto& next_map = m.state[static_cast<std::size_t>(k) + 1];
            for (auto& [y, p] : next.take()) next_map.emplace_hint(next_map.end(), y, std::move(p));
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

namespace detail {

// Markov behaviour by a depth-first walk over the action prefixes a_{0:k}
// the data plays from `start`. P°(s_k) is the sum over depth-k prefixes of
// P(a_{0:k}) T(s_k | start, a_{0:k}), and P°(s_k, a_k) that of
// P(a_{0:k+1}) T(s_k | start, a_{0:k}): each prefix costs the states its data
// and blind distributions reach, so this is the way where prefixes are few.
template <class S>
SegmentMarginals<S> open_loop_by_prefixes(const Mdp<S>& mdp, const Component<S>& c, const MarkovBehaviour<S>& b,
                                          int start, int h) {
  SegmentMarginals<S> m;
  m.state_action.resize(static_cast<std::size_t>(h));
  m.state.resize(static_cast<std::size_t>(h) + 1);
  m.state[0][start] = S(1);
  if (h == 0) return m;
  const auto num_states = static_cast<std::size_t>(mdp.num_states());
  const int num_actions = mdp.num_actions();
  auto& step = scratch_accumulator<S>(kMarginalSlot, num_states);
  // Sums over all prefixes of a depth, by state and by (state, action): dense
  // per-thread arrays per depth where they are small, sorted terms otherwise.
  const auto pair_key = [&](int y, int a) {
    return static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(num_actions) + static_cast<std::uint64_t>(a);
  };
  const std::uint64_t pairs = static_cast<std::uint64_t>(num_states) * static_cast<std::uint64_t>(num_actions);
  const bool dense = (static_cast<std::uint64_t>(h) + 1) * (pairs + num_states) <= (std::uint64_t(1) << 22);
  std::vector<SumByKey<S>> state_sum(dense ? 0 : static_cast<std::size_t>(h) + 1),
      pair_sum(dense ? 0 : static_cast<std::size_t>(h));
  std::vector<DenseAccumulator<S>*> state_dense, pair_dense;
  if (dense)
    for (int k = 0; k <= h; ++k) {
      state_dense.push_back(&scratch_accumulator<S>(kFirstDepthSlot + 2 * k, num_states));
      if (k < h) pair_dense.push_back(&scratch_accumulator<S>(kFirstDepthSlot + 2 * k + 1, pairs));
    }
  auto add_pair = [&](int k, int y, int a, S value) {
    if (dense)
      pair_dense[static_cast<std::size_t>(k)]->add(static_cast<int>(pair_key(y, a)), value);
    else
      pair_sum[static_cast<std::size_t>(k)].add(pair_key(y, a), std::move(value));
  };
  auto add_state = [&](int k, int y, S value) {
    if (dense)
      state_dense[static_cast<std::size_t>(k)]->add(y, value);
    else
      state_sum[static_cast<std::size_t>(k)].add(static_cast<std::uint64_t>(y), std::move(value));
  };
  struct Level {
    // In no particular order: the walk only sums over them.
    SparseDistribution<S> forward;  // alpha(x) = P(s_k = x, a_{0:k})
    SparseDistribution<S> blind;    // T(s_k | start, a_{0:k})
    // Per action a played next: the pre-step mass alpha(x) pi_k(a | x), by x.
    std::vector<SparseDistribution<S>> by_action;
    int next = 0;
  };
  auto open = [&](Level& level, int k) {
    level.by_action.assign(static_cast<std::size_t>(num_actions), {});
    for (const auto& [x, p] : level.forward)
      for (const auto& [a, q] : detail::policy_at(mdp, c, b, k, x, start)) {
        S pq = p * q;
        if (pq != S(0)) level.by_action[static_cast<std::size_t>(a)].emplace_back(x, std::move(pq));
      }
  };
  std::vector<Level> levels(1);
  levels[0].forward = {{start, S(1)}};
  levels[0].blind = {{start, S(1)}};
  open(levels[0], 0);
  while (!levels.empty()) {
    const int k = static_cast<int>(levels.size()) - 1;
    Level& top = levels.back();
    while (top.next < num_actions && top.by_action[static_cast<std::size_t>(top.next)].empty()) ++top.next;
    if (top.next == num_actions) {
      levels.pop_back();
      continue;
    }
    const int a = top.next++;
    const auto& pre = top.by_action[static_cast<std::size_t>(a)];
    S mass(0);  // P(a_{0:k+1})
    for (const auto& [x, p] : pre) mass += p;
    for (const auto& [y, q] : top.blind) {
      if (!mdp.available(y, a)) detail::throw_blind_unavailable(mdp, c, start, k, y, a);
      add_pair(k, y, a, mass * q);
    }
    Level child;
    // The walk only sums over its distributions again: they need no order.
    {
      auto& blind = scratch_accumulator<S>(kForwardSlot, num_states);
      for (const auto& [y, q] : top.blind)
        for (const auto& t : mdp.next(y, a)) blind.add(t.next, q * t.probability);
      child.blind = blind.take_unsorted();
    }
    for (const auto& [y, q] : child.blind) add_state(k + 1, y, mass * q);
    if (k + 1 == h) continue;
    for (const auto& [x, p] : pre)
      for (const auto& t : mdp.next(x, a)) step.add(t.next, p * t.probability);
    child.forward = step.take_unsorted();
    open(child, k + 1);
    levels.push_back(std::move(child));  // `top` is invalid from here
  }
  const auto A = static_cast<std::uint64_t>(num_actions);
  for (int k = 0; k < h; ++k) {
    auto& sa = m.state_action[static_cast<std::size_t>(k)];
    auto& state = m.state[static_cast<std::size_t>(k) + 1];
    auto put = [&](auto&& pair_sums, auto&& state_sums) {
      for (auto& [key, p] : pair_sums)
        sa.emplace_hint(sa.end(), std::pair{static_cast<int>(key / A), static_cast<int>(key % A)}, std::move(p));
      for (auto& [y, p] : state_sums) state.emplace_hint(state.end(), static_cast<int>(y), std::move(p));
    };
    if (dense)
      put(pair_dense[static_cast<std::size_t>(k)]->take(), state_dense[static_cast<std::size_t>(k) + 1]->take());
    else
      put(pair_sum[static_cast<std::size_t>(k)].sums(), state_sum[static_cast<std::size_t>(k) + 1].sums());
  }
  return m;
}

// Markov behaviour by a forward recursion on the pair (data state x,
// open-loop state y): the data path generates the actions, y follows them.
// Its cost is the pairs reached, whatever the number of prefixes: the way
// where prefixes are many. Pairs are dense arrays when the state space is
// small enough, hash maps keyed by (x << 32 | y) otherwise.
template <class S>
SegmentMarginals<S> open_loop_by_pairs(const Mdp<S>& mdp, const Component<S>& c, const MarkovBehaviour<S>& b, int start,
                                       int h) {
  SegmentMarginals<S> m;
  m.state_action.resize(static_cast<std::size_t>(h));
  m.state.resize(static_cast<std::size_t>(h) + 1);
  m.state[0][start] = S(1);
  const auto num_states = static_cast<std::uint64_t>(mdp.num_states());
  const auto num_actions = static_cast<std::uint64_t>(mdp.num_actions());
  auto key = [](int x, int y) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
  };
  auto& state_sum = scratch_accumulator<S>(kMarginalSlot, num_states);
  const bool dense = num_states * num_states <= (std::uint64_t(1) << 22) && num_states * num_actions <= (1u << 22);
  // Step k's sums into the maps: P°(s_k, a_k) from (y * A + a, p), P°(s_{k+1}) from state_sum.
  auto to_maps = [&](int k, std::vector<std::pair<std::uint64_t, S>> pairs_ya) {
    auto& sa = m.state_action[static_cast<std::size_t>(k)];
    for (auto& [ya, p] : pairs_ya)
      sa.emplace_hint(sa.end(), std::pair{static_cast<int>(ya / num_actions), static_cast<int>(ya % num_actions)},
                      std::move(p));
    auto& state = m.state[static_cast<std::size_t>(k) + 1];
    for (auto& [y, p] : state_sum.take()) state.emplace_hint(state.end(), y, std::move(p));
  };
  if (dense) {
    // Pairs x * N + y and (state, action) pairs y * A + a in dense arrays.
    auto& next = scratch_accumulator<S>(kPairSlot, num_states * num_states);
    auto& sa = scratch_accumulator<S>(kStateActionSlot, num_states * num_actions);
    const int N = static_cast<int>(num_states), A = static_cast<int>(num_actions);
    SparseDistribution<S> current{{start * N + start, S(1)}};
    for (int k = 0; k < h; ++k) {
      for (const auto& [xy, p] : current) {
        const int x = xy / N, y = xy % N;
        for (const auto& [a, q] : detail::policy_at(mdp, c, b, k, x, start)) {
          S pq = p * q;
          if (pq == S(0)) continue;
          if (!mdp.available(y, a)) detail::throw_blind_unavailable(mdp, c, start, k, y, a);  // played blind at y
          sa.add(y * A + a, pq);
          if (k + 1 == h) {  // the last step needs only the law of y: no pairs
            for (const auto& ty : mdp.next(y, a)) state_sum.add(ty.next, pq * ty.probability);
            continue;
          }
          for (const auto& tx : mdp.next(x, a)) {
            S px = pq * tx.probability;
            for (const auto& ty : mdp.next(y, a)) next.add(tx.next * N + ty.next, px * ty.probability);
          }
        }
      }
      auto sums = sa.take();
      std::vector<std::pair<std::uint64_t, S>> ya;
      ya.reserve(sums.size());
      for (auto& [key_ya, p] : sums) ya.emplace_back(static_cast<std::uint64_t>(key_ya), std::move(p));
      current = next.take();
      if (k + 1 < h)
        for (const auto& [xy, p] : current) state_sum.add(xy % N, p);
      to_maps(k, std::move(ya));
    }
    return m;
  }
  std::unordered_map<std::uint64_t, S> pair{{key(start, start), S(1)}};
  for (int k = 0; k < h; ++k) {
    std::unordered_map<std::uint64_t, S> next;
    next.reserve(pair.size() * 8);
    SumByKey<S> state_action;
    for (const auto& [xy, p] : pair) {
      const int x = static_cast<int>(xy >> 32), y = static_cast<int>(xy & 0xffffffffu);
      for (const auto& [a, q] : detail::policy_at(mdp, c, b, k, x, start)) {
        S pq = p * q;
        if (pq == S(0)) continue;
        if (!mdp.available(y, a)) detail::throw_blind_unavailable(mdp, c, start, k, y, a);
        state_action.add(static_cast<std::uint64_t>(y) * num_actions + static_cast<std::uint64_t>(a), pq);
        if (k + 1 == h) {
          for (const auto& ty : mdp.next(y, a)) state_sum.add(ty.next, pq * ty.probability);
          continue;
        }
        for (const auto& tx : mdp.next(x, a)) {
          S px = pq * tx.probability;
          for (const auto& ty : mdp.next(y, a)) next[key(tx.next, ty.next)] += px * ty.probability;
        }
      }
    }
    pair = std::move(next);
    if (k + 1 < h)
      for (const auto& [xy, p] : pair) state_sum.add(static_cast<int>(xy & 0xffffffffu), p);
    to_maps(k, state_action.sums());
  }
  return m;
}

}  // namespace detail

template <class S>
SegmentMarginals<S> component_open_loop_marginals(const Mdp<S>& mdp, const Component<S>& c, int start, int h,
                                                  std::uint64_t supported_chunks) {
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
  // Both ways give the same P°: the prefix walk where the data's prefixes are
  // no more than the states (its cost follows the prefixes), the pair
  // recursion otherwise (its cost is bounded by the pairs of states).
  if (supported_chunks <= static_cast<std::uint64_t>(mdp.num_states()))
    return detail::open_loop_by_prefixes(mdp, c, b, start, h);
  return detail::open_loop_by_pairs(mdp, c, b, start, h);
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

namespace {
// The mixture of the components' marginals given s_t; one component of
// weight 1 is its own marginals (no copy).
template <class S, class Marginals>
SegmentMarginals<S> mixed(const DataDistribution<S>& data, int start, Marginals of_component) {
  const auto mixture = mixture_given_start(data, start);
  if (mixture.size() == 1 && mixture[0].second == S(1)) return of_component(mixture[0].first);
  SegmentMarginals<S> out;
  for (const auto& [i, lambda] : mixture) accumulate(out, of_component(i), lambda);
  return out;
}
}  // namespace

template <class S>
SegmentMarginals<S> data_marginals(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int length,
                                   std::optional<int> first_action) {
  return mixed(data, start, [&](int i) {
    return component_marginals(mdp, data.components[static_cast<std::size_t>(i)], start, length, first_action);
  });
}

template <class S>
SegmentMarginals<S> open_loop_marginals(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h) {
  return open_loop_marginals(mdp, data, start, h, count_supported_chunks(mdp, data, start, h));
}

template <class S>
SegmentMarginals<S> open_loop_marginals(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h,
                                        std::uint64_t supported_chunks) {
  return mixed(data, start, [&](int i) {
    return component_open_loop_marginals(mdp, data.components[static_cast<std::size_t>(i)], start, h, supported_chunks);
  });
}

OLC_FOR_EACH_SCALAR(OLC_DISTRIBUTIONS_INSTANTIATIONS, )

}  // namespace olc
