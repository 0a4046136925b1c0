// Seeded random instances in exact rationals, for property tests and sweeps
// over random instances (the same generator for both).
#pragma once

#include <algorithm>
#include <optional>
#include <random>
#include <string>

#include "mdp/data.hpp"

namespace olc::random {

struct RandomInstanceOptions {
  int min_states = 2, max_states = 5;
  int min_actions = 2, max_actions = 3;
  int min_h = 2, max_h = 4;
  int max_components = 3;
  int denominator = 6;  // probabilities are multiples of 1/denominator
  bool allow_open_loop = true;
  std::optional<Rational> gamma;  // else k/20, k drawn in 0..19 (drawn either way: the rest of the draw is the same)
};

// A random distribution over `support` with probabilities k/denominator.
inline std::vector<std::pair<int, Rational>> random_distribution(std::mt19937_64& rng, std::vector<int> support,
                                                                 int denominator) {
  std::shuffle(support.begin(), support.end(), rng);
  // At most `denominator` outcomes, each with probability >= 1/denominator.
  std::uniform_int_distribution<std::size_t> size(1, std::min(support.size(), static_cast<std::size_t>(denominator)));
  support.resize(size(rng));
  std::vector<int> counts(support.size(), 1);
  int left = denominator - static_cast<int>(support.size());
  std::uniform_int_distribution<std::size_t> pick(0, support.size() - 1);
  for (; left > 0; --left) ++counts[pick(rng)];
  std::vector<std::pair<int, Rational>> out;
  for (std::size_t i = 0; i < support.size(); ++i) out.push_back({support[i], Rational(counts[i], denominator)});
  return out;
}

inline std::vector<int> range(int n) {
  std::vector<int> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = i;
  return out;
}

// Every action available everywhere; the data starts in every state, so its
// support is closed. Behaviour: stationary, step-indexed or open-loop.
inline Instance<Rational> random_instance(std::uint64_t seed, const RandomInstanceOptions& o = {}) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int S = uniform(o.min_states, o.max_states), A = uniform(o.min_actions, o.max_actions);
  std::vector<std::string> states, actions;
  // std::string(1, c) += ...: GCC 12 warns falsely (-Wrestrict) on "s" + std::string&&.
  for (int s = 0; s < S; ++s) states.push_back(std::string(1, 's') += std::to_string(s));
  for (int a = 0; a < A; ++a) actions.push_back(std::string(1, 'a') += std::to_string(a));
  Instance<Rational> instance;
  instance.h = uniform(o.min_h, o.max_h);
  instance.n = instance.h;
  const Rational drawn_gamma(uniform(0, 19), 20);
  instance.mdp = make_mdp<Rational>(states, actions, o.gamma ? *o.gamma : drawn_gamma);
  for (int s = 0; s < S; ++s)
    for (int a = 0; a < A; ++a) {
      for (const auto& [t, p] : random_distribution(rng, range(S), o.denominator))
        set_transition(instance.mdp, s, a, t, p);
      set_reward(instance.mdp, s, a, Rational(uniform(0, 4), 4));
    }
  const int components = uniform(1, o.max_components);
  for (int i = 0; i < components; ++i) {
    Component<Rational> c;
    c.name = "random " + std::to_string(i);
    c.json_path = "data.components[" + std::to_string(i) + "]";
    c.weight = Rational(1, components);
    for (int s = 0; s < S; ++s) c.start[s] = Rational(1, S);
    int kind = uniform(0, o.allow_open_loop ? 2 : 1);
    if (kind == 2) {
      OpenLoopBehaviour<Rational> b;
      b.chunks_at.resize(static_cast<std::size_t>(S));
      for (int s = 0; s < S; ++s) {
        int count = uniform(1, 3);
        for (int j = 0; j < count; ++j) {
          std::vector<int> chunk;
          for (int k = 0; k < instance.segment_length(); ++k) chunk.push_back(uniform(0, A - 1));
          b.chunks_at[static_cast<std::size_t>(s)].push_back({chunk, Rational(1, count)});
        }
      }
      c.open_loop = true;
      c.behaviour = std::move(b);
    } else {
      MarkovBehaviour<Rational> b;
      int steps = kind == 0 ? 1 : uniform(2, std::max(2, instance.h));
      for (int k = 0; k < steps; ++k) {
        StepPolicy<Rational> p;
        p.at_state.resize(static_cast<std::size_t>(S));
        for (int s = 0; s < S; ++s)
          for (const auto& [a, q] : random_distribution(rng, range(A), o.denominator))
            p.at_state[static_cast<std::size_t>(s)].push_back({a, q});
        b.steps.push_back(std::move(p));
      }
      c.behaviour = std::move(b);
    }
    instance.data.components.push_back(std::move(c));
  }
  return instance;
}

}  // namespace olc::random
