// The bodies of solvers/chunk_values.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "solvers/chunk_values.hpp"

namespace olc::detail {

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

template <class S>
void require_inside(const Mdp<S>& mdp, const std::map<int, S>& starts, int from, const SparseDistribution<S>& reached,
                    int length, const char* what) {
  for (const auto& [x, p] : reached)
    if (p != S(0) && !starts.count(x) && !mdp.is_terminal(x))
      throw UndefinedQuantity(std::string(what) + ": the data reaches s_{t+" + std::to_string(length) + "} = '" +
                              mdp.state_names[static_cast<std::size_t>(x)] + "' from '" +
                              mdp.state_names[static_cast<std::size_t>(from)] +
                              "', which is never a start state of the data");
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

namespace {
// The first start state (in support order) where a part is undefined: its reason.
template <class S, class Reason>
void require_defined(const DataIndex<S>& index, Reason reason) {
  for (const auto& at : index.at)
    if (!reason(at).empty()) throw UndefinedQuantity(reason(at));
}
}  // namespace

template <class S>
std::map<int, S> behaviour_chunk_value(const Mdp<S>& mdp, const DataDistribution<S>& data, int h, S* error_bound) {
  IndexParts parts;
  parts.closed = parts.first_actions = parts.open_loop = false;
  return behaviour_chunk_value(mdp, build_data_index(mdp, data, h, h, parts), error_bound);
}

template <class S>
std::map<int, S> behaviour_chunk_value(const Mdp<S>& mdp, const DataIndex<S>& index, S* error_bound) {
  const int h = index.h;
  SemiMdp<S> model;
  model.options.resize(static_cast<std::size_t>(mdp.num_states()));
  const S gh = power(mdp.gamma, h);
  for (const auto& at : index.at) {
    detail::require_inside(mdp, index.start, at.state, at.data.end, h, "Vhat_ac");
    model.options[static_cast<std::size_t>(at.state)].push_back(
        Option<S>{at.data.reward, gh, detail::as_list(at.data.end)});
  }
  auto solution = solve_semi_mdp(model, true);
  if (error_bound) *error_bound = solution.error_bound;
  return detail::restrict_to(solution.value, index.start);
}

template <class S>
ExecutedValue<S> cloned_chunk_policy_value(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                           std::uint64_t max_nodes, const char* what, Completion completion) {
  IndexParts parts;
  parts.closed = parts.data = parts.first_actions = false;
  return cloned_chunk_policy_value(mdp, build_data_index(mdp, data, h, h, parts), max_nodes, what, completion);
}

template <class S>
ExecutedValue<S> cloned_chunk_policy_value(const Mdp<S>& mdp, const DataIndex<S>& index, std::uint64_t max_nodes,
                                           const char* what, Completion completion) {
  const int h = index.h;
  require_defined(index, [](const IndexedStart<S>& at) -> const std::string& { return at.open_loop_undefined; });
  std::vector<std::vector<Option<S>>> covered(static_cast<std::size_t>(mdp.num_states()));
  const S gh = power(mdp.gamma, h);
  for (const auto& at : index.at)
    covered[static_cast<std::size_t>(at.state)].push_back(
        Option<S>{at.open_loop.reward, gh, detail::as_list(at.open_loop.end)});
  return chunk_executed_value(mdp, h, covered, max_nodes, what, completion);
}

template <class S>
ChunkedFixedPoint<S> chunked_fixed_point(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                         std::uint64_t max_chunks) {
  IndexParts parts;
  parts.closed = parts.data = parts.first_actions = parts.open_loop = false;
  parts.chunks = true;
  auto index = build_data_index(mdp, data, h, h, parts, max_chunks);
  return chunked_fixed_point(mdp, index);
}

template <class S>
ChunkedFixedPoint<S> chunked_fixed_point(const Mdp<S>& mdp, DataIndex<S>& index) {
  const int h = index.h;
  ChunkedFixedPoint<S> out;
  SemiMdp<S> model;
  model.options.resize(static_cast<std::size_t>(mdp.num_states()));
  const S gh = power(mdp.gamma, h);
  // The chunks move from the index into the model, and after the solve from
  // the model into the entries: one copy of the options at any time.
  for (auto& at : index.at) {
    const int s = at.state;
    for (auto& chunk : at.chunks) {
      detail::require_inside(mdp, index.start, s, chunk.given.end, h, "Qhat+_ac");
      model.options[static_cast<std::size_t>(s)].push_back(
          Option<S>{std::move(chunk.given.reward), gh, std::move(chunk.given.end)});
      out.chunks[s].push_back({std::move(chunk.actions), chunk.probability, S(0), {}});
    }
    at.chunks = {};
  }
  auto solution = solve_semi_mdp(model, true);
  out.error_bound = solution.error_bound;
  const S tie = S(2) * solution.error_bound + improvement_tolerance<S>();
  for (auto& [s, entries] : out.chunks) {
    auto& options = model.options[static_cast<std::size_t>(s)];
    for (std::size_t i = 0; i < entries.size(); ++i) entries[i].nominal = std::move(options[i]);
    options = {};
    S best = solution.value[static_cast<std::size_t>(s)];
    out.V[s] = best;
    const Option<S>* first_tie = nullptr;
    for (auto& e : entries) {
      e.q = option_value(e.nominal, solution.value);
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
  IndexParts parts;
  parts.closed = parts.data = parts.open_loop = false;
  return nstep_fixed_point(mdp, build_data_index(mdp, data, n, n, parts));
}

template <class S>
NStepFixedPoint<S> nstep_fixed_point(const Mdp<S>& mdp, const DataIndex<S>& index) {
  const int n = index.n;
  SemiMdp<S> model;
  model.options.resize(static_cast<std::size_t>(mdp.num_states()));
  std::map<int, std::vector<int>> option_action;
  const S gn = power(mdp.gamma, n);
  for (const auto& at : index.at) {
    const int s = at.state;
    for (const auto& first : at.first_actions) {
      const S inverse = S(1) / first.probability;
      detail::require_inside(mdp, index.start, s, first.given.end, n, "Qhat+_n");
      model.options[static_cast<std::size_t>(s)].push_back(
          {first.given.reward * inverse, gn, detail::as_list(first.given.end, inverse)});
      option_action[s].push_back(first.action);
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
