// Seeded random instances steered into the scope of the chunked-critic
// results (thm:suboptact, thm:suboptdqc, thm:compare): D* is played by an
// optimal policy (a random split over the greedy actions Q* computes), and D
// mixes D* with other behaviour, so that supp(P_D(s_t, a_{t:t+h})) contains
// supp(P_D*(s_t, a_{t:t+h})) in most instances. Nothing is assumed: the suites
// compute every hypothesis and count the instances that meet them.
#pragma once

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "mdp/data.hpp"
#include "mdp/distributions.hpp"
#include "solvers/optimal.hpp"

namespace olc::test::chunked {

struct SteeredOptions {
  int min_states = 2, max_states = 5;
  int min_actions = 2, max_actions = 3;
  int min_h = 2, max_h = 4;
  int min_n = 2, max_n = 4;
  int denominator = 12;             // probabilities are multiples of 1/denominator
  double near_deterministic = 0.6;  // share of (s, a) rows with one successor of probability >= 1 - 2/denominator
  double star_in_data = 0.9;        // share of instances whose D contains D* as a component
  bool full_support = true;         // D and D* start everywhere; else on random subsets closed under the data
};

struct SteeredInstance {
  Instance<Rational> instance;
  DataDistribution<Rational> star;
  OptimalValues<Rational> opt;
};

namespace detail {

inline std::vector<std::pair<int, Rational>> split(std::mt19937_64& rng, std::vector<int> support, int denominator) {
  std::shuffle(support.begin(), support.end(), rng);
  std::uniform_int_distribution<std::size_t> size(1, support.size());
  support.resize(std::min<std::size_t>(size(rng), static_cast<std::size_t>(denominator)));
  std::vector<int> counts(support.size(), 1);
  std::uniform_int_distribution<std::size_t> pick(0, support.size() - 1);
  for (int left = denominator - static_cast<int>(support.size()); left > 0; --left) ++counts[pick(rng)];
  std::vector<std::pair<int, Rational>> out;
  for (std::size_t i = 0; i < support.size(); ++i) out.push_back({support[i], Rational(counts[i], denominator)});
  return out;
}

inline std::vector<int> all(int n) {
  std::vector<int> out(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = i;
  return out;
}

inline Component<Rational> markov_component(std::string name, Rational weight, StateDistribution<Rational> start,
                                            std::vector<StepPolicy<Rational>> steps) {
  Component<Rational> c;
  c.name = std::move(name);
  c.weight = std::move(weight);
  c.start = std::move(start);
  MarkovBehaviour<Rational> b;
  b.steps = std::move(steps);
  c.behaviour = std::move(b);
  return c;
}

inline StateDistribution<Rational> uniform_on(const std::vector<int>& states) {
  StateDistribution<Rational> out;
  for (int s : states) out[s] = Rational(1, static_cast<int>(states.size()));
  return out;
}

inline void number_components(DataDistribution<Rational>& d, const std::string& path) {
  d.json_path = path;
  for (std::size_t i = 0; i < d.components.size(); ++i)
    d.components[i].json_path = path + ".components[" + std::to_string(i) + "]";
}

}  // namespace detail

// An optimal stationary policy: at each state a random split over the greedy
// actions of Q*.
inline StepPolicy<Rational> optimal_policy(std::mt19937_64& rng, const OptimalValues<Rational>& opt, int denominator) {
  StepPolicy<Rational> p;
  p.at_state.resize(opt.greedy.size());
  for (std::size_t s = 0; s < opt.greedy.size(); ++s)
    for (const auto& [a, q] : detail::split(rng, opt.greedy[s], denominator)) p.at_state[s].push_back({a, q});
  return p;
}

inline StepPolicy<Rational> random_policy(std::mt19937_64& rng, const Mdp<Rational>& mdp, int denominator) {
  StepPolicy<Rational> p;
  p.at_state.resize(static_cast<std::size_t>(mdp.num_states()));
  for (int s = 0; s < mdp.num_states(); ++s)
    for (const auto& [a, q] : detail::split(rng, detail::all(mdp.num_actions()), denominator))
      p.at_state[static_cast<std::size_t>(s)].push_back({a, q});
  return p;
}

// The smallest set containing `seed` and every s_{t+L} the data reaches from it.
inline std::vector<int> closed_support(const Mdp<Rational>& mdp, DataDistribution<Rational> data, std::set<int> seed,
                                       int length) {
  for (bool grew = true; grew;) {
    grew = false;
    for (auto& c : data.components) c.start = detail::uniform_on({seed.begin(), seed.end()});
    for (int s : std::vector<int>(seed.begin(), seed.end())) {
      auto m = data_marginals(mdp, data, s, length);
      for (const auto& [x, p] : m.state[static_cast<std::size_t>(length)])
        if (p != 0 && seed.insert(x).second) grew = true;
    }
  }
  return {seed.begin(), seed.end()};
}

inline SteeredInstance steered_instance(std::uint64_t seed, const SteeredOptions& o = {}) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  auto chance = [&](double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; };
  const int S = uniform(o.min_states, o.max_states), A = uniform(o.min_actions, o.max_actions);
  std::vector<std::string> states, actions;
  for (int s = 0; s < S; ++s) states.push_back("s" + std::to_string(s));
  for (int a = 0; a < A; ++a) actions.push_back("a" + std::to_string(a));
  SteeredInstance out;
  auto& instance = out.instance;
  instance.h = uniform(o.min_h, o.max_h);
  instance.n = uniform(o.min_n, o.max_n);
  auto& mdp = instance.mdp = make_mdp<Rational>(states, actions, Rational(uniform(1, 19), 20));
  const int den = o.denominator;
  for (int s = 0; s < S; ++s)
    for (int a = 0; a < A; ++a) {
      if (chance(o.near_deterministic)) {
        // One main successor; 0, 1 or 2 parts in den elsewhere.
        int main = uniform(0, S - 1), leak = uniform(0, 2);
        set_transition(mdp, s, a, main, Rational(den - leak, den));
        for (int k = 0; k < leak; ++k) set_transition(mdp, s, a, uniform(0, S - 1), Rational(1, den));
      } else {
        for (const auto& [t, p] : detail::split(rng, detail::all(S), den)) set_transition(mdp, s, a, t, p);
      }
      set_reward(mdp, s, a, Rational(uniform(0, 4), 4));
    }
  out.opt = optimal_values(mdp);

  const int length = instance.segment_length();
  auto star_policy = optimal_policy(rng, out.opt, den);
  auto star_component = detail::markov_component("D*", Rational(1), {}, {star_policy});
  star_component.optimal = true;
  DataDistribution<Rational> data;
  const bool star_in_data = chance(o.star_in_data);
  const int others = uniform(1, 2);
  if (star_in_data) {
    auto c = star_component;
    c.weight = Rational(uniform(1, 3), 4);
    data.components.push_back(std::move(c));
  }
  for (int i = 0; i < others; ++i) {
    int kind = uniform(0, 2);
    std::vector<StepPolicy<Rational>> steps;
    if (kind == 0) {
      steps.push_back(random_policy(rng, mdp, den));
    } else if (kind == 1) {
      for (int k = 0, count = uniform(2, instance.h); k < count; ++k) steps.push_back(random_policy(rng, mdp, den));
    } else {
      // Optimal most of the way, random at one step of the segment.
      for (int k = 0; k < instance.h; ++k) steps.push_back(optimal_policy(rng, out.opt, den));
      steps[static_cast<std::size_t>(uniform(0, instance.h - 1))] = random_policy(rng, mdp, den);
    }
    data.components.push_back(
        detail::markov_component("behaviour " + std::to_string(i), Rational(uniform(1, 3), 4), {}, std::move(steps)));
  }
  std::vector<int> starts = detail::all(S);
  if (!o.full_support) {
    std::set<int> seed_set;
    for (int s = 0; s < S; ++s)
      if (chance(0.4)) seed_set.insert(s);
    if (seed_set.empty()) seed_set.insert(uniform(0, S - 1));
    starts = closed_support(mdp, data, seed_set, length);
  }
  for (auto& c : data.components) c.start = detail::uniform_on(starts);
  detail::number_components(data, "data");
  instance.data = std::move(data);
  // D* starts on (a random part of) supp(P_D(s_t)).
  std::vector<int> star_starts = starts;
  if (!o.full_support && starts.size() > 1) {
    std::shuffle(star_starts.begin(), star_starts.end(), rng);
    star_starts.resize(static_cast<std::size_t>(uniform(1, static_cast<int>(starts.size()))));
    std::sort(star_starts.begin(), star_starts.end());
  }
  star_component.start = detail::uniform_on(star_starts);
  out.star.components.push_back(std::move(star_component));
  detail::number_components(out.star, "data_star");
  instance.data_star = out.star;
  return out;
}

}  // namespace olc::test::chunked
