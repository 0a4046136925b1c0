// thm:optvar and thm:ssf-bound measured on one instance: every hypothesis
// computed by the kernel, V*, V-bullet (interval over free choices and ties),
// V+_ac, and the closed forms. Shared by the tightness suite and the property
// suites.
#pragma once

#include <deque>
#include <optional>
#include <set>
#include <string>

#include "mdp/validate.hpp"
#include "properties/bounds.hpp"
#include "properties/data_star.hpp"
#include "properties/olc.hpp"
#include "properties/open_loop_mix.hpp"
#include "properties/shortcuts.hpp"
#include "properties/variability.hpp"
#include "solvers/chunk_values.hpp"

namespace olc::test {

inline bool rewards_in_unit(const Mdp<Rational>& mdp) {
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a)
      if (mdp.available(s, a) && (mdp.reward(s, a) < 0 || mdp.reward(s, a) > 1)) return false;
  return true;
}

// D's components flagged optimal, renormalised (D* of thm:optvar).
inline DataDistribution<Rational> flagged_star(const DataDistribution<Rational>& data) {
  DataDistribution<Rational> star;
  star.json_path = data.json_path;
  Rational total(0);
  for (const auto& c : data.components)
    if (c.optimal) star.components.push_back(c), total += c.weight;
  for (auto& c : star.components) c.weight /= total;
  return star;
}

// The coverage that the proof of thm:optvar uses without stating it
// (reports/errata/thm_optvar.md): starting from supp(P_D*(s_t)), every state
// pi-bullet can step to (any action where it is free, every tie) and every
// s_{t+h} of D's segments stays inside supp(P_D*(s_t)). Returns the first
// state outside, or nullopt.
inline std::optional<int> star_coverage_gap(const Mdp<Rational>& mdp, const DataDistribution<Rational>& data,
                                            const DataDistribution<Rational>& star, int h,
                                            const std::map<int, std::vector<int>>& bullet) {
  auto star_starts = start_distribution(star);
  auto data_starts = start_distribution(data);
  std::set<int> seen;
  std::deque<int> queue;
  for (const auto& [s, p] : star_starts) seen.insert(s), queue.push_back(s);
  while (!queue.empty()) {
    int s = queue.front();
    queue.pop_front();
    if (!star_starts.count(s)) return s;
    std::vector<int> next;
    auto it = bullet.find(s);
    for (int a = 0; a < mdp.num_actions(); ++a) {
      if (!mdp.available(s, a)) continue;
      if (it != bullet.end() && std::find(it->second.begin(), it->second.end(), a) == it->second.end()) continue;
      for (const auto& t : mdp.next(s, a)) next.push_back(t.next);
    }
    if (data_starts.count(s)) {
      const auto marginals = data_marginals(mdp, data, s, h);
      for (const auto& [x, q] : marginals.state[static_cast<std::size_t>(h)])
        if (q != 0) next.push_back(x);
    }
    for (int x : next)
      if (seen.insert(x).second) queue.push_back(x);
  }
  return std::nullopt;
}

struct OptvarMeasure {
  bool rewards_unit = false;
  std::optional<std::string> star_not_optimal;
  std::vector<int> star_support;
  Rational theta_local, theta_global;
  LocalVariability<Rational> local;
  GlobalVariability<Rational> global;
  OptimalValues<Rational> opt;
  ChunkedFixedPoint<Rational> fp;
  ExecutedValue<Rational> bullet, plus;
  std::optional<int> coverage_gap;  // nullopt: the coverage above holds
  Rational stated, corrected;       // bounds::optvar and (thL + thG)/((1-gamma)(1-gamma^h))
  // Worst state of supp(P_D*(s_t)) for V* - V-bullet.lo, and that gap.
  int worst = -1;
  Rational worst_gap{0};
};

inline Rational optvar_corrected(const Rational& gamma, int h, const Rational& thL, const Rational& thG) {
  return (thL + thG) / ((1 - gamma) * (1 - power(gamma, h)));
}

inline OptvarMeasure measure_optvar(const Instance<Rational>& instance) {
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  OptvarMeasure m;
  m.rewards_unit = rewards_in_unit(mdp);
  check_support_closed(mdp, instance.data, h);
  m.opt = optimal_values(mdp);
  auto star = flagged_star(instance.data);
  m.star_not_optimal = not_optimal_witness(mdp, star, h, m.opt);
  m.star_support = support_states(star);
  m.local = local_variability(mdp, instance.data, h, m.opt.V);
  m.global = global_variability(mdp, instance.data, h, m.opt.V);
  m.theta_local = m.local.theta;
  m.theta_global = m.global.theta;
  m.fp = chunked_fixed_point(mdp, instance.data, h);
  auto firsts = first_actions(m.fp.best);
  m.bullet = closed_loop_value(mdp, firsts);
  m.plus = chunk_policy_value(mdp, m.fp.best);
  m.coverage_gap = star_coverage_gap(mdp, instance.data, star, h, firsts);
  m.stated = bounds::optvar(mdp.gamma, h, m.theta_local, m.theta_global);
  m.corrected = optvar_corrected(mdp.gamma, h, m.theta_local, m.theta_global);
  for (int s : m.star_support) {
    Rational g = m.opt.V[static_cast<std::size_t>(s)] - m.bullet.lo[static_cast<std::size_t>(s)];
    if (m.worst < 0 || g > m.worst_gap) m.worst = s, m.worst_gap = g;
  }
  return m;
}

}  // namespace olc::test
