// The bodies of solvers/executed_value.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "solvers/executed_value.hpp"

namespace olc::detail {

template <class S>
std::vector<std::vector<Option<S>>> with_terminal_states(const Mdp<S>& mdp, std::vector<std::vector<Option<S>>> covered,
                                                         const S& discount) {
  for (int s = 0; s < mdp.num_states(); ++s)
    if (mdp.is_terminal(s) && covered[static_cast<std::size_t>(s)].empty())
      covered[static_cast<std::size_t>(s)].push_back({S(0), discount, {{s, S(1)}}});
  return covered;
}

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

OLC_FOR_EACH_SCALAR(OLC_EXECUTED_VALUE_DETAIL_INSTANTIATIONS, )

}  // namespace olc::detail

namespace olc {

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

template <class S>
ExecutedValue<S> chunk_executed_value(const Mdp<S>& mdp, int h, const std::vector<std::vector<Option<S>>>& given,
                                      std::uint64_t max_nodes, const char* what, Completion completion) {
  // A single action where uncovered: the primitive semi-MDP with the chunk options where covered.
  if (completion == Completion::action) return executed_value(mdp, given);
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

template <class S>
ExecutedValue<S> chunk_policy_value(const Mdp<S>& mdp, const std::map<int, std::vector<std::vector<int>>>& chunks,
                                    int h, std::uint64_t max_nodes, Completion completion) {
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
  return chunk_executed_value(mdp, h, covered, max_nodes, "V+_ac", completion);
}

OLC_FOR_EACH_SCALAR(OLC_EXECUTED_VALUE_INSTANTIATIONS, )

}  // namespace olc
