// What the chunked-critic suites (thm:suboptact, thm:suboptdqc, thm:compare)
// compute beside the result modules: the chunks D supports from a state, the
// suites' own delta_n (def:suboptdata, a reference for
// properties/suboptimality.hpp) and the nominal value of a stationary chunk.
// The hypotheses themselves are the modules' (properties/results/): a suite
// runs compute_facts on the instance, with D* as its data_star, and reads
// results::<label>_hypotheses.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "mdp/chunk_tree.hpp"
#include "properties/analysis.hpp"
#include "solvers/chunk_values.hpp"
#include "solvers/optimal.hpp"

namespace olc::test::chunked {

template <class S>
std::set<std::vector<int>> supported_chunks(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h) {
  std::set<std::vector<int>> out;
  for_each_supported_chunk(mdp, data, start, h, [&](const ChunkLeaf<S>& leaf) { out.insert(leaf.actions); });
  return out;
}

// The instance the result modules read: `instance` with D* as its data_star.
template <class S>
Instance<S> with_star(Instance<S> instance, const DataDistribution<S>& star) {
  instance.data_star = star;
  return instance;
}

// compute_facts on `instance` (which must outlive the analysis), with every
// quantity the chunked results' hypotheses and the suites' gaps read (V+_ac
// and V-bullet are the analysis's, not computed again): a missing one (a
// quantity that does not exist on the instance) fails the suite instead of
// reading defaults.
template <class S>
Analysis<S> chunked_facts(const Instance<S>& instance) {
  auto a = compute_facts(instance);
  if (auto missing = a.missing({"olc", "olc_star", "chunk_support", "Vhat+_ac", "V+_ac", "V-bullet"}))
    throw std::runtime_error("not evaluated: " + *missing);
  return a;
}

// Every hypothesis of a module's list certainly holds; one hypothesis does.
template <class Hypotheses>
bool hold(const Hypotheses& h) {
  return all_hold(h.list()) == Truth::yes;
}

template <class S>
bool holds(const Hypothesis<S>& h) {
  return h.holds == Truth::yes;
}

// delta_n of def:suboptdata: min over (s_t, a_t) in supp(P_D(s_t, a_t)) of
// Q*(s_t, a_t) - E_D[R_{t:t+n} + gamma^n V*(s_{t+n}) | s_t, a_t], from
// data_marginals with first_action; test_thm_compare checks it against
// properties/suboptimality.hpp.
template <class S>
S delta_n(const Mdp<S>& mdp, const DataDistribution<S>& data, int n, const OptimalValues<S>& opt) {
  const S gn = power(mdp.gamma, n);
  std::optional<S> best;
  for (int s : support_states(data)) {
    auto first = data_marginals(mdp, data, s, 1);
    for (const auto& [xa, q] : first.state_action[0]) {
      if (q == S(0)) continue;
      auto joint = data_marginals(mdp, data, s, n, xa.second);
      S value(0), discount(1);
      for (int k = 0; k < n; ++k) {
        for (const auto& [ya, p] : joint.state_action[static_cast<std::size_t>(k)])
          value += discount * p * mdp.reward(ya.first, ya.second);
        discount *= mdp.gamma;
      }
      for (const auto& [y, p] : joint.state[static_cast<std::size_t>(n)])
        value += gn * p * opt.V[static_cast<std::size_t>(y)];
      S loss = opt.Q[mdp.index(s, xa.second)] - value / q;
      if (!best || loss < *best) best = loss;
    }
  }
  return best ? *best : S(0);
}

// The nominal value of always playing chunk `e` at `s` (every other state
// keeping its Vhat+_ac): (R + gamma^h sum_{x != s} P(x) Vhat+(x)) / (1 - gamma^h P(s)).
template <class S>
S stationary_nominal(const ChunkEntry<S>& e, int s, const std::map<int, S>& vhat) {
  S rest = e.nominal.reward, self(0);
  for (const auto& [x, p] : e.nominal.next) {
    if (x == s)
      self += p;
    else
      rest += e.nominal.discount * p * vhat.at(x);
  }
  return rest / (S(1) - e.nominal.discount * self);
}

}  // namespace olc::test::chunked
