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
OpenLoopMix<S> open_loop_mix(const Mdp<S>& mdp, const DataDistribution<S>& data, int h);

// Compiled once per scalar in properties/open_loop_mix.cpp.
#define OLC_OPEN_LOOP_MIX_INSTANTIATIONS(PREFIX, S) \
  PREFIX template OpenLoopMix<S> open_loop_mix<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int h);
OLC_FOR_EACH_SCALAR(OLC_OPEN_LOOP_MIX_INSTANTIATIONS, extern)

}  // namespace olc
