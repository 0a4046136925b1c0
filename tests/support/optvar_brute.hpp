// Brute force for the variability and shortcut suites: every supported
// segment listed one by one (exponential; small instances only), so the
// dynamic programmes of properties/variability.hpp and shortcuts.hpp are
// checked against the definitions read literally.
#pragma once

#include <map>
#include <vector>

#include "mdp/distributions.hpp"

namespace olc::test {

struct BrutePath {
  std::vector<int> states, actions;
};

// Paths of `length` steps from `start` on which every step is T-possible and
// `allowed(k, state)` lists the actions allowed at step k.
template <class Allowed>
void brute_paths(const Mdp<Rational>& mdp, int start, int length, Allowed&& allowed, std::vector<BrutePath>& out) {
  BrutePath p{{start}, {}};
  auto dfs = [&](auto& self, int k) -> void {
    if (k == length) {
      out.push_back(p);
      return;
    }
    int x = p.states.back();
    for (int a : allowed(k, x)) {
      if (!mdp.available(x, a)) continue;
      for (const auto& t : mdp.next(x, a)) {
        if (t.probability == 0) continue;
        p.actions.push_back(a);
        p.states.push_back(t.next);
        self(self, k + 1);
        p.actions.pop_back();
        p.states.pop_back();
      }
    }
  };
  dfs(dfs, 0);
}

// The supported segments (first h steps) of one component from one start.
inline std::vector<BrutePath> brute_component_paths(const Mdp<Rational>& mdp, const Component<Rational>& c, int start,
                                                    int h) {
  std::vector<BrutePath> out;
  if (const auto* b = std::get_if<MarkovBehaviour<Rational>>(&c.behaviour)) {
    brute_paths(
        mdp, start, h,
        [&](int k, int x) {
          std::vector<int> as;
          for (const auto& [a, q] : b->at_step(k).at_state[static_cast<std::size_t>(x)])
            if (q != 0) as.push_back(a);
          return as;
        },
        out);
  } else if (const auto* o = std::get_if<OpenLoopBehaviour<Rational>>(&c.behaviour)) {
    for (const auto& chunk : o->chunks_at[static_cast<std::size_t>(start)]) {
      if (chunk.probability == 0) continue;
      brute_paths(
          mdp, start, h, [&](int k, int) { return std::vector<int>{chunk.actions[static_cast<std::size_t>(k)]}; }, out);
    }
  } else {
    const auto& e = std::get<EmpiricalBehaviour<Rational>>(c.behaviour);
    for (const auto& seg : e.segments)
      if (seg.weight != 0 && seg.states[0] == start)
        out.push_back(
            {{seg.states.begin(), seg.states.begin() + h + 1}, {seg.actions.begin(), seg.actions.begin() + h}});
  }
  return out;
}

inline Rational brute_value(const Mdp<Rational>& mdp, const BrutePath& p, const std::vector<Rational>& V,
                            const Rational& terminal_weight) {
  Rational v(0), d(1);
  for (std::size_t k = 0; k < p.actions.size(); ++k) {
    v += d * mdp.reward(p.states[k], p.actions[k]);
    d *= mdp.gamma;
  }
  return v + terminal_weight * V[static_cast<std::size_t>(p.states.back())];
}

// max - min of a set of values (0 when empty).
inline void widen(std::map<std::vector<int>, std::pair<Rational, Rational>>& groups, const std::vector<int>& key,
                  const Rational& v) {
  auto [it, inserted] = groups.try_emplace(key, v, v);
  if (!inserted) {
    if (v < it->second.first) it->second.first = v;
    if (v > it->second.second) it->second.second = v;
  }
}

inline Rational brute_local(const Mdp<Rational>& mdp, const DataDistribution<Rational>& data, int h,
                            const std::vector<Rational>& V) {
  Rational theta(0);
  const Rational gh = power(mdp.gamma, h);
  for (const auto& c : data.components)
    for (const auto& [s, p] : c.start) {
      if (c.weight * p == 0) continue;
      std::map<std::vector<int>, std::pair<Rational, Rational>> groups;
      for (const auto& path : brute_component_paths(mdp, c, s, h))
        widen(groups, {path.actions[0]}, brute_value(mdp, path, V, gh));
      for (const auto& [k, mm] : groups) theta = std::max(theta, mm.second - mm.first);
    }
  return theta;
}

inline Rational brute_global(const Mdp<Rational>& mdp, const DataDistribution<Rational>& data, int h,
                             const std::vector<Rational>& V) {
  Rational theta(0);
  const Rational gh = power(mdp.gamma, h);
  for (int s : support_states(data)) {
    std::map<std::vector<int>, std::pair<Rational, Rational>> groups;
    for (const auto& [i, lambda] : mixture_given_start(data, s))
      for (const auto& path : brute_component_paths(mdp, data.components[static_cast<std::size_t>(i)], s, h))
        widen(groups, path.actions, brute_value(mdp, path, V, gh));
    for (const auto& [k, mm] : groups) theta = std::max(theta, mm.second - mm.first);
  }
  return theta;
}

}  // namespace olc::test
