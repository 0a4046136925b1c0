// The bodies of solvers/chunk_values.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "solvers/chunk_values.hpp"

namespace olc::detail {

template <class S>
S expected_return(const Mdp<S>& mdp, const SegmentMarginals<S>& m, int length) {
  S total(0), discount(1);
  for (int k = 0; k < length; ++k) {
    for (const auto& [xa, p] : m.state_action[static_cast<std::size_t>(k)])
      total += discount * p * mdp.reward(xa.first, xa.second);
    discount *= mdp.gamma;
  }
  return total;
}

template <class S, class D>
std::vector<std::pair<int, S>> list_of(const D& d, const S& scale) {
  std::vector<std::pair<int, S>> out;
  out.reserve(d.size());
  for (const auto& [x, p] : d) out.push_back({x, p * scale});
  return out;
}
template <class S>
std::vector<std::pair<int, S>> as_list(const StateDistribution<S>& d, const S& scale) {
  return list_of(d, scale);
}
template <class S>
std::vector<std::pair<int, S>> as_list(const SparseDistribution<S>& d, const S& scale) {
  return list_of(d, scale);
}

template <class S, class D>
void require_reached_inside(const Mdp<S>& mdp, const std::map<int, S>& starts, int from, const D& reached, int length,
                            const char* what) {
  for (const auto& [x, p] : reached)
    if (p != S(0) && !starts.count(x) && !mdp.is_terminal(x))
      throw UndefinedQuantity(std::string(what) + ": the data reaches s_{t+" + std::to_string(length) + "} = '" +
                              mdp.state_names[static_cast<std::size_t>(x)] + "' from '" +
                              mdp.state_names[static_cast<std::size_t>(from)] +
                              "', which is never a start state of the data");
}
template <class S>
void require_inside(const Mdp<S>& mdp, const DataDistribution<S>& /*data*/, const std::map<int, S>& starts, int from,
                    const StateDistribution<S>& reached, int length, const char* what) {
  require_reached_inside(mdp, starts, from, reached, length, what);
}
template <class S>
void require_inside(const Mdp<S>& mdp, const DataDistribution<S>& /*data*/, const std::map<int, S>& starts, int from,
                    const SparseDistribution<S>& reached, int length, const char* what) {
  require_reached_inside(mdp, starts, from, reached, length, what);
}

template <class S>
std::map<int, S> restrict_to(const std::vector<S>& value, const std::map<int, S>& keys) {
  std::map<int, S> out;
  for (const auto& [s, p] : keys) out.emplace(s, value[static_cast<std::size_t>(s)]);
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_CHUNK_VALUES_DETAIL_INSTANTIATIONS, )

}  // namespace olc::detail

namespace olc {

template <class S>
std::map<int, S> behaviour_chunk_value(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, S* error_bound) {
  auto starts = start_distribution(data);
  SemiMdp<S> model;
  model.options.resize(static_cast<std::size_t>(mdp.num_states()));
  const S gh = power(mdp.gamma, h);
  const auto support = support_states(data);
  auto options = parallel_map<S>(support.size(), [&](std::size_t i) {
    auto m = data_marginals(mdp, data, support[i], h);
    detail::require_inside(mdp, data, starts, support[i], m.state[static_cast<std::size_t>(h)], h, "Vhat_ac");
    return Option<S>{detail::expected_return(mdp, m, h), gh, detail::as_list(m.state[static_cast<std::size_t>(h)])};
  });
  for (std::size_t i = 0; i < support.size(); ++i)
    model.options[static_cast<std::size_t>(support[i])].push_back(options[i]);
  auto solution = solve_semi_mdp(model, true);
  if (error_bound) *error_bound = solution.error_bound;
  return detail::restrict_to(solution.value, starts);
}

template <class S>
ExecutedValue<S> cloned_chunk_policy_value(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                           std::uint64_t max_nodes, const char* what, Completion completion) {
  std::vector<std::vector<Option<S>>> covered(static_cast<std::size_t>(mdp.num_states()));
  const S gh = power(mdp.gamma, h);
  const auto support = support_states(data);
  auto options = parallel_map<S>(support.size(), [&](std::size_t i) {
    auto m = open_loop_marginals(mdp, data, support[i], h);
    return Option<S>{detail::expected_return(mdp, m, h), gh, detail::as_list(m.state[static_cast<std::size_t>(h)])};
  });
  for (std::size_t i = 0; i < support.size(); ++i) covered[static_cast<std::size_t>(support[i])].push_back(options[i]);
  return chunk_executed_value(mdp, h, covered, max_nodes, what, completion);
}

template <class S>
ChunkedFixedPoint<S> chunked_fixed_point(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                         std::uint64_t max_chunks) {
  check_chunk_limit(mdp, data, h, max_chunks);
  auto starts = start_distribution(data);
  ChunkedFixedPoint<S> out;
  SemiMdp<S> model;
  model.options.resize(static_cast<std::size_t>(mdp.num_states()));
  const S gh = power(mdp.gamma, h);
  for (const auto& start : starts) {
    const int s = start.first;  // a copy: clang 14 cannot capture a structured binding
    for_each_supported_chunk(mdp, data, s, h, [&](const ChunkLeaf<S>& leaf) {
      const S inverse = S(1) / leaf.probability;
      S reward(0), discount(1);
      for (int k = 0; k < h; ++k) {
        for (const auto& [x, q] : leaf.joint[static_cast<std::size_t>(k)])
          reward += discount * q * inverse * mdp.reward(x, leaf.actions[static_cast<std::size_t>(k)]);
        discount *= mdp.gamma;
      }
      detail::require_inside(mdp, data, starts, s, leaf.joint[static_cast<std::size_t>(h)], h, "Qhat+_ac");
      Option<S> nominal{reward, gh, detail::as_list(leaf.joint[static_cast<std::size_t>(h)], inverse)};
      model.options[static_cast<std::size_t>(s)].push_back(nominal);
      out.chunks[s].push_back({leaf.actions, leaf.probability, S(0), std::move(nominal)});
    });
  }
  auto solution = solve_semi_mdp(model, true);
  out.error_bound = solution.error_bound;
  const S tie = S(2) * solution.error_bound + improvement_tolerance<S>();
  for (auto& [s, entries] : out.chunks) {
    S best = solution.value[static_cast<std::size_t>(s)];
    out.V[s] = best;
    const Option<S>* first_tie = nullptr;
    for (auto& e : entries) {
      e.q = option_value(e.nominal, solution.value);
      out.Q[s][e.actions] = e.q;
      if (abs_value(e.q - best) <= tie) {
        if (!first_tie)
          first_tie = &e.nominal;
        else if (!same_option(e.nominal, *first_tie))
          out.ties_certain = false;
        out.best[s].push_back(e.actions);
      }
    }
  }
  return out;
}

template <class S>
OptimalChunkValues<S> optimal_chunk_value(const Mdp<S>& mdp, int h, std::uint64_t max_nodes) {
  std::vector<std::vector<Option<S>>> none(static_cast<std::size_t>(mdp.num_states()));
  auto solution = solve_chunk_choice(mdp, h, none, true, max_nodes, "V*_ac");
  OptimalChunkValues<S> out;
  out.V = std::move(solution.value);
  out.best = std::move(solution.free_chunk);
  out.nodes = solution.nodes;
  out.error_bound = solution.error_bound;
  return out;
}

template <class S>
NStepFixedPoint<S> nstep_fixed_point(const Mdp<S>& mdp, const DataDistribution<S>& data, int n) {
  auto starts = start_distribution(data);
  SemiMdp<S> model;
  model.options.resize(static_cast<std::size_t>(mdp.num_states()));
  std::map<int, std::vector<int>> option_action;
  const S gn = power(mdp.gamma, n);
  for (const auto& [s, p] : starts) {
    auto m = data_marginals(mdp, data, s, n);
    for (const auto& [xa, q] : m.state_action[0]) {
      if (q == S(0)) continue;
      int a = xa.second;
      auto joint = data_marginals(mdp, data, s, n, a);
      const S inverse = S(1) / q;
      detail::require_inside(mdp, data, starts, s, joint.state[static_cast<std::size_t>(n)], n, "Qhat+_n");
      model.options[static_cast<std::size_t>(s)].push_back(
          {detail::expected_return(mdp, joint, n) * inverse, gn,
           detail::as_list(joint.state[static_cast<std::size_t>(n)], inverse)});
      option_action[s].push_back(a);
    }
  }
  auto solution = solve_semi_mdp(model, true);
  NStepFixedPoint<S> out;
  out.error_bound = solution.error_bound;
  const S tie = S(2) * solution.error_bound + improvement_tolerance<S>();
  for (const auto& [s, actions] : option_action) {
    S best = solution.value[static_cast<std::size_t>(s)];
    out.V[s] = best;
    const Option<S>* first_tie = nullptr;
    for (std::size_t i = 0; i < actions.size(); ++i) {
      const auto& option = model.options[static_cast<std::size_t>(s)][i];
      S q = option_value(option, solution.value);
      out.Q[{s, actions[i]}] = q;
      if (abs_value(q - best) <= tie) {
        if (!first_tie)
          first_tie = &option;
        else if (!same_option(option, *first_tie))
          out.ties_certain = false;
        out.best[s].push_back(actions[i]);
      }
    }
  }
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_CHUNK_VALUES_INSTANTIATIONS, )

}  // namespace olc
