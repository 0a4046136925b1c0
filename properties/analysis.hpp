// The full analysis of one instance: every value the theory speaks of, the
// hypotheses of each result computed on the instance, and the theorem panel
// (bound beside actual). olc_check prints it; tests and sweeps use it too.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mdp/validate.hpp"
#include "properties/bounds.hpp"
#include "properties/data_star.hpp"
#include "properties/determinism.hpp"
#include "properties/olc.hpp"
#include "properties/open_loop_mix.hpp"
#include "properties/shortcuts.hpp"
#include "properties/suboptimality.hpp"
#include "properties/variability.hpp"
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

template <class S>
struct ValueRange {
  S lo, hi;
};

template <class S>
struct TheoremRow {
  std::string label;
  std::string statement;
  bool lower_bound = false;  // thm:compare bounds its quantity from below
  bool evaluated = false;    // false: a quantity it needs is missing (see note)
  bool hypotheses_hold = false;
  std::string hypotheses;            // what was computed, in words
  S bound{0};                        // in the user's reward units
  ValueRange<S> actual{S(0), S(0)};  // worst state; an interval where execution has free choices
  int witness = -1;
  bool holds = true;           // false only when the hypotheses hold and the whole interval breaks the bound
  bool certain = true;         // the whole interval meets the bound (else it depends on uncovered choices)
  bool informational = false;  // a tightness result: shows what the instance attains, no verdict
  std::string note;
};

struct AnalysisOptions {
  bool chunks = true;  // everything that enumerates chunks
  int max_tie_breaks = 64;
  std::uint64_t max_chunks = 1000000;
  // Test hook (not reachable from the command line): multiplies a result's
  // bound, so that a test can feed the panel a deliberately wrong bound.
  std::map<std::string, double> bound_factor_for_tests;
};

template <class S>
struct Analysis {
  const Instance<S>* instance = nullptr;
  RewardScale<S> scale;
  std::vector<int> support;
  std::uint64_t supported_chunks = 0;
  OlcResult<S> olc;
  OptimalValues<S> optimal;
  std::map<int, S> vhat_ac;
  ExecutedValue<S> v_ac;
  DataStar<S> data_star;
  std::optional<std::string> data_star_not_optimal, chunk_support_gap, state_support_gap;
  OlcResult<S> olc_star;
  ExecutedValue<S> v_tilde_ac;  // D*'s cloned chunk policy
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
  std::vector<TheoremRow<S>> theorems;
};

namespace detail {

template <class S>
std::string eps_text(const S& x) {
  return to_text(x);
}

// Worst case over `states` of gap(s), an interval per state; violated when
// some state's whole interval exceeds the bound (below it, for lower bounds).
template <class S, class Gap>
void evaluate_row(TheoremRow<S>& row, const std::vector<int>& states, Gap gap) {
  row.evaluated = true;
  bool first = true;
  int worst_lo_state = -1;
  for (int s : states) {
    ValueRange<S> g = gap(s);
    if (row.lower_bound) {  // worst = smallest
      if (first || g.lo < row.actual.lo) row.actual.lo = g.lo, row.witness = s;
      if (first || g.hi < row.actual.hi) row.actual.hi = g.hi, worst_lo_state = s;
    } else {
      if (first || g.hi > row.actual.hi) row.actual.hi = g.hi, row.witness = s;
      if (first || g.lo > row.actual.lo) row.actual.lo = g.lo, worst_lo_state = s;
    }
    first = false;
  }
  if (first) {
    row.evaluated = false;
    row.note = "no state in scope";
    return;
  }
  bool broken = row.lower_bound ? row.actual.hi < row.bound : row.actual.lo > row.bound;
  row.holds = !(row.hypotheses_hold && broken);
  row.certain = row.lower_bound ? row.actual.lo >= row.bound : row.actual.hi <= row.bound;
  if (!row.holds) row.witness = worst_lo_state;
}

template <class S>
ValueRange<S> point(const S& x) {
  return {x, x};
}

}  // namespace detail

template <class S>
Analysis<S> analyse_instance(const Instance<S>& instance, const AnalysisOptions& options = {}) {
  const auto& mdp = instance.mdp;
  const int h = instance.h, n = instance.n;
  const S gamma = mdp.gamma;
  Analysis<S> a;
  a.instance = &instance;
  a.scale = reward_scale(mdp);
  check_support_closed(mdp, instance.data, h);
  a.support = support_states(instance.data);
  if (options.chunks) a.supported_chunks = check_chunk_limit(mdp, instance.data, h, options.max_chunks);
  a.olc = open_loop_consistency(mdp, instance.data, h, {options.chunks, options.max_chunks});
  a.optimal = optimal_values(mdp);
  a.vhat_ac = behaviour_chunk_value(mdp, instance.data, h);
  a.v_ac = cloned_chunk_policy_value(mdp, instance.data, h);
  a.data_star = resolve_data_star(instance, a.optimal);
  check_support_closed(mdp, a.data_star.data, h);
  a.data_star_not_optimal = not_optimal_witness(mdp, a.data_star.data, h, a.optimal);
  a.state_support_gap = state_support_gap(mdp, instance.data, a.data_star.data);
  a.olc_star = open_loop_consistency(mdp, a.data_star.data, h, {options.chunks, options.max_chunks});
  a.v_tilde_ac = cloned_chunk_policy_value(mdp, a.data_star.data, h);
  a.determinism = determinism(mdp);
  a.suboptimality = data_suboptimality(mdp, instance.data, n, a.optimal.V, a.optimal.Q);
  a.nstep = nstep_fixed_point(mdp, instance.data, n);
  a.v_plus_n = closed_loop_value(mdp, a.nstep.best);
  if (options.chunks) {
    a.have_chunks = true;
    a.chunk_support_gap = chunk_support_gap(mdp, instance.data, a.data_star.data, h);
    a.fixed_point = chunked_fixed_point(mdp, instance.data, h, options.max_chunks);
    a.v_plus_ac = chunk_policy_value(mdp, a.fixed_point.best);
    int tie_breaks = 0;
    for (const auto& [s, ties] : a.fixed_point.best) {
      if (ties.size() < 2 || a.v_plus_ac.exact_at(s)) continue;  // one value whatever the tie-break
      for (const auto& chunk : ties) {
        if (++tie_breaks > options.max_tie_breaks) break;
        auto choices = a.fixed_point.best;
        choices[s] = {chunk};
        auto value = chunk_policy_value(mdp, choices);
        a.v_plus_ac_by_tie[s].push_back(
            {chunk, {value.lo[static_cast<std::size_t>(s)], value.hi[static_cast<std::size_t>(s)]}});
      }
    }
    a.v_bullet = closed_loop_value(mdp, first_actions(a.fixed_point.best));
    a.v_star_ac = optimal_chunk_value(mdp, h, options.max_chunks * 50);
    a.local_variability = local_variability(mdp, instance.data, h, a.optimal.V);
    a.global_variability = global_variability(mdp, instance.data, h, a.optimal.V, options.max_chunks);
    a.open_loop_mix = open_loop_mix(mdp, instance.data, h);
    if (a.open_loop_mix.decomposable)
      a.olc_open_loop = open_loop_consistency(mdp, a.open_loop_mix.open_loop, h, {true, options.max_chunks});
  }
  a.shortcuts = stochastic_shortcuts(mdp, h, a.optimal.V, true);

  const S range = a.scale.range;
  auto factor = [&](const std::string& label) {
    auto it = options.bound_factor_for_tests.find(label);
    return it == options.bound_factor_for_tests.end() ? S(1) : S(it->second);
  };
  auto in_units = [&](const S& x) { return range == S(0) ? S(0) : x / range; };  // user units -> [0, 1] scale
  const auto star_support = support_states(a.data_star.data);
  const auto& V = a.optimal.V;
  auto gap_to_star = [&](const ExecutedValue<S>& e) {
    return [&](int s) { return ValueRange<S>{V[s] - e.hi[s], V[s] - e.lo[s]}; };
  };
  std::string star_words =
      "D* = " + a.data_star.source +
      (a.data_star_not_optimal ? " (NOT optimal: " + *a.data_star_not_optimal + ")" : " (optimal)");

  {  // thm:bcvbias
    TheoremRow<S> row{"thm:bcvbias", "|V_ac - Vhat_ac| <= gamma eps / ((1-gamma)(1-(1-eps)gamma^h)), D weakly eps-OLC"};
    row.hypotheses_hold = true;
    row.hypotheses = "D weakly eps_h-OLC with eps_h = " + to_text(a.olc.weak_eps);
    row.bound = range * bounds::bcvbias(gamma, h, a.olc.weak_eps) * factor(row.label);
    detail::evaluate_row(row, a.support, [&](int s) {
      S d1 = abs_value(a.v_ac.lo[s] - a.vhat_ac.at(s)), d2 = abs_value(a.v_ac.hi[s] - a.vhat_ac.at(s));
      S lo = std::min(d1, d2), hi = std::max(d1, d2);
      if (a.v_ac.lo[s] <= a.vhat_ac.at(s) && a.vhat_ac.at(s) <= a.v_ac.hi[s]) lo = S(0);
      return ValueRange<S>{lo, hi};
    });
    a.theorems.push_back(row);
  }
  {  // corollary:vb
    TheoremRow<S> row{"corollary:vb",
                      "V* - V~_ac <= gamma eps / ((1-gamma)(1-(1-eps)gamma^h)), D* optimal and weakly eps-OLC"};
    row.hypotheses_hold = !a.data_star_not_optimal;
    row.hypotheses = star_words + ", weakly eps_h-OLC with eps_h = " + to_text(a.olc_star.weak_eps);
    row.bound = range * bounds::corollary_vb(gamma, h, a.olc_star.weak_eps) * factor(row.label);
    detail::evaluate_row(row, star_support, gap_to_star(a.v_tilde_ac));
    a.theorems.push_back(row);
  }
  {  // thm:ddyn-con: a statement about eps_h itself, not about values (no rescaling).
    TheoremRow<S> row{"thm:ddyn-con", "eps-deterministic T: D weakly eps_h-OLC for eps_h >= 3 (1 - (1-eps)^(h-1))"};
    row.hypotheses_hold = true;
    row.hypotheses = "T is " + to_text(a.determinism.eps) + "-deterministic" +
                     (a.determinism.state >= 0 ? " (attained at " + mdp.state_names[a.determinism.state] + ", " +
                                                     mdp.action_names[a.determinism.action] + ")"
                                               : std::string());
    row.bound = bounds::ddyn_con(h, a.determinism.eps) * factor(row.label);
    detail::evaluate_row(row, {a.olc.weak_state}, [&](int) { return detail::point(a.olc.weak_eps); });
    row.note = "actual = the weak eps_h of D";
    a.theorems.push_back(row);
  }
  if (a.have_chunks) {
    const S eps = std::max(a.olc.strong_eps, a.olc_star.strong_eps);
    std::string hyp =
        "D strongly " + to_text(a.olc.strong_eps) + "-OLC, D* strongly " + to_text(a.olc_star.strong_eps) +
        "-OLC (eps_h = " + to_text(eps) + "), " + star_words + ", supp(D) " +
        (a.chunk_support_gap ? "does NOT contain supp(D*): " + *a.chunk_support_gap : "contains supp(D*)");
    bool hold = !a.chunk_support_gap;
    {
      TheoremRow<S> row{"thm:suboptact",
                        "V* - V+_ac <= eps gamma/(1-gamma) [2/(1-(1-2eps)gamma^h) + 1/(1-(1-eps)gamma^h)]"};
      row.hypotheses_hold = hold;
      row.hypotheses = hyp;
      row.bound = range * bounds::suboptact(gamma, h, eps) * factor(row.label);
      detail::evaluate_row(row, star_support, gap_to_star(a.v_plus_ac));
      a.theorems.push_back(row);
    }
    {
      TheoremRow<S> row{"thm:suboptdqc", "V* - V-bullet <= (bound of thm:suboptact) / (1 - gamma)"};
      row.hypotheses_hold = hold;
      row.hypotheses = hyp;
      // reports/errata.md (thm:suboptdqc): false when closed-loop execution
      // leaves the data; the corrected statement asks that it never does.
      row.hypotheses_hold = hold && a.v_bullet.uncovered.empty();
      if (!a.v_bullet.uncovered.empty())
        row.hypotheses +=
            "; closed-loop execution reaches states the data never covers (the corrected statement "
            "excludes this, see reports/errata.md)";
      row.bound = range * bounds::suboptdqc(gamma, h, eps) * factor(row.label);
      detail::evaluate_row(row, star_support, gap_to_star(a.v_bullet));
      a.theorems.push_back(row);
    }
    {
      TheoremRow<S> row{"thm:compare", "V+_ac - Vhat+_n >= delta_n / (1 - gamma^n) - (bound of thm:suboptact)"};
      row.lower_bound = true;
      // reports/errata.md (thm:compare): the stated hypotheses (D strongly
      // OLC, state supports) are not enough; the corrected statement takes
      // thm:suboptact's (D and D* strongly eps-OLC, chunk supports).
      row.hypotheses_hold = n > 1 && hold;
      row.hypotheses = hyp + ", D delta_n-sub-optimal with delta_n = " + to_text(a.suboptimality.delta) +
                       " (n = " + std::to_string(n) + (n > 1 ? ")" : "; def:suboptdata needs n > 1)");
      row.bound = (range * bounds::compare(gamma, h, n, eps, in_units(a.suboptimality.delta))) * factor(row.label);
      std::vector<int> in_scope;
      for (int s : star_support)
        if (a.nstep.V.count(s)) in_scope.push_back(s);
      detail::evaluate_row(row, in_scope, [&](int s) {
        return ValueRange<S>{a.v_plus_ac.lo[s] - a.nstep.V.at(s), a.v_plus_ac.hi[s] - a.nstep.V.at(s)};
      });
      a.theorems.push_back(row);
    }
    {  // thm:optvar, corrected (reports/errata.md): the printed min(thL, thG)
       // term is false, and the proof needs D* to cover where pi-bullet and
       // D's segments go. D* is D's components flagged optimal.
      TheoremRow<S> row{"thm:optvar",
                        "V* - V-bullet <= (thL + thG)/((1-gamma)(1-gamma^h)) (corrected; as printed, "
                        "thL/(1-gamma) + (thG + gamma^h min(thL, thG))/((1-gamma)(1-gamma^h)), it is false)"};
      DataDistribution<S> flagged;
      flagged.json_path = instance.data.json_path;
      for (const auto& c : instance.data.components)
        if (c.optimal && c.weight != S(0)) flagged.components.push_back(c);
      auto not_optimal = flagged.components.empty() ? std::optional<std::string>("D has no component flagged optimal")
                                                    : not_optimal_witness(mdp, flagged, h, a.optimal);
      std::optional<int> outside;
      if (!flagged.components.empty())
        outside = star_coverage_gap(mdp, instance.data, flagged, h, first_actions(a.fixed_point.best));
      row.hypotheses_hold = !not_optimal && !outside;
      row.hypotheses = "theta_L = " + to_text(a.local_variability.theta) +
                       " (every component), theta_G = " + to_text(a.global_variability.theta) +
                       ", D* = the components flagged optimal" +
                       (not_optimal ? " (" + *not_optimal + ")" : std::string(" (optimal)")) +
                       (outside ? ", but pi-bullet or D's segments reach '" + mdp.state_names[*outside] +
                                      "', which is not a start state of D* (the coverage the proof needs)"
                                : std::string());
      row.bound = range *
                  bounds::optvar_corrected(gamma, h, in_units(a.local_variability.theta),
                                           in_units(a.global_variability.theta)) *
                  factor(row.label);
      row.note =
          "the bound as printed: " + to_text(range * bounds::optvar(gamma, h, in_units(a.local_variability.theta),
                                                                    in_units(a.global_variability.theta)));
      if (flagged.components.empty()) {
        row.note = "no component flagged optimal: the theorem's decomposition has no D*";
      } else {
        detail::evaluate_row(row, support_states(flagged), gap_to_star(a.v_bullet));
      }
      a.theorems.push_back(row);
    }
    {  // thm:ssf-bound: D = beta D* + (1 - beta) D°.
      TheoremRow<S> row{
          "thm:ssf-bound",
          "V* - V-bullet <= alpha/((1-gamma)^2 (1-gamma^h (1-alpha))) + theta gamma^h/((1-gamma)(1-gamma^h))"};
      const auto& mix = a.open_loop_mix;
      std::optional<std::string> problem;
      if (!mix.decomposable)
        problem = mix.not_decomposable;
      else if (mix.star.components.empty())
        problem = std::string("no component flagged optimal");
      else if (mix.open_loop.components.empty())
        problem = std::string("no component flagged open_loop");
      else if (auto w = not_optimal_witness(mdp, mix.star, h, a.optimal))
        problem = "D* not optimal: " + *w;
      else if (a.olc_open_loop.strong_eps != S(0))
        problem = "D° is not strongly open-loop consistent (strong eps " + to_text(a.olc_open_loop.strong_eps) + ")";
      row.hypotheses_hold = !problem;
      row.hypotheses = "alpha = " + to_text(mix.alpha) +
                       ", free of theta_h-stochastic shortcuts with theta_h = " + to_text(a.shortcuts.theta) +
                       (problem ? "; " + *problem : std::string("; D = beta D* + (1-beta) D°"));
      row.bound = (range * bounds::ssf_bound(gamma, h, mix.alpha, in_units(a.shortcuts.theta))) * factor(row.label);
      if (mix.star.components.empty())
        row.note = "no D* component";
      else
        detail::evaluate_row(row, support_states(mix.star), gap_to_star(a.v_bullet));
      a.theorems.push_back(row);
    }
    {  // thm:lottery (tightness): under weak OLC alone V* - V+_ac can reach gamma c/(1-gamma), c < 1/2.
      TheoremRow<S> row{"thm:lottery",
                        "weak OLC alone: V* - V+_ac = V*_ac - V+_ac = gamma c / (1 - gamma) is attainable, c < 1/2"};
      row.informational = true;
      row.hypotheses_hold = !a.chunk_support_gap;
      row.hypotheses = "D weakly " + to_text(a.olc.weak_eps) + "-OLC, supp(D) " +
                       (a.chunk_support_gap ? "does NOT contain supp(D*)" : "contains supp(D*)");
      row.bound = S(0);
      detail::evaluate_row(row, star_support, gap_to_star(a.v_plus_ac));
      row.holds = true;
      if (row.witness >= 0 && gamma != S(0)) {
        row.bound = row.actual.hi;
        row.note = "attained c = (1 - gamma) (V* - V+_ac) / (gamma * range) = " +
                   to_text(in_units(row.actual.hi) * (S(1) - gamma) / gamma) +
                   "; V*_ac - V+_ac = " + to_text(a.v_star_ac.V[row.witness] - a.v_plus_ac.hi[row.witness]);
      }
      a.theorems.push_back(row);
    }
    {  // prop:comparetight (tightness): V+_ac - V+_n = delta~_n/(1-gamma) - sigma, V* = V+_ac on supp(D*).
      TheoremRow<S> row{"prop:comparetight",
                        "V+_ac - V+_n = delta~_n / (1 - gamma) - sigma is attainable, with V* = V+_ac"};
      row.informational = true;
      row.hypotheses_hold = true;
      row.hypotheses = "D delta~_n-optimal with delta~_n = " + to_text(a.suboptimality.delta_tilde) +
                       " (n = " + std::to_string(n) + ")";
      row.bound = range * bounds::comparetight(gamma, in_units(a.suboptimality.delta_tilde), S(0));
      detail::evaluate_row(row, star_support, [&](int s) {
        return ValueRange<S>{a.v_plus_ac.lo[s] - a.v_plus_n.hi[s], a.v_plus_ac.hi[s] - a.v_plus_n.lo[s]};
      });
      row.holds = true;
      row.note = "bound column = delta~_n / (1 - gamma); sigma = bound - actual";
      a.theorems.push_back(row);
    }
    {
      TheoremRow<S> row{"corollary:vb (V*_ac)", "V* - V*_ac <= V* - V~_ac (the first inequality of corollary:vb)"};
      row.hypotheses_hold = !a.data_star_not_optimal;
      row.hypotheses = star_words;
      // Bound per state: V* - V~_ac; reported as the slack-free comparison at the worst state.
      row.evaluated = true;
      row.bound = S(0);
      bool first = true;
      for (int s : star_support) {
        S excess =
            (V[s] - a.v_star_ac.V[s]) - (V[s] - a.v_tilde_ac.hi[s]);  // <= 0 when it holds for every continuation
        if (first || excess > row.actual.hi) row.actual = {excess, excess}, row.witness = s;
        first = false;
      }
      row.note = "actual = (V* - V*_ac) - (V* - V~_ac) at the worst state; the result says it is <= 0";
      row.holds = !(row.hypotheses_hold && !first && row.actual.lo > S(0));
      if (!first) a.theorems.push_back(row);
    }
  }
  return a;
}

}  // namespace olc
