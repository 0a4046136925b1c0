// The bodies of solvers/algorithms.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "solvers/algorithms.hpp"

namespace olc {

template <class S>
AlgorithmModel<S> algorithm_model(const Mdp<S>& mdp, const DataDistribution<S>& data, const AlgorithmShape& shape,
                                  const S& kappa_d, const S& kappa_b, std::uint64_t max_chunks, const char* what) {
  detail::require_segment_length(data, shape.backup);
  check_chunk_limit(mdp, data, shape.backup, max_chunks);
  AlgorithmModel<S> model;
  model.shape = shape;
  model.discount = power(mdp.gamma, shape.backup);
  model.kappa_d = kappa_d;
  model.kappa_b = kappa_b;
  model.num_states = mdp.num_states();
  const auto starts = start_distribution(data);
  for (const auto& start : starts) {
    AlgorithmStateModel<S> state;
    state.state = start.first;
    std::map<std::vector<int>, int> critic_index;
    // Unnormalised sums per critic key: P(k), E[R 1{k}], P(s_{t+m}, k).
    for_each_supported_chunk(mdp, data, state.state, shape.backup, [&](const ChunkLeaf<S>& leaf) {
      detail::require_inside(mdp, starts, state.state, leaf.joint[static_cast<std::size_t>(shape.backup)], shape.backup,
                             what);
      std::vector<int> key(leaf.actions.begin(), leaf.actions.begin() + shape.critic);
      auto [it, inserted] = critic_index.try_emplace(key, static_cast<int>(state.critic.size()));
      if (inserted) state.critic.push_back({key, S(0), Option<S>{S(0), model.discount, {}}});
      auto& entry = state.critic[static_cast<std::size_t>(it->second)];
      entry.probability += leaf.probability;
      S discount(1);
      for (int k = 0; k < shape.backup; ++k) {
        for (const auto& [x, q] : leaf.joint[static_cast<std::size_t>(k)])
          entry.nominal.reward += discount * q * mdp.reward(x, leaf.actions[static_cast<std::size_t>(k)]);
        discount *= mdp.gamma;
      }
      detail::add_scaled(entry.nominal.next, detail::as_list(leaf.joint[static_cast<std::size_t>(shape.backup)]), S(1));
    });
    std::map<std::vector<int>, int> policy_index;
    for (std::size_t i = 0; i < state.critic.size(); ++i) {
      auto& entry = state.critic[i];
      const S inverse = S(1) / entry.probability;
      entry.nominal.reward *= inverse;
      for (auto& [x, p] : entry.nominal.next) p *= inverse;
      std::sort(entry.nominal.next.begin(), entry.nominal.next.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      std::vector<int> key(entry.actions.begin(), entry.actions.begin() + shape.policy);
      auto [it, inserted] = policy_index.try_emplace(key, static_cast<int>(state.policy.size()));
      if (inserted) state.policy.push_back({key, S(0), {}});
      auto& p = state.policy[static_cast<std::size_t>(it->second)];
      p.probability += entry.probability;
      p.completions.push_back(static_cast<int>(i));
    }
    model.states.push_back(std::move(state));
  }
  return model;
}

template <class S>
ImplicitMax<S> expectile(const std::vector<S>& x, const std::vector<S>& w, const S& kappa) {
  const std::size_t m = x.size();
  ImplicitMax<S> out{S(0), std::vector<char>(m, 0)};
  if (kappa == S(1)) {
    std::size_t arg = 0;
    for (std::size_t i = 1; i < m; ++i)
      if (x[i] > x[arg]) arg = i;
    out.value = x[arg];
    out.side[arg] = 2;
    return out;
  }
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  S above_mass(0), above_sum(0), below_mass(0), below_sum(0);
  for (std::size_t i : order) above_mass += w[i], above_sum += w[i] * x[i];
  const S one_minus = S(1) - kappa;
  std::size_t split = 0;  // order[0 .. split) below
  S root = x[order[m - 1]];
  while (split < m) {
    // Move the next run of equal values below.
    const S y = x[order[split]];
    while (split < m && x[order[split]] == y) {
      const std::size_t i = order[split];
      above_mass -= w[i], above_sum -= w[i] * x[i];
      below_mass += w[i], below_sum += w[i] * x[i];
      ++split;
    }
    if (split == m) {  // one distinct value left: it is the expectile
      root = y;
      break;
    }
    const S candidate = (kappa * above_sum + one_minus * below_sum) / (kappa * above_mass + one_minus * below_mass);
    if (candidate <= x[order[split]]) {
      root = candidate;
      break;
    }
  }
  for (std::size_t j = 0; j < m; ++j) out.side[order[j]] = j < split ? 0 : 1;
  out.value = root;
  return out;
}

template <class S>
std::size_t quantile(const std::vector<S>& x, const std::vector<S>& w, const S& kappa, QuantileTie tie) {
  const std::size_t m = x.size();
  std::size_t arg = 0;
  if (kappa == S(1)) {
    for (std::size_t i = 1; i < m; ++i)
      if (x[i] > x[arg]) arg = i;
    return arg;
  }
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  S total(0), cumulative(0);
  for (const auto& p : w) total += p;
  const S target = kappa * total;
  for (std::size_t j = 0; j < m; ++j) {
    cumulative += w[order[j]];
    // The whole run of equal values counts: F(v) includes every atom at v.
    if (j + 1 < m && x[order[j + 1]] == x[order[j]]) continue;
    if (tie == QuantileTie::lower ? cumulative >= target : cumulative > target) return order[j];
  }
  return order[m - 1];
}

template <class S>
SemiMdp<S> piece_model(const AlgorithmModel<S>& model, const AlgorithmPieces& pieces) {
  SemiMdp<S> semi;
  semi.options.resize(static_cast<std::size_t>(model.num_states));
  for (std::size_t i = 0; i < model.states.size(); ++i) {
    const auto& st = model.states[i];
    const auto atom = static_cast<std::size_t>(pieces.atom[i]);
    const auto& p = st.policy[atom];
    const auto& side = pieces.side[i][atom];
    S normaliser(0);
    for (std::size_t j = 0; j < p.completions.size(); ++j) {
      const S& w = st.critic[static_cast<std::size_t>(p.completions[j])].probability;
      if (side[j] == 2) normaliser += w;
      if (side[j] == 1) normaliser += model.kappa_d * w;
      if (side[j] == 0) normaliser += (S(1) - model.kappa_d) * w;
    }
    Option<S> mixture{S(0), model.discount, {}};
    for (std::size_t j = 0; j < p.completions.size(); ++j) {
      const auto& k = st.critic[static_cast<std::size_t>(p.completions[j])];
      const S factor = side[j] == 2 ? S(1) : side[j] == 1 ? model.kappa_d : S(1) - model.kappa_d;
      const S beta = factor * k.probability / normaliser;
      if (beta == S(0)) continue;
      mixture.reward += beta * k.nominal.reward;
      detail::add_scaled(mixture.next, k.nominal.next, beta);
    }
    semi.options[static_cast<std::size_t>(st.state)].push_back(std::move(mixture));
  }
  return semi;
}

template <class S>
std::vector<S> solve_pieces(const AlgorithmModel<S>& model, const AlgorithmPieces& pieces) {
  return evaluate_choice(piece_model(model, pieces), std::vector<int>(static_cast<std::size_t>(model.num_states), 0));
}

template <class S>
std::vector<S> spread(const AlgorithmModel<S>& model, const std::vector<S>& per_start) {
  std::vector<S> value(static_cast<std::size_t>(model.num_states), S(0));
  for (std::size_t i = 0; i < model.states.size(); ++i)
    value[static_cast<std::size_t>(model.states[i].state)] = per_start[i];
  return value;
}

template <class S>
AlgorithmFixedPoint<S> algorithm_fixed_point(AlgorithmModel<S> model) {
  AlgorithmFixedPoint<S> out;
  AlgorithmPieces pieces;
  {
    auto seed_model = detail::convert_model<double>(model, [](const S& x) { return to_double(x); });
    auto seed = detail::iterate_in_double(seed_model);
    pieces = apply_algorithm_operator(seed_model, seed).pieces;
  }
  for (int round = 1;; ++round) {
    out.V = solve_pieces(model, pieces);
    out.step = apply_algorithm_operator(model, out.V);
    out.piece_rounds = round;
    bool consistent;
    if constexpr (is_exact<S>()) {
      consistent = spread(model, out.step.V) == out.V;
    } else {
      consistent = out.step.pieces == pieces;
    }
    if (consistent) {
      if constexpr (is_exact<S>())
        out.quantile_tie =
            std::any_of(out.step.quantile_tie.begin(), out.step.quantile_tie.end(), [](char t) { return t; });
      break;
    }
    if (round >= 50) {
      if constexpr (is_exact<S>())
        throw std::runtime_error("the algorithm's exact fixed point was not found in 50 rounds of pieces");
      else
        break;  // the certified bound below still holds
    }
    pieces = out.step.pieces;
  }
  if constexpr (!is_exact<S>()) {
    // The exact residual of V under the exact operator of the stored model.
    auto exact = detail::convert_model<Rational>(model, [](const S& x) { return exact_rational(x); });
    std::vector<Rational> value;
    for (const auto& v : out.V) value.push_back(exact_rational(v));
    auto step = apply_algorithm_operator(exact, value);
    out.quantile_tie = std::any_of(step.quantile_tie.begin(), step.quantile_tie.end(), [](char t) { return t; });
    Rational residual(0);
    for (std::size_t i = 0; i < exact.states.size(); ++i)
      residual = std::max(residual, abs_value(step.V[i] - value[static_cast<std::size_t>(exact.states[i].state)]));
    // The operator contracts by the discount times a critic law's total
    // mass: a rounded law may sum to a little over 1.
    Rational contraction = exact.discount;
    for (const auto& state : exact.states)
      for (const auto& key : state.critic) {
        Rational mass(0);
        for (const auto& [x, p] : key.nominal.next) mass += p;
        contraction = std::max(contraction, key.nominal.discount * mass);
      }
    if (contraction >= 1) throw std::runtime_error("the algorithm's operator does not contract after rounding");
    out.error_bound = round_up<S>(residual / (Rational(1) - contraction));
  }
  out.model = std::move(model);
  return out;
}

template <class S>
ExtractedPolicy<S> best_of_n(const std::vector<S>& qp, const std::vector<S>& weights, std::uint64_t best_of,
                             const S& qp_error) {
  const std::size_t m = qp.size();
  ExtractedPolicy<S> out;
  out.probability.assign(m, S(0));
  const S tie = S(2) * qp_error + improvement_tolerance<S>();
  if (best_of == 0) {
    S best = qp[0];
    for (const auto& q : qp) best = std::max(best, q);
    // Floating modes: the argmax within 2 errors of the computed maximum
    // holds every exact maximiser; it is certain if its values are one.
    for (std::size_t i = 0; i < m; ++i)
      if (is_exact<S>() ? qp[i] == best : abs_value(qp[i] - best) <= tie) {
        out.argmax.push_back(static_cast<int>(i));
        if (qp[i] != best) out.order_certain = false;
      }
    for (int i : out.argmax)
      out.probability[static_cast<std::size_t>(i)] = S(1) / S(static_cast<double>(out.argmax.size()));
    return out;
  }
  // Finite N: the law depends on the whole order; values computed equal are
  // taken as ties, values apart by less than their errors make it uncertain.
  if constexpr (!is_exact<S>()) {
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = i + 1; j < m; ++j)
        if (qp[i] != qp[j] && abs_value(qp[i] - qp[j]) <= tie) out.order_certain = false;
  }
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return qp[a] < qp[b]; });
  S total(0);
  for (const auto& w : weights) total += w;
  S below(0);  // F(v-)
  for (std::size_t j = 0; j < m;) {
    std::size_t end = j;
    S group(0);
    while (end < m && qp[order[end]] == qp[order[j]]) group += weights[order[end]], ++end;
    const S at = below + group;
    const S mass = detail::integer_power(at / total, best_of) - detail::integer_power(below / total, best_of);
    for (std::size_t k = j; k < end; ++k) out.probability[order[k]] = mass * weights[order[k]] / group;
    below = at;
    j = end;
  }
  return out;
}

template <class S>
std::vector<std::vector<Option<S>>> policy_options(const Mdp<S>& mdp, const AlgorithmResult<S>& r,
                                                   std::uint64_t best_of) {
  std::vector<std::vector<Option<S>>> covered(static_cast<std::size_t>(mdp.num_states()));
  for (const auto& st : r.fixed_point.model.states) {
    const auto& law = r.policy.at(st.state);
    auto rollout = [&](std::size_t i) {
      const auto& actions = st.policy[i].actions;
      auto o = blind_rollout(mdp, st.state, std::vector<int>(actions.begin(), actions.begin() + r.shape.executed));
      if (!o)
        throw UndefinedQuantity(std::string(algorithm_name(r.algorithm)) + ": a partial chunk chosen at '" +
                                mdp.state_names[static_cast<std::size_t>(st.state)] +
                                "' plays an action that is unavailable where blind execution reaches");
      return *o;
    };
    auto& options = covered[static_cast<std::size_t>(st.state)];
    if (best_of == 0) {
      for (int i : law.argmax) options.push_back(rollout(static_cast<std::size_t>(i)));
      continue;
    }
    Option<S> mixture{S(0), power(mdp.gamma, r.shape.executed), {}};
    for (std::size_t i = 0; i < st.policy.size(); ++i) {
      if (law.probability[i] == S(0)) continue;
      auto o = rollout(i);
      mixture.reward += law.probability[i] * o.reward;
      detail::add_scaled(mixture.next, o.next, law.probability[i]);
    }
    options.push_back(std::move(mixture));
  }
  return covered;
}

namespace detail {

template <class S>
std::vector<int> start_states(const AlgorithmResult<S>& r) {
  std::vector<int> out;
  for (const auto& st : r.fixed_point.model.states) out.push_back(st.state);
  return out;
}

// One reading: the fixed point, the policy and its true value.
template <class S>
AlgorithmResult<S> run_one_reading(const Mdp<S>& mdp, const DataDistribution<S>& data, Algorithm algorithm,
                                   const AlgorithmParameters& parameters, std::uint64_t max_nodes) {
  AlgorithmResult<S> r;
  r.algorithm = algorithm;
  r.shape = algorithm_shape(algorithm, parameters);
  auto model = algorithm_model(mdp, data, r.shape, from_rational<S>(parameters.kappa_d),
                               from_rational<S>(parameters.kappa_b), parameters.max_chunks, algorithm_name(algorithm));
  model.quantile_tie = parameters.quantile_tie;
  r.fixed_point = algorithm_fixed_point(std::move(model));
  // Q^P = r + gamma^m E V, expectile 1-Lipschitz: its error is at most gamma^m times V's.
  const S qp_error = r.fixed_point.model.discount * r.fixed_point.error_bound;
  for (std::size_t i = 0; i < r.fixed_point.model.states.size(); ++i) {
    const auto& st = r.fixed_point.model.states[i];
    std::vector<S> weights;
    for (const auto& p : st.policy) weights.push_back(p.probability);
    auto law = best_of_n(r.fixed_point.step.QP[i], weights, parameters.best_of, qp_error);
    r.order_certain = r.order_certain && law.order_certain;
    r.policy.emplace(st.state, std::move(law));
  }
  const auto covered = policy_options(mdp, r, parameters.best_of);
  r.executed = r.shape.executed == 1 ? executed_value(mdp, covered)
                                     : chunk_executed_value(mdp, r.shape.executed, covered, max_nodes,
                                                            algorithm_name(algorithm), parameters.uncovered);
  // The other completion of uncovered states (a single action is both when executed = 1).
  if (r.shape.executed > 1 && !r.executed.uncovered.empty()) {
    r.other_uncovered_completion = other_completion(parameters.uncovered);
    try {
      auto other = chunk_executed_value(mdp, r.shape.executed, covered, max_nodes, algorithm_name(algorithm),
                                        r.other_uncovered_completion);
      if (values_differ(r.executed, other, start_states(r))) r.other_uncovered = std::move(other);
    } catch (const UndefinedQuantity&) {
      // no whole chunk is executable blind there: the other reading does not exist
    }
  }
  return r;
}

}  // namespace detail

template <class S>
AlgorithmResult<S> run_algorithm(const Mdp<S>& mdp, const DataDistribution<S>& data, Algorithm algorithm,
                                 const AlgorithmParameters& parameters, std::uint64_t max_nodes) {
  auto r = detail::run_one_reading(mdp, data, algorithm, parameters, max_nodes);
  // Without a tie at the fixed point both quantile readings have it as their
  // (unique) fixed point; with one, the other reading is solved too.
  if (r.fixed_point.quantile_tie) {
    auto other_parameters = parameters;
    other_parameters.quantile_tie =
        parameters.quantile_tie == QuantileTie::lower ? QuantileTie::upper : QuantileTie::lower;
    AlgorithmResult<S> other;
    try {
      other = detail::run_one_reading(mdp, data, algorithm, other_parameters, max_nodes);
    } catch (const UndefinedQuantity&) {
      return r;  // the other end's policy cannot be executed: that reading does not exist
    }
    const auto starts = detail::start_states(r);
    bool differ = values_differ(r.executed, other.executed, starts);
    const S tolerance = S(2) * (r.fixed_point.error_bound + other.fixed_point.error_bound);
    for (int s : starts)
      differ = differ || abs_value(r.fixed_point.V[static_cast<std::size_t>(s)] -
                                   other.fixed_point.V[static_cast<std::size_t>(s)]) > tolerance;
    if (differ) r.other_quantile_tie = std::make_shared<const AlgorithmResult<S>>(std::move(other));
  }
  return r;
}

template <class S>
std::vector<AlgorithmResult<S>> run_algorithms(const Mdp<S>& mdp, const DataDistribution<S>& data,
                                               const AlgorithmParameters& parameters, std::uint64_t max_nodes) {
  std::vector<AlgorithmResult<S>> out;
  for (Algorithm a : all_algorithms) {
    try {
      out.push_back(run_algorithm(mdp, data, a, parameters, max_nodes));
    } catch (const UndefinedQuantity& e) {
      AlgorithmResult<S> r;
      r.algorithm = a;
      r.not_evaluated = e.what();
      out.push_back(std::move(r));
    }
  }
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_ALGORITHMS_INSTANTIATIONS, )

}  // namespace olc
