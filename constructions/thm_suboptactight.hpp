// thm:suboptactight (proof:suboptactight, fig:suboptact-example): the
// (2h+4)-state, 3-action MDP X0, X1, X~1, C, X2..X_{h-1}, Y1, Y~1,
// Y2..Y_{h-1}, Z, G. The first action at X0 picks the top (a = 0) or the
// bottom (a = 1) branch; Z (reward 0) and G (reward 1) absorb; a = 2 sends
// every state but G to Z with reward 0. D = (1 - varrho) D_top + varrho
// D_bottom, D_top = (1 - varsigma) pi1_top + varsigma pi2_top, D_bottom =
// (1 - vartheta) pi1_bottom + vartheta pi2_bottom; D* from an optimal policy.
//
// Errata (reports/errata/thm_suboptactight.md; tests in
// tests/constructions/test_thm_suboptactight.cpp):
//  E1 "T(Y0 | Y_{h-1})": Y0 is never defined; the chain returns to X0 (as the
//     figure draws it), and X_h = Y_h = X0 (for h = 2, X1 and Y1 lead to X0).
//  E2 As written no optimal D* is strongly eps-OLC: an optimal policy must play
//     1 at C and 0 at X1 (X1's a = 1 leads to Z), so the chunk (0,1,0..) of D*
//     sees s_{t+1} = C or X~1 only, TV 1 - 2 eps from T(.|X0, 0). Reading: the
//     a = 1 rows of X1 and X~1 are swapped (X1 -1-> X2 with r = 1, X~1 -1-> Z
//     with r = 0), so X1 is indifferent and D* plays 0/1 there with 1/2 each.
//     pi2_top plays 1 at X~1 and 2 at C ("pi2(C~)": C~ does not exist), with
//     delta_G = 1/2: the diamond chunk then ties the star chunk in nominal
//     value (no strictly lower value is possible once D* covers it).
//  E3 pi2_bottom must say what it does at G (reached with probability c1 after
//     a = 1) and at Z: it plays 1, so G adds to the triangle chunk, and the
//     mixing ratio that makes P_D(X0 | s_t, triangle) = 1 - eps - c1 is
//     vartheta = c1 / ((1 - delta_Z)(eps + c1)) (< 1 exactly because c4 > c1).
//  E4 One lap of the Y chain loses delta at steps 1..h-1, i.e.
//     delta (gamma - gamma^h)/(1 - gamma), not delta gamma/(1 - gamma): the
//     chain's reward is 1 - d with d = delta / (1 - gamma^{h-1}), which is a
//     reward in [0, 1] only on part of the stated range; beyond it d is clipped
//     to 1 (and, optionally, the rest of the lap's deficit is taken at X0's
//     a = 1 reward), and the closed form is not attained.
//  Policies are completed where the text is silent: every policy plays 0 in
//  the X chain, 1 in the Y chain, and (top: 0, bottom: 1) at Z and G. All
//  components start uniformly on {X0, G, Z} (the data reaches those at t+h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mdp/data.hpp"

namespace olc::constructions {

struct SuboptactTightParameters {
  int h = 2;
  // Build the top branch, pi2_top and D* exactly as written (E2 not applied):
  // used to show that D* then fails strong OLC.
  bool as_written_top = false;
  // The mixing ratio vartheta as written (E3 not applied).
  bool as_written_vartheta = false;
  // Y-chain reward 1 - delta with delta of eq:delta-def (E4 not applied).
  bool as_written_delta = false;
  // E4: take the part of the lap deficit that the Y chain cannot hold (d > 1)
  // at r(X0, a = 1) instead, extending the range where the closed form holds.
  bool deficit_at_x0 = false;
};

// Overrides of the construction's internal quantities (left empty: the
// proof's formulas), to perturb the construction independently of them.
template <class S>
struct SuboptactTightInternals {
  std::optional<S> delta_G, varsigma, delta_Z, vartheta, y_deficit, x0_deficit;
  std::optional<S> star_split;  // D*'s probability of a = 1 at X1 (1/2)
};

// State indices of the construction (for tests).
struct SuboptactTightStates {
  int h;
  int x(int i) const { return (i == 0 || i == h) ? 0 : (i == 1 ? 1 : i + 2); }
  int x_tilde() const { return 2; }
  int c() const { return 3; }
  int y(int i) const { return i == h ? 0 : (i == 1 ? h + 2 : h + 2 + i); }
  int y_tilde() const { return h + 3; }
  int z() const { return 2 * h + 2; }
  int g() const { return 2 * h + 3; }
  int count() const { return 2 * h + 4; }
};

// The paper's delta (eq:delta-def).
template <class S>
S suboptactight_delta(const S& gamma, int h, const S& eps, const S& c1, const S& c2) {
  const S one(1), gh = power(gamma, h);
  return (S(2) * eps * gamma - c2) / ((one - eps - c1) * gamma) * (one - (one - eps - c1) * gh) /
         (one - (one - S(2) * eps) * gh);
}

// E4: the per-step deficit on the Y chain that one lap needs, unclipped:
// d (gamma - gamma^h) = delta gamma.
template <class S>
S suboptactight_y_deficit(const S& gamma, int h, const S& eps, const S& c1, const S& c2) {
  return suboptactight_delta(gamma, h, eps, c1, c2) * gamma / (gamma - power(gamma, h));
}

// Requires h >= 2, gamma in (0, 1), eps in (0, 1/5), c1 in (0, eps/2),
// c2 in (0, 2 eps gamma), c3 in (0, eps/2) (used by as_written_top only),
// c4 in (c1, eps), varrho in (0, 1).
template <class S>
Instance<S> thm_suboptactight(const SuboptactTightParameters& p, const S& gamma, const S& eps, const S& c1, const S& c2,
                              const S& c3, const S& c4, const S& varrho,
                              const SuboptactTightInternals<S>& internals = {}) {
  const int h = p.h;
  const SuboptactTightStates st{h};
  const S one(1), zero(0), two(2), half = one / two;
  std::vector<std::string> names(static_cast<std::size_t>(st.count()));
  names[0] = "X0";
  names[1] = "X1";
  names[2] = "X~1";
  names[3] = "C";
  for (int i = 2; i < h; ++i) names[static_cast<std::size_t>(st.x(i))] = "X" + std::to_string(i);
  names[static_cast<std::size_t>(st.y(1))] = "Y1";
  names[static_cast<std::size_t>(st.y_tilde())] = "Y~1";
  for (int i = 2; i < h; ++i) names[static_cast<std::size_t>(st.y(i))] = "Y" + std::to_string(i);
  names[static_cast<std::size_t>(st.z())] = "Z";
  names[static_cast<std::size_t>(st.g())] = "G";

  Instance<S> instance;
  instance.h = h;
  instance.n = h;
  auto& mdp = instance.mdp = make_mdp<S>(names, {"0", "1", "2"}, gamma);
  const int X0 = 0, X1 = st.x(1), XT = st.x_tilde(), C = st.c(), Y1 = st.y(1), YT = st.y_tilde(), Z = st.z(),
            G = st.g();

  // E4: the reward deficit of the Y chain (and of X0's a = 1).
  const S delta = suboptactight_delta(gamma, h, eps, c1, c2);
  S d = p.as_written_delta ? delta : suboptactight_y_deficit(gamma, h, eps, c1, c2);
  S d0 = zero;
  if (d > one) {
    // The lap deficit delta gamma/(1-gamma) (times 1 - eps - c1) that the chain
    // cannot hold goes to X0's a = 1 step when asked to, clipped at 1.
    if (p.deficit_at_x0) {
      d0 = (one - eps - c1) * (d - one) * (gamma - power(gamma, h)) / (one - gamma);
      if (d0 > one) d0 = one;
    }
    d = one;
  }
  if (internals.y_deficit) d = *internals.y_deficit;
  if (internals.x0_deficit) d0 = *internals.x0_deficit;

  // Step 1 (MDP description), with E1 and E2.
  for (int a = 0; a < 3; ++a) {
    set_transition(mdp, Z, a, Z, one);
    set_transition(mdp, G, a, G, one);
    set_reward(mdp, G, a, one);
  }
  for (int s = 0; s < st.count(); ++s)
    if (s != G && s != Z) set_transition(mdp, s, 2, Z, one);  // r(s, 2) = 0
  set_transition(mdp, X0, 0, X1, one - two * eps);
  set_transition(mdp, X0, 0, XT, eps);
  set_transition(mdp, X0, 0, C, eps);
  set_reward(mdp, X0, 0, one);
  set_transition(mdp, X0, 1, Y1, one - eps - c1);
  set_transition(mdp, X0, 1, YT, eps);
  set_transition(mdp, X0, 1, G, c1);
  set_reward(mdp, X0, 1, one - d0);
  // Top branch.
  set_transition(mdp, X1, 0, st.x(2), one);
  set_reward(mdp, X1, 0, one);
  set_transition(mdp, XT, 0, G, one);
  set_reward(mdp, XT, 0, one);
  if (p.as_written_top) {
    set_transition(mdp, X1, 1, Z, one);  // r = 0
    set_transition(mdp, XT, 1, st.x(2), one);
    set_reward(mdp, XT, 1, one);
  } else {
    set_transition(mdp, X1, 1, st.x(2), one);  // E2: X1 indifferent
    set_reward(mdp, X1, 1, one);
    set_transition(mdp, XT, 1, Z, one);  // r = 0
  }
  set_transition(mdp, C, 1, st.x(2), one);
  set_reward(mdp, C, 1, one);
  set_transition(mdp, C, 0, Z, one);  // r = 0
  for (int i = 2; i < h; ++i)
    for (int a = 0; a < 2; ++a) {
      set_transition(mdp, st.x(i), a, st.x(i + 1), one);
      set_reward(mdp, st.x(i), a, one);
    }
  // Bottom branch.
  set_transition(mdp, Y1, 1, st.y(2), one);
  set_reward(mdp, Y1, 1, one - d);
  set_transition(mdp, Y1, 0, Z, one);
  set_transition(mdp, YT, 0, st.y(2), one);
  set_reward(mdp, YT, 0, one - d);
  set_transition(mdp, YT, 1, Z, one);
  for (int i = 2; i < h; ++i)
    for (int a = 0; a < 2; ++a) {
      set_transition(mdp, st.y(i), a, st.y(i + 1), one);
      set_reward(mdp, st.y(i), a, one - d);
    }

  // Mixing ratios (steps 3 and 6).
  S delta_G = p.as_written_top ? eps * (one - two * eps - two * c3) / ((eps + c3) * (one - two * eps)) : half;
  if (internals.delta_G) delta_G = *internals.delta_G;
  S varsigma = one / (two * (one - delta_G) + one);
  if (internals.varsigma) varsigma = *internals.varsigma;
  S delta_Z = eps * (one - eps - c4) / ((eps + c4) * (one - eps - c1));
  if (internals.delta_Z) delta_Z = *internals.delta_Z;
  S vartheta = p.as_written_vartheta ? c1 / (c1 + (one - delta_Z) * (eps + c1)) : c1 / ((one - delta_Z) * (eps + c1));
  if (internals.vartheta) vartheta = *internals.vartheta;

  auto policy = [&](std::vector<std::pair<int, ActionDistribution<S>>> rows, int chain_action_x, int chain_action_y) {
    MarkovBehaviour<S> b;
    b.steps.resize(1);
    auto& at = b.steps[0].at_state;
    at.resize(static_cast<std::size_t>(st.count()));
    for (int i = 2; i < h; ++i) {
      at[static_cast<std::size_t>(st.x(i))] = {{chain_action_x, one}};
      at[static_cast<std::size_t>(st.y(i))] = {{chain_action_y, one}};
    }
    for (auto& [s, row] : rows) {
      ActionDistribution<S> kept;
      for (const auto& [a, q] : row)
        if (q != zero) kept.push_back({a, q});
      at[static_cast<std::size_t>(s)] = std::move(kept);
    }
    return b;
  };
  auto det = [&](int a) { return ActionDistribution<S>{{a, one}}; };
  StateDistribution<S> starts{{X0, one / S(3)}, {G, one / S(3)}, {Z, one / S(3)}};
  int index = 0;
  auto add = [&](DataDistribution<S>& data, const std::string& name, const S& weight, MarkovBehaviour<S> b,
                 const StateDistribution<S>& start, const std::string& path) {
    Component<S> c;
    c.name = name;
    c.json_path = path + ".components[" + std::to_string(index++) + "]";
    c.weight = weight;
    c.start = start;
    c.behaviour = std::move(b);
    data.components.push_back(std::move(c));
  };
  // Step 3: pi1_top plays 0 at X0, C, Z and 2 at X1, X~1; pi2_top plays 0 at
  // X0, 0/1 with 1 - delta_G / delta_G at X1, 1 at X~1 and (E2) 2 at C.
  add(instance.data, "pi1_top", (one - varrho) * (one - varsigma),
      policy({{X0, det(0)}, {X1, det(2)}, {XT, det(2)}, {C, det(0)}, {Z, det(0)}, {G, det(0)}}, 0, 1), starts, "data");
  add(instance.data, "pi2_top", (one - varrho) * varsigma,
      policy({{X0, det(0)},
              {X1, {{0, one - delta_G}, {1, delta_G}}},
              {XT, det(1)},
              {C, det(p.as_written_top ? 1 : 2)},
              {Z, det(0)},
              {G, det(0)}},
             0, 1),
      starts, "data");
  // Step 6: pi1_bottom plays 1 at X0, G, Z and 2 at Y1, Y~1; pi2_bottom plays
  // 1 at X0, 0/1 with delta_Z / 1 - delta_Z at Y1, 0 at Y~1, 1 on the chain
  // and (E3) 1 at G and Z.
  add(instance.data, "pi1_bottom", varrho * (one - vartheta),
      policy({{X0, det(1)}, {Y1, det(2)}, {YT, det(2)}, {G, det(1)}, {Z, det(1)}}, 0, 1), starts, "data");
  add(instance.data, "pi2_bottom", varrho * vartheta,
      policy({{X0, det(1)}, {Y1, {{0, delta_Z}, {1, one - delta_Z}}}, {YT, det(0)}, {G, det(1)}, {Z, det(1)}}, 0, 1),
      starts, "data");

  // Step 2: D* from an optimal policy, started where it returns (X0, G).
  // As written pi*(X1) = 0; E2: X1 splits 1/2 : 1/2 between 0 and 1.
  S split = p.as_written_top ? zero : half;
  if (internals.star_split) split = *internals.star_split;
  DataDistribution<S> star;
  star.json_path = "data_star";
  index = 0;
  add(star, "pi*", one,
      policy({{X0, det(0)}, {X1, {{0, one - split}, {1, split}}}, {XT, det(0)}, {C, det(1)}, {G, det(0)}}, 0, 1),
      {{X0, half}, {G, half}}, "data_star");
  star.components[0].optimal = true;
  instance.data_star = std::move(star);
  return instance;
}

}  // namespace olc::constructions
