// Instance generators and a local search for the bound suites of
// thm:bcvbias, corollary:vb and thm:ddyn-con: random instances steered
// towards the hypotheses and towards the worst case, perturbations of any
// instance (every internal parameter independently), and a hill-climb on
// actual/bound.
#pragma once

#include <functional>
#include <optional>
#include <random>

#include "mdp/validate.hpp"
#include "support/random_instances.hpp"

namespace olc::test {

inline Rational random_grid(std::mt19937_64& rng, int denominator) {
  return Rational(std::uniform_int_distribution<int>(0, denominator)(rng), denominator);
}

// T <- (1 - e) delta_f + e T: every row keeps its own successors and gains a
// designated most likely one, so T is e'-deterministic with e' <= e.
inline void make_near_deterministic(Instance<Rational>& instance, std::mt19937_64& rng, const Rational& e) {
  auto& mdp = instance.mdp;
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a) {
      auto& row = mdp.transitions[mdp.index(s, a)];
      if (row.empty()) continue;
      int f = std::uniform_int_distribution<int>(0, mdp.num_states() - 1)(rng);
      for (auto& t : row) t.probability *= e;
      set_transition(mdp, s, a, f, 1 - e);
    }
}

// Rewards that pay for doing what the data's first-step policy does at each
// state (1) and nothing otherwise (0), or the reverse: the pattern of
// proof:bcvbiastight, where replaying actions blind loses exactly the reward.
inline void align_rewards_with_data(Instance<Rational>& instance, bool reverse) {
  auto& mdp = instance.mdp;
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a) set_reward(mdp, s, a, Rational(reverse ? 1 : 0));
  for (const auto& c : instance.data.components)
    if (const auto* b = std::get_if<MarkovBehaviour<Rational>>(&c.behaviour))
      for (int s = 0; s < mdp.num_states(); ++s) {
        const auto& row = b->steps[0].at_state[static_cast<std::size_t>(s)];
        if (row.empty()) continue;
        auto best = std::max_element(row.begin(), row.end(), [](auto& x, auto& y) { return x.second < y.second; });
        set_reward(mdp, s, best->first, Rational(reverse ? 0 : 1));
      }
}

// Seeded instances for the bound suites: 2-6 states, 2-3 actions, h 2-4,
// stationary, step-indexed, open-loop and mixed behaviour (mdp/random_instances.hpp),
// then by seed: as generated, near-deterministic T (small eps_h), rewards in
// {0, 1}, or rewards aligned with the data (the worst case of thm:bcvbias).
inline Instance<Rational> steered_instance(std::uint64_t seed) {
  RandomInstanceOptions options;
  options.max_states = 6;
  auto instance = random_instance(seed, options);
  std::mt19937_64 rng(seed * 7919 + 17);
  switch (seed % 5) {
    case 0:
      break;
    case 1:
      make_near_deterministic(instance, rng, Rational(std::uniform_int_distribution<int>(0, 6)(rng), 20));
      break;
    case 2:
      for (auto& r : instance.mdp.rewards) r = Rational(std::uniform_int_distribution<int>(0, 1)(rng));
      break;
    case 3:
      make_near_deterministic(instance, rng, Rational(std::uniform_int_distribution<int>(1, 10)(rng), 20));
      align_rewards_with_data(instance, rng() % 2);
      break;
    default:
      align_rewards_with_data(instance, rng() % 2);
      break;
  }
  return instance;
}

// Moves mass between two entries (or onto a new key) of a distribution of
// k/denominator steps; keeps it a distribution.
template <class Key>
void nudge_distribution(std::vector<std::pair<Key, Rational>>& row, const std::vector<Key>& keys,
                        std::mt19937_64& rng) {
  if (row.empty()) return;
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  std::size_t from = pick(row.size());
  Key to = keys[pick(keys.size())];
  Rational amount = row[from].second * Rational(static_cast<long>(1 + pick(4)), 4);
  row[from].second -= amount;
  bool found = false;
  for (auto& [k, p] : row)
    if (k == to) p += amount, found = true;
  if (!found) row.push_back({to, amount});
  row.erase(std::remove_if(row.begin(), row.end(), [](const auto& e) { return e.second == 0; }), row.end());
}

// One random change of one internal parameter: a transition row of one
// (s, a) (or of every action at s, which keeps ties between actions), one
// reward in [0, 1], one policy entry of one component and step, or gamma.
inline Instance<Rational> mutate(Instance<Rational> instance, std::mt19937_64& rng) {
  auto& mdp = instance.mdp;
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  std::vector<int> states = range(mdp.num_states()), actions = range(mdp.num_actions());
  auto nudge_row = [&](int s, int a, std::mt19937_64& r) {
    auto& row = mdp.transitions[mdp.index(s, a)];
    std::vector<std::pair<int, Rational>> d;
    for (const auto& t : row) d.push_back({t.next, t.probability});
    nudge_distribution(d, states, r);
    row.clear();
    for (const auto& [x, p] : d) row.push_back({x, p});
  };
  int kind = pick(6);
  int s = pick(mdp.num_states()), a = pick(mdp.num_actions());
  if (kind <= 1) {
    if (mdp.available(s, a)) nudge_row(s, a, rng);
  } else if (kind == 2) {
    std::uint64_t seed = rng();
    for (int b = 0; b < mdp.num_actions(); ++b)
      if (mdp.available(s, b)) {
        std::mt19937_64 same(seed);  // the same change for every action
        nudge_row(s, b, same);
      }
  } else if (kind == 3) {
    if (mdp.available(s, a)) set_reward(mdp, s, a, random_grid(rng, 8));
  } else if (kind == 4) {
    auto& c =
        instance.data.components[static_cast<std::size_t>(pick(static_cast<int>(instance.data.components.size())))];
    if (auto* b = std::get_if<MarkovBehaviour<Rational>>(&c.behaviour)) {
      auto& step = b->steps[static_cast<std::size_t>(pick(static_cast<int>(b->steps.size())))];
      std::vector<int> available;
      for (int x : actions)
        if (mdp.available(s, x)) available.push_back(x);
      nudge_distribution(step.at_state[static_cast<std::size_t>(s)], available, rng);
    } else if (auto* o = std::get_if<OpenLoopBehaviour<Rational>>(&c.behaviour)) {
      auto& chunks = o->chunks_at[static_cast<std::size_t>(s)];
      if (!chunks.empty()) {
        auto& chunk = chunks[static_cast<std::size_t>(pick(static_cast<int>(chunks.size())))];
        chunk.actions[static_cast<std::size_t>(pick(static_cast<int>(chunk.actions.size())))] = a;
      }
    }
  } else {
    Rational g = mdp.gamma + Rational(pick(2) ? 1 : -1, 20);
    if (g >= 0 && g < 1) mdp.gamma = g;
  }
  return instance;
}

// D* <- the data restricted to V*'s greedy actions (renormalised; a state
// left with none plays its first greedy action): keeps "collected by an
// optimal policy" after the MDP has changed. Markov components only.
inline void restrict_to_greedy(Instance<Rational>& instance, const std::vector<std::vector<int>>& greedy) {
  for (auto& c : instance.data.components) {
    auto* b = std::get_if<MarkovBehaviour<Rational>>(&c.behaviour);
    if (!b) continue;
    for (auto& step : b->steps)
      for (std::size_t s = 0; s < step.at_state.size(); ++s) {
        auto& row = step.at_state[s];
        if (row.empty()) continue;
        const auto& g = greedy[s];
        ActionDistribution<Rational> kept;
        Rational total(0);
        for (const auto& [a, p] : row)
          if (std::find(g.begin(), g.end(), a) != g.end()) kept.push_back({a, p}), total += p;
        if (kept.empty()) {
          row = {{g.front(), Rational(1)}};
        } else {
          for (auto& [a, p] : kept) p /= total;
          row = std::move(kept);
        }
      }
  }
}

// Hill-climbing on an objective (actual/bound; nullopt = out of scope or
// invalid): from `start`, `steps` mutations, each kept when it does not
// lower the objective. Returns the best objective and its instance.
struct ClimbResult {
  double best = 0;
  Instance<Rational> instance;
  int evaluated = 0, in_scope = 0;
};

inline ClimbResult hill_climb(const Instance<Rational>& start,
                              const std::function<std::optional<double>(Instance<Rational>&)>& objective, int steps,
                              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  ClimbResult out{0, start, 0, 0};
  auto evaluate = [&](Instance<Rational>& instance) -> std::optional<double> {
    ++out.evaluated;
    try {
      auto v = objective(instance);
      if (v) ++out.in_scope;
      return v;
    } catch (const InputError&) {
      return std::nullopt;  // e.g. a mutation opened the data support
    }
  };
  Instance<Rational> current = start;
  auto first = evaluate(current);
  out.best = first ? *first : 0;
  double current_value = out.best;
  for (int i = 0; i < steps; ++i) {
    auto candidate = mutate(current, rng);
    auto v = evaluate(candidate);
    if (!v || *v < current_value) continue;
    current = std::move(candidate);
    current_value = *v;
    if (current_value >= out.best) out.best = current_value, out.instance = current;
  }
  return out;
}

}  // namespace olc::test
