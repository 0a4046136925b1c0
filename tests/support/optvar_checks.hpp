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

using bounds::optvar_corrected;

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
