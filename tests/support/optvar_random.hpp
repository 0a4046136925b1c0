// Random instances for thm:optvar: a random MDP and data (mdp/random_instances.hpp)
// with a D* component added: a stationary optimal policy (random mixture of
// the greedy actions at each state), flagged optimal.
#pragma once

#include <random>

#include "mdp/random_instances.hpp"
#include "solvers/optimal.hpp"

namespace olc::test {

// Replaces (or adds, as component 0) D*: optimal at every state, starting
// everywhere when `everywhere`, else at a random nonempty subset.
inline void set_random_star(Instance<Rational>& instance, std::mt19937_64& rng, bool everywhere,
                            const Rational& share) {
  auto& comps = instance.data.components;
  if (!comps.empty() && comps[0].optimal) comps.erase(comps.begin());
  const auto& mdp = instance.mdp;
  auto opt = optimal_values(mdp);
  const int n = mdp.num_states();
  Component<Rational> c;
  c.name = "D* (optimal)";
  c.json_path = "data.components[0]";
  c.optimal = true;
  std::vector<int> starts = random::range(n);
  if (!everywhere) {
    std::shuffle(starts.begin(), starts.end(), rng);
    starts.resize(std::uniform_int_distribution<std::size_t>(1, starts.size())(rng));
  }
  for (int s : starts) c.start[s] = Rational(1, static_cast<int>(starts.size()));
  MarkovBehaviour<Rational> b;
  b.steps.resize(1);
  b.steps[0].at_state.resize(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s)
    for (const auto& [a, q] : random::random_distribution(rng, opt.greedy[static_cast<std::size_t>(s)], 4))
      b.steps[0].at_state[static_cast<std::size_t>(s)].push_back({a, q});
  c.behaviour = std::move(b);
  Rational others(0);
  for (const auto& d : comps) others += d.weight;
  for (auto& d : comps) d.weight = d.weight / others * (1 - share);
  c.weight = share;
  comps.insert(comps.begin(), std::move(c));
  for (std::size_t i = 0; i < comps.size(); ++i) comps[i].json_path = "data.components[" + std::to_string(i) + "]";
}

inline Instance<Rational> optvar_random_instance(std::uint64_t seed, bool everywhere) {
  random::RandomInstanceOptions o;
  o.max_components = 3;
  o.denominator = 6;  // >= max_states: random_distribution needs it (sums exceed 1 otherwise)
  auto instance = random::random_instance(seed, o);
  std::mt19937_64 rng(seed * 7919 + 1);
  set_random_star(instance, rng, everywhere, Rational(std::uniform_int_distribution<int>(1, 3)(rng), 4));
  return instance;
}

}  // namespace olc::test
