// thm:optvar measured on one instance: its hypotheses as the module computes
// them (properties/results/thm_optvar.hpp: D* = the components flagged
// optimal, assumption:data, D* optimal, the coverage of the correction,
// theta_L and theta_G), V*, V-bullet (interval over free choices and ties),
// V+_ac, and the closed forms. Shared by the tightness suite and the property
// suites.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "properties/analysis.hpp"
#include "properties/bounds.hpp"

namespace olc::test {

inline bool rewards_in_unit(const Mdp<Rational>& mdp) {
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a)
      if (mdp.available(s, a) && (mdp.reward(s, a) < 0 || mdp.reward(s, a) > 1)) return false;
  return true;
}

struct OptvarMeasure {
  bool rewards_unit = false;
  results::ThmOptvarHypotheses<Rational> hypotheses;
  std::vector<int> star_support;
  Rational theta_local, theta_global;
  LocalVariability<Rational> local;
  GlobalVariability<Rational> global;
  OptimalValues<Rational> opt;
  ChunkedFixedPoint<Rational> fp;
  ExecutedValue<Rational> bullet, plus;
  Rational stated, corrected;  // bounds::optvar and (thL + thG)/((1-gamma)(1-gamma^h))
  // Worst state of supp(P_D*(s_t)) for V* - V-bullet.lo, and that gap.
  int worst = -1;
  Rational worst_gap{0};
  bool star_optimal() const { return hypotheses.star_optimal.holds == Truth::yes; }
  bool covered() const { return hypotheses.coverage.holds == Truth::yes; }  // the coverage the proof needs
  // Every hypothesis of the corrected thm:optvar holds, and the rewards are in [0, 1].
  bool in_scope() const { return all_hold(hypotheses.list()) == Truth::yes && rewards_unit; }
};

using bounds::optvar_corrected;

inline OptvarMeasure measure_optvar(const Instance<Rational>& instance) {
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  const auto a = compute_facts(instance);
  if (auto missing = a.missing({"Vhat+_ac", "V+_ac", "V-bullet", "theta_G"}))
    throw std::runtime_error("measure_optvar: " + *missing);
  OptvarMeasure m;
  m.rewards_unit = rewards_in_unit(mdp);
  m.hypotheses = results::thm_optvar_hypotheses(a);
  m.opt = a.optimal;
  m.star_support = support_states(a.flagged);
  m.local = a.local_variability;
  m.global = a.global_variability;
  m.theta_local = *m.hypotheses.local_variability.constant;
  m.theta_global = *m.hypotheses.global_variability.constant;
  m.fp = a.fixed_point;
  m.bullet = a.v_bullet;
  m.plus = a.v_plus_ac;
  m.stated = bounds::optvar(mdp.gamma, h, m.theta_local, m.theta_global);
  m.corrected = optvar_corrected(mdp.gamma, h, m.theta_local, m.theta_global);
  for (int s : m.star_support) {
    Rational g = m.opt.V[static_cast<std::size_t>(s)] - m.bullet.lo[static_cast<std::size_t>(s)];
    if (m.worst < 0 || g > m.worst_gap) m.worst = s, m.worst_gap = g;
  }
  return m;
}

}  // namespace olc::test
