// Open-loop Data Mix (appendix:ssf): D is alpha-open-loop mixed if
//   P_D(. | s_t) = beta P_{D*}(. | s_t) + (1 - beta) P_{D°}(. | s_t)
// with D* collected by an optimal policy and D° strongly open-loop
// consistent, and (eq:ssf-bound-c2)
//   alpha_hat(s_t) := P_{D°}[a_{t:t+h} in supp(P_{D*}(a_{t:t+h} | s_t)) | s_t] <= alpha beta / ((1-alpha)(1-beta)).
// D* is D's components flagged `optimal`, D° those flagged `open_loop`; the
// share of D* given s_t is beta(s) = sum_{i in D*} w_i mu_i(s) / sum_j w_j mu_j(s).
// Solving eq:ssf-bound-c2 for alpha at one state gives the least
//   alpha(s) = (1 - beta) alpha_hat / (beta + (1 - beta) alpha_hat)
// (the bar-alpha of thm:ssfb-app); alpha = max_s alpha(s). The definition
// asks one beta for every s_t: D is alpha-open-loop mixed (with D* and D° the
// flagged components) only when beta(s) is the same at every s_t of
// supp(P_D(s_t)); `beta_low`/`beta_high` are its extremes, and the callers
// decide (in the floating modes within rounding) whether they are equal.
// Whether D* is optimal and D° strongly OLC is computed by the callers too.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "mdp/chunk_tree.hpp"

namespace olc {

template <class S>
struct OpenLoopMixAtState {
  S beta{0};       // P(D* | s_t)
  S alpha_hat{0};  // P_{D°}[chunk in supp(P_{D*}(chunk | s_t)) | s_t]
  S alpha{0};      // least alpha satisfying eq:ssf-bound-c2 at s_t
};

template <class S>
struct OpenLoopMix {
  bool decomposable = false;  // every component with weight is flagged optimal or open_loop, never both
  std::string not_decomposable;
  DataDistribution<S> star, open_loop;  // D*, D° (weights renormalised)
  std::map<int, OpenLoopMixAtState<S>> per_state;
  S alpha{0};
  int alpha_state = -1;
  bool beta_constant = true;  // beta(s) equal at every start state (exactly as computed)
  S beta{0};                  // beta at alpha_state (the constant beta when beta_constant)
  S beta_low{0}, beta_high{0};
  int beta_low_state = -1, beta_high_state = -1;
};

template <class S>
OpenLoopMix<S> open_loop_mix(const Mdp<S>& mdp, const DataDistribution<S>& data, int h) {
  OpenLoopMix<S> out;
  out.star.json_path = out.open_loop.json_path = data.json_path;
  out.decomposable = true;
  S star_total(0), open_total(0);
  for (const auto& c : data.components) {
    if (c.weight == S(0)) continue;
    if (c.optimal == c.open_loop) {
      out.decomposable = false;
      if (out.not_decomposable.empty())
        out.not_decomposable = "component '" + c.name + "' is " +
                               (c.optimal ? "flagged both optimal and open_loop" : "neither optimal nor open_loop");
      continue;
    }
    if (c.optimal)
      out.star.components.push_back(c), star_total += c.weight;
    else
      out.open_loop.components.push_back(c), open_total += c.weight;
  }
  for (auto& c : out.star.components) c.weight /= star_total;
  for (auto& c : out.open_loop.components) c.weight /= open_total;
  if (!out.decomposable) return out;
  auto star_starts = start_distribution(out.star);
  auto open_starts = start_distribution(out.open_loop);
  bool first = true;
  for (int s : support_states(data)) {
    OpenLoopMixAtState<S> at;
    S all(0), star(0);
    for (const auto& c : data.components) {
      auto it = c.start.find(s);
      if (it == c.start.end()) continue;
      all += c.weight * it->second;
      if (c.optimal) star += c.weight * it->second;
    }
    at.beta = star / all;
    if (star_starts.count(s) && open_starts.count(s)) {
      std::set<std::vector<int>> in_star;
      for_each_supported_chunk(mdp, out.star, s, h, [&](const ChunkLeaf<S>& leaf) { in_star.insert(leaf.actions); });
      for_each_supported_chunk(mdp, out.open_loop, s, h, [&](const ChunkLeaf<S>& leaf) {
        if (in_star.count(leaf.actions)) at.alpha_hat += leaf.probability;
      });
      const S q = (S(1) - at.beta) * at.alpha_hat;
      if (q != S(0)) at.alpha = q / (at.beta + q);
    }
    if (first)
      out.beta = at.beta;
    else if (at.beta != out.beta)
      out.beta_constant = false;
    if (first || at.beta < out.beta_low) out.beta_low = at.beta, out.beta_low_state = s;
    if (first || at.beta > out.beta_high) out.beta_high = at.beta, out.beta_high_state = s;
    if (out.alpha_state < 0 || at.alpha > out.alpha) out.alpha = at.alpha, out.alpha_state = s;
    first = false;
    out.per_state.emplace(s, at);
  }
  if (out.alpha_state >= 0) out.beta = out.per_state.at(out.alpha_state).beta;
  return out;
}

}  // namespace olc
