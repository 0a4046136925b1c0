// The values of the theory: the
// behaviour chunk value Vhat_ac and its policy's true value V_ac
// (thm:bcvbias), the chunked Bellman optimality fixed point Qhat+_ac / pi+_ac
// (eq:acp), the optimal open-loop chunk value V*_ac (corollary:vb), and the
// uncorrected n-step fixed point Qhat+_n / pi+_n (eq:nsp).
#pragma once

#include <map>
#include <vector>

#include "mdp/chunk_tree.hpp"
#include "mdp/parallel.hpp"
#include "properties/olc.hpp"
#include "solvers/executed_value.hpp"

namespace olc {

namespace detail {

// sum_k gamma^k sum_{x,a} P(s_k = x, a_k = a) r(x, a), from segment marginals.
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

template <class S>
std::vector<std::pair<int, S>> as_list(const StateDistribution<S>& d, const S& scale = S(1)) {
  std::vector<std::pair<int, S>> out;
  for (const auto& [x, p] : d) out.push_back({x, p * scale});
  return out;
}

template <class S>
void require_inside(const Mdp<S>& mdp, const DataDistribution<S>& /*data*/, const std::map<int, S>& starts, int from,
                    const StateDistribution<S>& reached, int length, const char* what) {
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

}  // namespace detail

// thm:bcvbias: Vhat_ac(s) = E_{P_D(.|s)}[R_{t:t+h} + gamma^h Vhat_ac(s_{t+h})] on supp(P_D(s_t)).
template <class S>
std::map<int, S> behaviour_chunk_value(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                       S* error_bound = nullptr) {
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

// thm:bcvbias: V_ac, the true value of s_t -> P_D(a_{t:t+h} | s_t) executed
// open-loop in chunks: one chunk step is P°_D.
template <class S>
ExecutedValue<S> cloned_chunk_policy_value(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                           std::uint64_t max_nodes = 50000000, const char* what = "V_ac") {
  std::vector<std::vector<Option<S>>> covered(static_cast<std::size_t>(mdp.num_states()));
  const S gh = power(mdp.gamma, h);
  const auto support = support_states(data);
  auto options = parallel_map<S>(support.size(), [&](std::size_t i) {
    auto m = open_loop_marginals(mdp, data, support[i], h);
    return Option<S>{detail::expected_return(mdp, m, h), gh, detail::as_list(m.state[static_cast<std::size_t>(h)])};
  });
  for (std::size_t i = 0; i < support.size(); ++i) covered[static_cast<std::size_t>(support[i])].push_back(options[i]);
  return chunk_executed_value(mdp, h, covered, max_nodes, what);
}

template <class S>
struct ChunkEntry {
  std::vector<int> actions;
  S probability;      // P_D(chunk | s_t)
  S q;                // Qhat+_ac(s_t, chunk)
  Option<S> nominal;  // E_D[R | s_t, chunk], gamma^h, P_D(s_{t+h} | s_t, chunk)
};

template <class S>
struct ChunkedFixedPoint {
  std::map<int, std::vector<ChunkEntry<S>>> chunks;   // per start state, every supported chunk
  std::map<int, std::map<std::vector<int>, S>> Q;     // Qhat+_ac
  std::map<int, std::vector<std::vector<int>>> best;  // pi+_ac: every tied argmax chunk
  std::map<int, S> V;                                 // Vhat+_ac
  S error_bound{0};
  // Every listed tie is certainly a tie: always in exact mode; in the floating
  // modes when the chunks tied within rounding have the same nominal option.
  // Else `best` may hold near-ties too (a superset of the exact ties).
  bool ties_certain = true;
};

// eq:acp: Qhat+_ac(s, c) = E_{P_D(.|s, c)}[R_{t:t+h} + gamma^h max_{c'} Qhat+_ac(s_{t+h}, c')]
// over c in supp(P_D(a_{t:t+h} | s_t)).
template <class S>
ChunkedFixedPoint<S> chunked_fixed_point(const Mdp<S>& mdp, const DataDistribution<S>& data, int h,
                                         std::uint64_t max_chunks = 1000000) {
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

// pi-bullet (thm:suboptdqc): the first action of every tied pi+_ac chunk.
inline std::map<int, std::vector<int>> first_actions(const std::map<int, std::vector<std::vector<int>>>& chunks) {
  std::map<int, std::vector<int>> out;
  for (const auto& [s, list] : chunks) {
    auto& firsts = out[s];
    for (const auto& c : list)
      if (std::find(firsts.begin(), firsts.end(), c.front()) == firsts.end()) firsts.push_back(c.front());
  }
  return out;
}

template <class S>
struct OptimalChunkValues {
  std::vector<S> V;                    // V*_ac(s)
  std::vector<std::vector<int>> best;  // an optimal chunk per state
  std::uint64_t nodes = 0;             // prefix-tree nodes visited (pruning effect)
  // Floating modes: the evaluation's certified error plus what the improvement
  // tolerance can leave unimproved, tolerance / (1 - gamma^h).
  S error_bound{0};
};

// corollary:vb: V*_ac, the best stationary policy over all A^h chunks executed
// open-loop: the chunk-choice semi-MDP with every state free
// (solvers/chunk_choice.hpp).
template <class S>
OptimalChunkValues<S> optimal_chunk_value(const Mdp<S>& mdp, int h, std::uint64_t max_nodes = 50000000) {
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
struct NStepFixedPoint {
  std::map<std::pair<int, int>, S> Q;    // Qhat+_n on supp(P_D(s_t, a_t))
  std::map<int, std::vector<int>> best;  // pi+_n: every tied argmax action
  std::map<int, S> V;                    // Vhat+_n
  S error_bound{0};
  bool ties_certain = true;  // as ChunkedFixedPoint::ties_certain
};

// eq:nsp: Qhat+_n(s, a) = E_{P_D(.|s, a)}[R_{t:t+n} + gamma^n max_a' Qhat+_n(s_{t+n}, a')].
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

}  // namespace olc
