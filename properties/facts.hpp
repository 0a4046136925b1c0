// The facts of one instance that the paper's results speak of, each computed
// once: values, the data's properties, D*, and the certified error bound of
// every quantity in the floating modes (docs/verdicts.md). The result modules
// (properties/results/) read their hypotheses, bounds and actual quantities
// from here; properties/analysis.hpp assembles the theorem panel.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mdp/run_control.hpp"
#include "mdp/validate.hpp"
#include "properties/bounds.hpp"
#include "properties/data_dynamics.hpp"
#include "properties/data_star.hpp"
#include "properties/determinism.hpp"
#include "properties/olc.hpp"
#include "properties/open_loop_mix.hpp"
#include "properties/shortcuts.hpp"
#include "properties/suboptimality.hpp"
#include "properties/variability.hpp"
#include "properties/verdict.hpp"
#include "solvers/chunk_values.hpp"

namespace olc {

// The paper assumes r in [0, 1]. Other rewards are mapped by
// r' = (r - offset) / range; every value difference then scales by `range`,
// so each bound is evaluated on the rescaled constants and multiplied back.
template <class S>
struct RewardScale {
  S offset{0}, range{1};
  bool rescaled = false;
};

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

// Error bounds of the floating modes (docs/verdicts.md), all 0 in exact mode.
// A probability the kernel computes goes through at most L + 2 rounds of
// products and sums (L the segment length), each sum of at most `fan_in`
// terms, so its relative error is at most rho = u (L + 2)(fan_in + 3).
template <class S>
struct ErrorModel {
  S rho{0};          // relative error of a computed probability
  S probability{0};  // absolute error of a computed TV, mass or share (eps_h, alpha, beta, determinism)
  S value_input{0};  // error a value inherits from the rounding of the model's data: 2 rho Vmax / (1 - gamma)
  S value_scale{0};  // max |V*| + max |r|: the size of value-type constants
  // A value computed by a solver with certified error `solver`.
  S value(const S& solver) const { return solver + value_input; }
  // A value-type constant (theta_L, theta_G, delta_n, theta_h): a difference
  // of two expectations of values with error `v_error`, under computed laws.
  S value_constant(const S& v_error) const { return S(2) * v_error + S(4) * rho * value_scale; }
};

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
    e.rho = u * S(static_cast<double>(instance.segment_length() + 2)) * S(fan_in + 3);
    e.probability = S(4) * e.rho;
    const S one_minus_gamma = S(1) - mdp.gamma;
    const S v_max = r_max / one_minus_gamma;
    e.value_input = S(2) * e.rho * v_max / one_minus_gamma;
    e.value_scale = v_max + r_max;
  }
  return e;
}

struct AnalysisOptions {
  bool chunks = true;  // everything that enumerates chunks
  int max_tie_breaks = 64;
  std::uint64_t max_chunks = 1000000;
};

template <class S>
struct ResultRow;

template <class S>
struct Analysis {
  const Instance<S>* instance = nullptr;
  RewardScale<S> scale;
  ErrorModel<S> errors;
  std::vector<int> support;
  std::uint64_t supported_chunks = 0;
  OlcResult<S> olc;
  OptimalValues<S> optimal;
  std::map<int, S> vhat_ac;
  S vhat_ac_error{0};  // certified solver error of Vhat_ac
  ExecutedValue<S> v_ac;
  DataDynamics<S> dynamics, dynamics_star;  // assumption:data for D and D*
  DataStar<S> data_star;
  OptimalityCheck data_star_optimal;
  std::optional<std::string> data_star_not_optimal;  // the certain failure of data_star_optimal
  std::optional<std::string> chunk_support_gap, state_support_gap;
  OlcResult<S> olc_star;
  ExecutedValue<S> v_tilde_ac;  // D*'s cloned chunk policy
  DataDistribution<S> flagged;  // D's components flagged optimal (D* of thm:optvar)
  OptimalityCheck flagged_optimal;
  bool have_chunks = false;
  ChunkedFixedPoint<S> fixed_point;
  ExecutedValue<S> v_plus_ac, v_bullet;
  // Where pi+_ac ties at s: V+_ac(s) when s plays each tied chunk (the other
  // states still free among their ties), as [lo, hi]; at most
  // AnalysisOptions::max_tie_breaks evaluations in all.
  std::map<int, std::vector<std::pair<std::vector<int>, ValueRange<S>>>> v_plus_ac_by_tie;
  OptimalChunkValues<S> v_star_ac;
  NStepFixedPoint<S> nstep;
  ExecutedValue<S> v_plus_n;
  Determinism<S> determinism;
  Suboptimality<S> suboptimality;           // delta_n, delta~_n of D for n = instance.n
  LocalVariability<S> local_variability;    // theta_L (def:opt-var given s_t, a_t, per component)
  GlobalVariability<S> global_variability;  // theta_G (given s_t, a_{t:t+h}, the mixture)
  Shortcuts<S> shortcuts;                   // def:ss with gamma^h on V*(s_{t+h}) (reports/errata.md)
  OpenLoopMix<S> open_loop_mix;             // alpha of Open-loop Data Mix
  OlcResult<S> olc_open_loop;               // D°'s OLC
  std::vector<ResultRow<S>> theorems;
  // Quantities that do not exist on this instance, with the reason (keys:
  // "olc", "Vhat_ac", "V_ac", "olc_star", "V~_ac", "Vhat+_n", "V+_n",
  // "Vhat+_ac", "V+_ac", "V-bullet", "V*_ac", "theta_G", "open_loop_mix", "chunk_support").
  std::map<std::string, std::string> not_evaluated;
  bool has(const std::string& quantity) const { return !not_evaluated.count(quantity); }
  // The first of `quantities` that is missing, with its reason.
  std::optional<std::string> missing(std::initializer_list<const char*> quantities) const {
    for (const char* q : quantities)
      if (auto it = not_evaluated.find(q); it != not_evaluated.end()) return std::string(q) + ": " + it->second;
    return std::nullopt;
  }
};

// Runs one stage of the analysis; a quantity that does not exist on this
// instance (UndefinedQuantity) is recorded as not evaluated, with the reason,
// and the rest of the analysis goes on.
template <class S, class Stage>
bool attempt(Analysis<S>& a, const char* quantity, Stage stage) {
  try {
    run_control().begin(quantity);
    stage();
    return true;
  } catch (const UndefinedQuantity& e) {
    a.not_evaluated.emplace(quantity, e.what());
    return false;
  }
}

template <class S>
Analysis<S> compute_facts(const Instance<S>& instance, const AnalysisOptions& options = {}) {
  const auto& mdp = instance.mdp;
  const int h = instance.h, n = instance.n;
  Analysis<S> a;
  a.instance = &instance;
  a.scale = reward_scale(mdp);
  run_control().begin("the data's support");
  check_support_closed(mdp, instance.data, h);
  a.support = support_states(instance.data);
  run_control().begin("chunk enumeration");
  if (options.chunks) a.supported_chunks = check_chunk_limit(mdp, instance.data, h, options.max_chunks);
  a.errors = error_model(instance, a.supported_chunks);
  // The chunk searches' node budget, saturating: 50 prefixes per supported chunk.
  const std::uint64_t max_nodes = options.max_chunks > UINT64_MAX / 50 ? UINT64_MAX : options.max_chunks * 50;
  attempt(a, "olc", [&] {
    a.olc = open_loop_consistency(mdp, instance.data, h, {options.chunks, options.max_chunks});
  });
  run_control().begin("V*");
  a.optimal = optimal_values(mdp);
  attempt(a, "Vhat_ac", [&] { a.vhat_ac = behaviour_chunk_value(mdp, instance.data, h, &a.vhat_ac_error); });
  attempt(a, "V_ac", [&] { a.v_ac = cloned_chunk_policy_value(mdp, instance.data, h, max_nodes, "V_ac"); });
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
  attempt(a, "olc_star", [&] {
    a.olc_star = open_loop_consistency(mdp, a.data_star.data, h, {options.chunks, options.max_chunks});
  });
  attempt(a, "V~_ac", [&] { a.v_tilde_ac = cloned_chunk_policy_value(mdp, a.data_star.data, h, max_nodes, "V~_ac"); });
  a.flagged = flagged_optimal_components(instance.data);
  if (!a.flagged.components.empty())
    a.flagged_optimal = collected_optimally(mdp, a.flagged, instance.segment_length(), a.optimal);
  run_control().begin("determinism and delta_n");
  a.determinism = determinism(mdp);
  a.suboptimality = data_suboptimality(mdp, instance.data, n, a.optimal.V, a.optimal.Q);
  if (attempt(a, "Vhat+_n", [&] { a.nstep = nstep_fixed_point(mdp, instance.data, n); }))
    a.v_plus_n = closed_loop_value(mdp, a.nstep.best);
  else
    a.not_evaluated.emplace("V+_n", a.not_evaluated.at("Vhat+_n"));
  if (options.chunks) {
    a.have_chunks = true;
    attempt(a, "chunk_support",
            [&] { a.chunk_support_gap = chunk_support_gap(mdp, instance.data, a.data_star.data, h); });
    const bool fixed_point =
        attempt(a, "Vhat+_ac", [&] { a.fixed_point = chunked_fixed_point(mdp, instance.data, h, options.max_chunks); });
    if (fixed_point) {
      attempt(a, "V+_ac", [&] {
        a.v_plus_ac = chunk_policy_value(mdp, a.fixed_point.best, h, max_nodes);
        int tie_breaks = 0;
        for (const auto& [s, ties] : a.fixed_point.best) {
          if (ties.size() < 2 || a.v_plus_ac.exact_at(s)) continue;  // one value whatever the tie-break
          for (const auto& chunk : ties) {
            if (++tie_breaks > options.max_tie_breaks) break;
            auto choices = a.fixed_point.best;
            choices[s] = {chunk};
            auto value = chunk_policy_value(mdp, choices, h, max_nodes);
            a.v_plus_ac_by_tie[s].push_back(
                {chunk, {value.lo[static_cast<std::size_t>(s)], value.hi[static_cast<std::size_t>(s)]}});
          }
        }
      });
      a.v_bullet = closed_loop_value(mdp, first_actions(a.fixed_point.best));
    } else {
      for (const char* q : {"V+_ac", "V-bullet"}) a.not_evaluated.emplace(q, a.not_evaluated.at("Vhat+_ac"));
    }
    attempt(a, "V*_ac", [&] { a.v_star_ac = optimal_chunk_value(mdp, h, max_nodes); });
    run_control().begin("theta_L");
    a.local_variability = local_variability(mdp, instance.data, h, a.optimal.V);
    attempt(a, "theta_G",
            [&] { a.global_variability = global_variability(mdp, instance.data, h, a.optimal.V, options.max_chunks); });
    attempt(a, "open_loop_mix", [&] {
      a.open_loop_mix = open_loop_mix(mdp, instance.data, h);
      if (a.open_loop_mix.decomposable)
        a.olc_open_loop = open_loop_consistency(mdp, a.open_loop_mix.open_loop, h, {true, options.max_chunks});
    });
  }
  run_control().begin("theta_h (def:ss)");
  a.shortcuts = stochastic_shortcuts(mdp, h, a.optimal.V, true);
  return a;
}

}  // namespace olc
