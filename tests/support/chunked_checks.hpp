// Hypotheses of the chunked-critic results (thm:suboptact, thm:suboptdqc,
// thm:compare), computed by the kernel on an instance: strong OLC of D and
// D*, the chunk-support inclusion supp(P_D(s_t, a_{t:t+h})) >=
// supp(P_D*(s_t, a_{t:t+h})), optimality of D*, and delta_n (def:suboptdata).
#pragma once

#include <algorithm>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "mdp/chunk_tree.hpp"
#include "properties/data_star.hpp"
#include "properties/olc.hpp"
#include "solvers/chunk_values.hpp"
#include "solvers/optimal.hpp"

namespace olc::test::chunked {

template <class S>
std::set<std::vector<int>> supported_chunks(const Mdp<S>& mdp, const DataDistribution<S>& data, int start, int h) {
  std::set<std::vector<int>> out;
  for_each_supported_chunk(mdp, data, start, h, [&](const ChunkLeaf<S>& leaf) { out.insert(leaf.actions); });
  return out;
}

// The support inclusions and the optimality of D* are the product's own
// checks (properties/data_star.hpp), so tests, sweeps and olc_check agree.
using olc::chunk_support_gap;
using olc::state_support_gap;

// Every action D* plays within a segment of `length` steps is greedy w.r.t. Q*.
template <class S>
std::optional<std::string> not_optimal(const Mdp<S>& mdp, const DataDistribution<S>& star, int length,
                                       const OptimalValues<S>& opt) {
  return not_optimal_witness(mdp, star, length, opt);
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

template <class S>
struct Hypotheses {
  OlcResult<S> data_olc, star_olc;
  S eps{0};  // max of the two computed strong eps: the eps the theorems are applied with
  std::optional<std::string> chunk_gap, state_gap, star_not_optimal;
  bool in_scope_suboptact() const { return !chunk_gap && !star_not_optimal; }
};

template <class S>
Hypotheses<S> hypotheses(const Instance<S>& instance, const DataDistribution<S>& star, const OptimalValues<S>& opt) {
  Hypotheses<S> out;
  out.data_olc = open_loop_consistency(instance.mdp, instance.data, instance.h);
  out.star_olc = open_loop_consistency(instance.mdp, star, instance.h);
  out.eps = std::max(out.data_olc.strong_eps, out.star_olc.strong_eps);
  out.chunk_gap = chunk_support_gap(instance.mdp, instance.data, star, instance.h);
  out.state_gap = state_support_gap(instance.mdp, instance.data, star);
  out.star_not_optimal = not_optimal(instance.mdp, star, instance.segment_length(), opt);
  return out;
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
