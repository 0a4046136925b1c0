// What the sweeps need around the kernel: the random instance families that
// meet a result's hypotheses by design, and one support check that
// properties/data_star.hpp does not have. Each hypothesis is computed on the
// instance by the result's module (properties/results/), never assumed and
// never assembled here: a sweep runs compute_facts on the instance and reads
// <label>_hypotheses and the panel's row.
#pragma once

#include <algorithm>
#include <set>
#include <string>

#include "mdp/chunk_tree.hpp"
#include "mdp/random_instances.hpp"
#include "properties/analysis.hpp"
#include "properties/data_star.hpp"
#include "solvers/optimal.hpp"

namespace olc::reports {

// A hypothesis certainly holds (the sweeps are exact: never undecided), and
// every hypothesis of a result's list does.
inline bool holds(const Hypothesis<Rational>& h) { return h.holds == Truth::yes; }

template <class Hypotheses>
bool hypotheses_hold(const Hypotheses& h) {
  return all_hold(h.list()) == Truth::yes;
}

// The constant a hypothesis computes (eps_h, theta, alpha, delta_n, ...).
inline const Rational& constant(const Hypothesis<Rational>& h) { return h.constant.value(); }

// The paper's r in [0, 1]: every closed form assumes it.
inline bool rewards_in_unit_interval(const Mdp<Rational>& mdp) {
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a)
      if (mdp.available(s, a) && (mdp.reward(s, a) < 0 || mdp.reward(s, a) > 1)) return false;
  return true;
}

// D*: a stationary optimal policy, uniform over every greedy action, started
// uniformly from every state (so supp(P_D*(s_t)) is every state and closed).
inline Component<Rational> optimal_component(const Mdp<Rational>& mdp, const OptimalValues<Rational>& opt) {
  Component<Rational> c;
  c.name = "optimal policy (uniform over greedy actions)";
  c.json_path = "data_star.components[0]";
  c.weight = 1;
  c.optimal = true;
  MarkovBehaviour<Rational> b;
  b.steps.resize(1);
  b.steps[0].at_state.resize(static_cast<std::size_t>(mdp.num_states()));
  for (int s = 0; s < mdp.num_states(); ++s) {
    c.start[s] = Rational(1, mdp.num_states());
    const auto& greedy = opt.greedy[static_cast<std::size_t>(s)];
    for (int a : greedy)
      b.steps[0].at_state[static_cast<std::size_t>(s)].push_back({a, Rational(1, static_cast<int>(greedy.size()))});
  }
  c.behaviour = std::move(b);
  return c;
}

inline DataDistribution<Rational> single(Component<Rational> c) {
  DataDistribution<Rational> d;
  d.json_path = "data_star";
  d.components.push_back(std::move(c));
  return d;
}

// D = w* D* + (1 - w*) D_random (the random components keep their relative weights).
inline DataDistribution<Rational> mix_with(const DataDistribution<Rational>& random_data,
                                           const Component<Rational>& star, const Rational& weight_star) {
  DataDistribution<Rational> d;
  if (weight_star != 0) {
    d.components.push_back(star);
    d.components.back().weight = weight_star;
    d.components.back().json_path = "data.components[0]";
  }
  if (weight_star != 1)
    for (const auto& c : random_data.components) {
      d.components.push_back(c);
      d.components.back().weight = c.weight * (1 - weight_star);
      d.components.back().json_path = "data.components[" + std::to_string(d.components.size() - 1) + "]";
    }
  return d;
}

// supp(P_D(s_t, a_t)) contains supp(P_D*(s_t, a_t)) (prop:comparetight).
inline bool pair_support_contains(const Mdp<Rational>& mdp, const DataDistribution<Rational>& data,
                                  const DataDistribution<Rational>& star) {
  auto pairs = [&](const DataDistribution<Rational>& d) {
    std::set<std::pair<int, int>> out;
    for (int s : support_states(d)) {
      auto first = data_marginals(mdp, d, s, 1);  // kept alive: the loop reads into it
      for (const auto& [xa, p] : first.state_action[0])
        if (p != 0) out.insert({s, xa.second});
    }
    return out;
  };
  auto big = pairs(data), small = pairs(star);
  return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

}  // namespace olc::reports
