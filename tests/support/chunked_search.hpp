// Local search for the chunked-critic property suites: mutate a steered
// random instance (one T row, one reward, one behaviour row), re-derive D*
// from the new Q*, and hill-climb on a score (actual / bound).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "support/chunked_random.hpp"

namespace olc::test::chunked {

// D*'s policy re-derived where the greedy set changed: equal split over the
// greedy actions there.
inline void refresh_star(SteeredInstance& x) {
  x.opt = optimal_values(x.instance.mdp);
  auto fix = [&](Component<Rational>& c) {
    auto& b = std::get<MarkovBehaviour<Rational>>(c.behaviour);
    auto& rows = b.steps[0].at_state;
    for (std::size_t s = 0; s < rows.size(); ++s) {
      const auto& g = x.opt.greedy[s];
      bool ok = !rows[s].empty();
      for (const auto& [a, q] : rows[s]) ok = ok && std::find(g.begin(), g.end(), a) != g.end();
      if (ok) continue;
      rows[s].clear();
      for (int a : g) rows[s].push_back({a, Rational(1, static_cast<int>(g.size()))});
    }
  };
  for (auto& c : x.star.components) fix(c);
  for (auto& c : x.instance.data.components)
    if (c.optimal) fix(c);
  x.instance.data_star = x.star;
}

// Moves 1/den of probability from one entry of a distribution to another
// (possibly new) key; drops entries that reach 0.
template <class Row, class Key>
bool shift_mass(Row& row, std::mt19937_64& rng, const std::vector<Key>& keys, int den, Key* chosen_from = nullptr) {
  if (row.empty()) return false;
  auto& from = row[std::uniform_int_distribution<std::size_t>(0, row.size() - 1)(rng)];
  Key to = keys[std::uniform_int_distribution<std::size_t>(0, keys.size() - 1)(rng)];
  Rational step(1, den);
  if (from.first == to) return false;
  if (from.second < step) step = from.second;
  if (chosen_from) *chosen_from = from.first;
  from.second -= step;
  bool found = false;
  for (auto& e : row)
    if (e.first == to) e.second += step, found = true;
  if (!found) row.push_back({to, step});
  row.erase(std::remove_if(row.begin(), row.end(), [](const auto& e) { return e.second == 0; }), row.end());
  return true;
}

inline SteeredInstance mutate(const SteeredInstance& x, std::mt19937_64& rng, int den = 12) {
  SteeredInstance y = x;
  auto& mdp = y.instance.mdp;
  const int S = mdp.num_states(), A = mdp.num_actions();
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  const int kind = pick(3);
  if (kind == 0) {
    int s = pick(S), a = pick(A);
    std::vector<std::pair<int, Rational>> row;
    for (const auto& t : mdp.next(s, a)) row.push_back({t.next, t.probability});
    if (shift_mass(row, rng, detail::all(S), den)) {
      mdp.transitions[mdp.index(s, a)].clear();
      for (const auto& [t, p] : row) set_transition(mdp, s, a, t, p);
    }
  } else if (kind == 1) {
    int s = pick(S), a = pick(A);
    Rational r = mdp.reward(s, a) + Rational(pick(2) ? 1 : -1, 4);
    if (r >= 0 && r <= 1) set_reward(mdp, s, a, r);
  } else {
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < y.instance.data.components.size(); ++i)
      if (!y.instance.data.components[i].optimal) free.push_back(i);
    if (!free.empty()) {
      auto& c = y.instance.data.components[free[static_cast<std::size_t>(pick(static_cast<int>(free.size())))]];
      auto& b = std::get<MarkovBehaviour<Rational>>(c.behaviour);
      auto& step = b.steps[static_cast<std::size_t>(pick(static_cast<int>(b.steps.size())))];
      shift_mass(step.at_state[static_cast<std::size_t>(pick(S))], rng, detail::all(A), den);
    }
  }
  refresh_star(y);
  return y;
}

// Hill-climbing: `score` returns nullopt out of scope. Accepts ties (plateau
// moves). Returns the best instance and score.
inline std::pair<SteeredInstance, double> hill_climb(
    SteeredInstance x, const std::function<std::optional<double>(const SteeredInstance&)>& score, int steps,
    std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  double best = score(x).value_or(-1e300);
  for (int i = 0; i < steps; ++i) {
    auto y = mutate(x, rng);
    auto s = score(y);
    if (s && *s >= best) {
      best = *s;
      x = std::move(y);
    }
  }
  return {x, best};
}

// What a hill-climb test claims, asserted: from the best `climbs` in-scope
// instances of a scan of 150 seeds (at least that many in scope), each climb
// of `steps` mutations scores at least its start; the bound holds on every
// instance visited (`evaluate` asserts it), so the largest actual/bound ratio
// is at most 1; it is printed and recorded as the test property
// largest_ratio. `evaluate(instance, what)` returns .in_scope and .ratio.
template <class Evaluate>
void climb_on_ratio(const char* label, Evaluate evaluate, const SteeredOptions& options, int climbs = 3,
                    int steps = 80) {
  std::vector<std::pair<double, std::uint64_t>> scan;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    auto r = evaluate(steered_instance(seed, options), "scan seed " + std::to_string(seed));
    if (r.in_scope) scan.push_back({r.ratio, seed});
  }
  ASSERT_GE(scan.size(), static_cast<std::size_t>(climbs)) << label << ": in-scope starting points of 150 seeds";
  std::sort(scan.rbegin(), scan.rend());
  double best = -1e300;
  int in_scope = 0, evaluated = 0;
  for (int i = 0; i < climbs; ++i) {
    auto [x, score] = hill_climb(
        steered_instance(scan[static_cast<std::size_t>(i)].second, options),
        [&](const SteeredInstance& y) -> std::optional<double> {
          ++evaluated;
          auto r = evaluate(y, std::string(label) + " hill climb " + std::to_string(i));
          if (!r.in_scope) return std::nullopt;
          ++in_scope;
          return r.ratio;
        },
        steps, static_cast<std::uint64_t>(i) + 1);
    EXPECT_GE(score, scan[static_cast<std::size_t>(i)].first) << label << " climb " << i;
    best = std::max(best, score);
  }
  std::cout << "[" << label << "] hill-climbing: " << in_scope << " of " << evaluated
            << " instances visited in scope, largest ratio " << best << "\n";
  ::testing::Test::RecordProperty("largest_ratio", std::to_string(best));
  EXPECT_GE(in_scope, climbs * steps / 4) << label << ": climbs that leave the scope test little";
  EXPECT_LE(best, 1.0) << label;
}

}  // namespace olc::test::chunked
