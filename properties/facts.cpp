// The bodies of properties/facts.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/facts.hpp"

#include <numeric>

namespace olc {

template <class S>
RewardScale<S> reward_scale(const Mdp<S>& mdp) {
  bool first = true;
  S lo(0), hi(0);
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a) {
      if (!mdp.available(s, a)) continue;
      const S& r = mdp.reward(s, a);
      if (first || r < lo) lo = r;
      if (first || r > hi) hi = r;
      first = false;
    }
  if (lo >= S(0) && hi <= S(1)) return {};
  return {lo, hi - lo, true};
}

template <class S>
ErrorModel<S> error_model(const Instance<S>& instance, std::uint64_t supported_chunks) {
  ErrorModel<S> e;
  if constexpr (!is_exact<S>()) {
    const auto& mdp = instance.mdp;
    std::vector<std::uint64_t> in_degree(static_cast<std::size_t>(mdp.num_states()), 0);
    S r_max(0);
    for (int s = 0; s < mdp.num_states(); ++s)
      for (int a = 0; a < mdp.num_actions(); ++a) {
        if (!mdp.available(s, a)) continue;
        r_max = std::max(r_max, abs_value(mdp.reward(s, a)));
        for (const auto& t : mdp.next(s, a)) ++in_degree[static_cast<std::size_t>(t.next)];
      }
    std::uint64_t fan = 0, segments = 0;
    for (auto d : in_degree) fan = std::max(fan, d);
    for (const auto* data : {&instance.data, instance.data_star ? &*instance.data_star : nullptr}) {
      if (!data) continue;
      for (const auto& c : data->components)
        if (const auto* b = std::get_if<EmpiricalBehaviour<S>>(&c.behaviour)) segments += b->segments.size();
    }
    // Markov components recurse on (data state, open-loop state) pairs.
    const double fan_in =
        static_cast<double>((fan + 1) * (fan + 1)) * static_cast<double>(instance.data.components.size() + 1) +
        static_cast<double>(segments + supported_chunks);
    const S u = unit_roundoff<S>();
    const S length(static_cast<double>(instance.segment_length() + 2));
    // The input's own rounding (measured on conversion), relative per number.
    S input = std::max(mdp.rounding.transition, r_max > S(0) ? mdp.rounding.reward / r_max : S(0));
    if (mdp.rounding.gamma && mdp.gamma > S(0))
      input = std::max(input, round_up<S>(abs_value(exact_rational(mdp.gamma) - *mdp.rounding.gamma)) / mdp.gamma);
    // Every step of a law also carries the model's rounding.
    e.rho = length * (u * S(fan_in + 3) + input);
    e.probability = S(4) * e.rho;
    // A blind roll-out sums over one state's in-degree for a law and over the
    // states for a reward.
    const S rollout = length * (u * S(static_cast<double>(fan + mdp.num_states() + 4)) + input);
    // In rationals: the smaller of 1 - gamma as stored and as given.
    const Rational omg = std::min(Rational(1) - exact_rational(mdp.gamma), Rational(1) - mdp.exact_gamma());
    const Rational v_max_q = exact_rational(r_max) / omg, factor = Rational(1) + Rational(2) / omg;
    auto inherited = [&](const S& r) { return round_up<S>(exact_rational(r) * v_max_q * factor); };
    e.value_input = inherited(e.rho);
    e.value_input_rollout = inherited(rollout);
    e.value_input_model = inherited(input);
    const S one_minus_gamma = S(1) - mdp.gamma;
    const S v_max = r_max / one_minus_gamma;
    e.value_scale = v_max + r_max;
  }
  return e;
}

template <class S>
Analysis<S> compute_facts(const Instance<S>& instance, const AnalysisOptions& options) {
  const auto& mdp = instance.mdp;
  const int h = instance.h, n = instance.n;
  Analysis<S> a;
  a.instance = &instance;
  a.scale = reward_scale(mdp);
  // D's index: every stage below reads D's laws, P°_D and its chunks from it.
  run_control().begin("the data's index");
  IndexParts parts;
  parts.strong = parts.chunks = options.chunks;
  auto index = build_data_index(mdp, instance.data, h, n, parts, options.limits.max_chunks);
  a.support = index.support;
  a.supported_chunks = index.supported_chunks;
  a.index_nodes = index.prefix_nodes;
  a.index_entries = index.entries;
  a.errors = error_model(instance, a.supported_chunks);
  const std::uint64_t max_nodes = options.limits.max_prefix_nodes();
  attempt(a, "olc", [&] { a.olc = open_loop_consistency(index); });
  run_control().begin("V*");
  a.optimal = optimal_values(mdp);
  attempt(a, "Vhat_ac", [&] { a.vhat_ac = behaviour_chunk_value(mdp, index, &a.vhat_ac_error); });
  a.uncovered = options.uncovered;
  // The other reading of uncovered states, kept where it differs.
  auto other_reading = [&](const char* quantity, const ExecutedValue<S>& value, auto compute) {
    if (h == 1 || value.uncovered.empty()) return;  // a chunk of one action is a single action
    ExecutedValue<S> other;
    try {
      other = compute(other_completion(options.uncovered));
    } catch (const UndefinedQuantity&) {
      return;  // no whole chunk is executable blind there: the other reading does not exist
    }
    std::vector<int> states(static_cast<std::size_t>(mdp.num_states()));
    std::iota(states.begin(), states.end(), 0);
    if (values_differ(value, other, states)) a.other_uncovered.emplace(quantity, std::move(other));
  };
  attempt(a, "V_ac", [&] {
    auto compute = [&](Completion c) { return cloned_chunk_policy_value(mdp, index, max_nodes, "V_ac", c); };
    a.v_ac = compute(options.uncovered);
    other_reading("V_ac", a.v_ac, compute);
  });
  run_control().begin("D* and the data's dynamics");
  a.dynamics = data_dynamics(mdp, instance.data);
  a.data_star = resolve_data_star(instance, a.optimal);
  a.dynamics_star = data_dynamics(mdp, a.data_star.data);
  // D* need not be closed: nothing computed from it is a fixed point over its
  // own support (its OLC constants live on supp(P_D*(s_t)), V~_ac is a true
  // value with chunk completions where D* says nothing).
  a.data_star_optimal = collected_optimally(mdp, a.data_star.data, instance.segment_length(), a.optimal);
  if (a.data_star_optimal.optimal == Truth::no) a.data_star_not_optimal = a.data_star_optimal.witness;
  a.state_support_gap = state_support_gap(mdp, instance.data, a.data_star.data);
  a.star_closure_gap = star_closure_gap(mdp, a.data_star.data, h);
  // D*'s index: P°_D* and its strong terms (D* need not be closed).
  IndexParts star_parts;
  star_parts.closed = star_parts.data = star_parts.first_actions = false;
  star_parts.strong = options.chunks;
  const auto star_index = build_data_index(mdp, a.data_star.data, h, h, star_parts, options.limits.max_chunks);
  attempt(a, "olc_star", [&] { a.olc_star = open_loop_consistency(star_index); });
  attempt(a, "V~_ac", [&] {
    auto compute = [&](Completion c) { return cloned_chunk_policy_value(mdp, star_index, max_nodes, "V~_ac", c); };
    a.v_tilde_ac = compute(options.uncovered);
    other_reading("V~_ac", a.v_tilde_ac, compute);
  });
  a.flagged = flagged_optimal_components(instance.data);
  if (!a.flagged.components.empty())
    a.flagged_optimal = collected_optimally(mdp, a.flagged, instance.segment_length(), a.optimal);
  run_control().begin("determinism and delta_n");
  a.determinism = determinism(mdp);
  a.suboptimality = data_suboptimality(mdp, index, a.optimal.V, a.optimal.Q);
  if (attempt(a, "Vhat+_n", [&] { a.nstep = nstep_fixed_point(mdp, index); }))
    a.v_plus_n = closed_loop_value(mdp, a.nstep.best);
  else
    a.not_evaluated.emplace("V+_n", a.not_evaluated.at("Vhat+_n"));
  if (options.chunks) {
    a.have_chunks = true;
    const bool fixed_point = attempt(a, "Vhat+_ac", [&] { a.fixed_point = chunked_fixed_point(mdp, index); });
    for (auto& at : index.at) at.chunks = {};  // released by the fixed point, or never read
    // After the fixed point, whose chunk lists spare a walk of D.
    attempt(a, "chunk_support", [&] {
      a.chunk_support_gap =
          chunk_support_gap(mdp, instance.data, a.data_star.data, h, fixed_point ? &a.fixed_point.chunks : nullptr);
    });
    if (fixed_point) {
      attempt(a, "V+_ac", [&] {
        auto compute = [&](Completion c) { return chunk_policy_value(mdp, a.fixed_point.best, h, max_nodes, c); };
        a.v_plus_ac = compute(options.uncovered);
        other_reading("V+_ac", a.v_plus_ac, compute);
      });
      a.v_bullet = closed_loop_value(mdp, first_actions(a.fixed_point.best));
    } else {
      for (const char* q : {"V+_ac", "V-bullet"}) a.not_evaluated.emplace(q, a.not_evaluated.at("Vhat+_ac"));
    }
    attempt(a, "V*_ac", [&] { a.v_star_ac = optimal_chunk_value(mdp, h, max_nodes); });
    run_control().begin("theta_L");
    a.local_variability = local_variability(mdp, instance.data, h, a.optimal.V);
    attempt(a, "theta_G", [&] { a.global_variability = global_variability(mdp, instance.data, index, a.optimal.V); });
    attempt(a, "open_loop_mix", [&] {
      a.open_loop_mix = open_loop_mix(mdp, instance.data, h);
      if (a.open_loop_mix.decomposable)
        a.olc_open_loop = open_loop_consistency(mdp, a.open_loop_mix.open_loop, h, {true, options.limits.max_chunks});
    });
  }
  run_control().begin("theta_h (def:ss)");
  a.shortcuts = stochastic_shortcuts(mdp, h, a.optimal.V, true);
  return a;
}

template <class S>
void evaluate_tie_breaks(Analysis<S>& a, const AnalysisOptions& options) {
  if (!a.have_chunks || !a.has("Vhat+_ac") || !a.has("V+_ac")) return;
  const auto& mdp = a.instance->mdp;
  const int h = a.instance->h;
  const std::uint64_t max_nodes = options.limits.max_prefix_nodes();
  attempt(a, "V+_ac", [&] {
    int tie_breaks = 0;
    for (const auto& [s, ties] : a.fixed_point.best) {
      if (ties.size() < 2 || a.v_plus_ac.exact_at(s)) continue;  // one value whatever the tie-break
      for (const auto& chunk : ties) {
        if (++tie_breaks > options.limits.max_tie_breaks) break;
        auto choices = a.fixed_point.best;
        choices[s] = {chunk};
        auto value = chunk_policy_value(mdp, choices, h, max_nodes, options.uncovered);
        a.v_plus_ac_by_tie_error = std::max(a.v_plus_ac_by_tie_error, value.error_bound);
        a.v_plus_ac_by_tie[s].push_back(
            {chunk, {value.lo[static_cast<std::size_t>(s)], value.hi[static_cast<std::size_t>(s)]}});
      }
    }
  });
}

OLC_FOR_EACH_SCALAR(OLC_FACTS_INSTANTIATIONS, )

}  // namespace olc
