// The closed forms of the paper's results, one function per label. All
// assume rewards in [0, 1]; callers with other rewards rescale (see
// reward_range) and multiply the bound back.
#pragma once

#include <algorithm>

#include "mdp/scalar.hpp"

namespace olc::bounds {

// thm:bcvbias (and corollary:vb): |V_ac - Vhat_ac| <= gamma eps / ((1-gamma)(1-(1-eps)gamma^h)).
template <class S>
S bcvbias(const S& gamma, int h, const S& eps) {
  return gamma * eps / ((S(1) - gamma) * (S(1) - (S(1) - eps) * power(gamma, h)));
}

// corollary:vb: V* - V*_ac <= V* - V~_ac <= the bound of thm:bcvbias.
template <class S>
S corollary_vb(const S& gamma, int h, const S& eps) {
  return bcvbias(gamma, h, eps);
}

// thm:lottery: the gap gamma c / (1 - gamma) that weak OLC alone allows.
template <class S>
S lottery(const S& gamma, const S& c) {
  return gamma * c / (S(1) - gamma);
}

// thm:suboptact: V* - V+_ac <= eps gamma/(1-gamma) [2/(1-(1-2eps)gamma^h) + 1/(1-(1-eps)gamma^h)].
template <class S>
S suboptact(const S& gamma, int h, const S& eps) {
  S gh = power(gamma, h);
  return eps * gamma / (S(1) - gamma) * (S(2) / (S(1) - (S(1) - S(2) * eps) * gh) + S(1) / (S(1) - (S(1) - eps) * gh));
}

// thm:suboptactight: (2 eps gamma - c2)/((1-gamma)(1-(1-2eps)gamma^h)) + eps gamma/((1-gamma)(1-(1-eps-c1)gamma^h)).
template <class S>
S suboptactight(const S& gamma, int h, const S& eps, const S& c1, const S& c2) {
  S gh = power(gamma, h);
  return (S(2) * eps * gamma - c2) / ((S(1) - gamma) * (S(1) - (S(1) - S(2) * eps) * gh)) +
         eps * gamma / ((S(1) - gamma) * (S(1) - (S(1) - eps - c1) * gh));
}

// thm:compare: V+_ac - Vhat+_n >= delta_n / (1 - gamma^n) - suboptact.
template <class S>
S compare(const S& gamma, int h, int n, const S& eps, const S& delta_n) {
  return delta_n / (S(1) - power(gamma, n)) - suboptact(gamma, h, eps);
}

// thm:suboptdqc: V* - V-bullet <= suboptact / (1 - gamma).
template <class S>
S suboptdqc(const S& gamma, int h, const S& eps) {
  return suboptact(gamma, h, eps) / (S(1) - gamma);
}

// thm:optvar: V* - V-bullet <= thL/(1-gamma) + (thG + gamma^h min(thL, thG))/((1-gamma)(1-gamma^h)).
template <class S>
S optvar(const S& gamma, int h, const S& theta_local, const S& theta_global) {
  S gh = power(gamma, h);
  return theta_local / (S(1) - gamma) +
         (theta_global + gh * std::min(theta_local, theta_global)) / ((S(1) - gamma) * (S(1) - gh));
}

// thm:optvar as corrected (reports/errata.md): the stated min(thL, thG) term
// is false; (thL + thG)/((1-gamma)(1-gamma^h)) holds and is tight (approached
// under coverage by constructions/thm_optvar_covered_loop.hpp).
template <class S>
S optvar_corrected(const S& gamma, int h, const S& theta_local, const S& theta_global) {
  return (theta_local + theta_global) / ((S(1) - gamma) * (S(1) - power(gamma, h)));
}

// thm:ddyn-con: eps-deterministic T gives weak eps_h-OLC for eps_h >= 3 (1 - (1-eps)^(h-1)).
template <class S>
S ddyn_con(int h, const S& eps) {
  return S(3) * (S(1) - power(S(1) - eps, h - 1));
}

// prop:comparetight: V+_ac - V+_n = delta~_n / (1 - gamma) - sigma.
template <class S>
S comparetight(const S& gamma, const S& delta_tilde_n, const S& sigma) {
  return delta_tilde_n / (S(1) - gamma) - sigma;
}

// thm:ssf-bound: V* - V-bullet <= alpha/((1-gamma)^2 (1-gamma^h (1-alpha))) + theta gamma^h/((1-gamma)(1-gamma^h)).
template <class S>
S ssf_bound(const S& gamma, int h, const S& alpha, const S& theta) {
  S gh = power(gamma, h);
  return alpha / ((S(1) - gamma) * (S(1) - gamma) * (S(1) - gh * (S(1) - alpha))) +
         theta * gh / ((S(1) - gamma) * (S(1) - gh));
}

}  // namespace olc::bounds
