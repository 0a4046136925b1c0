// Random instances of every data representation, for the tests that compare
// the scalars and the panel: Markov (stationary, step-indexed), open-loop
// chunks, mixtures, explicit segments and episodes (written as olc-mdp/1 JSON
// and read back by the product's reader; their empirical next-state
// frequencies differ from T in general), a separate data_star (sometimes with
// a non-optimal action), and a flagged D* + D° mix (thm:optvar, thm:ssf-bound).
#pragma once

#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "mdp/json_io.hpp"
#include "mdp/random_instances.hpp"
#include "solvers/optimal.hpp"

namespace olc::test {

enum class Representation { stationary, step_indexed, open_loop, mixture, segments, episodes, data_star, flagged_mix };

inline const std::vector<Representation>& all_representations() {
  static const std::vector<Representation> all{
      Representation::stationary, Representation::step_indexed, Representation::open_loop, Representation::mixture,
      Representation::segments,   Representation::episodes,     Representation::data_star, Representation::flagged_mix};
  return all;
}

inline const char* representation_name(Representation r) {
  switch (r) {
    case Representation::stationary:
      return "stationary";
    case Representation::step_indexed:
      return "step_indexed";
    case Representation::open_loop:
      return "open_loop";
    case Representation::mixture:
      return "mixture";
    case Representation::segments:
      return "segments";
    case Representation::episodes:
      return "episodes";
    case Representation::data_star:
      return "data_star";
    default:
      return "flagged_mix";
  }
}

namespace detail {

// A path of `length` steps from `start`: actions uniform, next states uniform
// over T's support (so the recorded frequencies need not follow T).
inline void random_walk(std::mt19937_64& rng, const Mdp<Rational>& mdp, int start, int length, nlohmann::json& states,
                        nlohmann::json& actions) {
  int s = start;
  states.push_back(mdp.state_names[static_cast<std::size_t>(s)]);
  for (int k = 0; k < length; ++k) {
    int a = std::uniform_int_distribution<int>(0, mdp.num_actions() - 1)(rng);
    const auto& next = mdp.next(s, a);
    s = next[std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(rng)].next;
    actions.push_back(mdp.action_names[static_cast<std::size_t>(a)]);
    states.push_back(mdp.state_names[static_cast<std::size_t>(s)]);
  }
}

// The optimal policy, uniform over every greedy action, from `start`.
inline Component<Rational> greedy_component(const Mdp<Rational>& mdp, const OptimalValues<Rational>& opt,
                                            std::map<int, Rational> start, const std::string& path) {
  Component<Rational> c;
  c.name = "optimal";
  c.json_path = path;
  c.weight = 1;
  c.start = std::move(start);
  c.optimal = true;
  MarkovBehaviour<Rational> b;
  b.steps.resize(1);
  b.steps[0].at_state.resize(static_cast<std::size_t>(mdp.num_states()));
  for (int s = 0; s < mdp.num_states(); ++s) {
    const auto& g = opt.greedy[static_cast<std::size_t>(s)];
    for (int a : g)
      b.steps[0].at_state[static_cast<std::size_t>(s)].push_back({a, Rational(1, static_cast<int>(g.size()))});
  }
  c.behaviour = std::move(b);
  return c;
}

}  // namespace detail

// Throws InputError where the reader rejects what it generated (the caller
// counts those as out of scope).
inline Instance<Rational> random_instance_of(Representation kind, std::uint64_t seed,
                                             random::RandomInstanceOptions o = {}) {
  std::mt19937_64 rng(seed * 7919 + static_cast<std::uint64_t>(kind));
  o.max_h = std::min(o.max_h, 3);
  switch (kind) {
    case Representation::stationary:
    case Representation::step_indexed:
    case Representation::open_loop: {
      // One component of the asked kind: draw until the generator gives it.
      for (std::uint64_t attempt = 0;; ++attempt) {
        o.max_components = 1;
        auto instance = random::random_instance(seed * 1000 + attempt, o);
        const auto& b = instance.data.components[0].behaviour;
        bool markov = std::holds_alternative<MarkovBehaviour<Rational>>(b);
        std::size_t steps = markov ? std::get<MarkovBehaviour<Rational>>(b).steps.size() : 0;
        if ((kind == Representation::stationary && markov && steps == 1) ||
            (kind == Representation::step_indexed && markov && steps > 1) ||
            (kind == Representation::open_loop && !markov))
          return instance;
      }
    }
    case Representation::mixture:
      o.max_components = 3;
      return random::random_instance(seed, o);
    case Representation::segments:
    case Representation::episodes: {
      auto base = random::random_instance(seed, o);
      auto j = nlohmann::json::parse(write_instance_json(base));
      nlohmann::json list = nlohmann::json::array();
      const int L = base.segment_length();
      if (kind == Representation::segments) {
        for (int s = 0; s < base.mdp.num_states(); ++s)
          for (int i = 0, count = std::uniform_int_distribution<int>(1, 3)(rng); i < count; ++i) {
            nlohmann::json states = nlohmann::json::array(), actions = nlohmann::json::array();
            detail::random_walk(rng, base.mdp, s, L, states, actions);
            list.push_back(
                {{"states", states}, {"actions", actions}, {"weight", std::uniform_int_distribution<int>(1, 3)(rng)}});
          }
        j["data"] = {{"segments", list}};
      } else {
        for (int e = 0, count = std::uniform_int_distribution<int>(1, 3)(rng); e < count; ++e) {
          nlohmann::json states = nlohmann::json::array(), actions = nlohmann::json::array();
          detail::random_walk(rng, base.mdp, std::uniform_int_distribution<int>(0, base.mdp.num_states() - 1)(rng),
                              L + 4 * base.mdp.num_states(), states, actions);
          list.push_back({{"states", states}, {"actions", actions}});
        }
        j["data"] = {{"episodes", list}};
      }
      return read_instance_string(j.dump());
    }
    case Representation::data_star: {
      auto instance = random::random_instance(seed, o);
      auto opt = optimal_values(instance.mdp);
      std::map<int, Rational> start;
      for (int s = 0; s < instance.mdp.num_states(); ++s) start[s] = Rational(1, instance.mdp.num_states());
      auto c = detail::greedy_component(instance.mdp, opt, start, "data_star.components[0]");
      if (std::uniform_int_distribution<int>(0, 2)(rng) == 0) {  // one state plays an arbitrary action
        auto& row = std::get<MarkovBehaviour<Rational>>(c.behaviour).steps[0].at_state[0];
        row = {{std::uniform_int_distribution<int>(0, instance.mdp.num_actions() - 1)(rng), Rational(1)}};
      }
      DataDistribution<Rational> star;
      star.json_path = "data_star";
      star.components.push_back(std::move(c));
      instance.data_star = std::move(star);
      return instance;
    }
    default: {  // flagged_mix: D* (flagged optimal) + D° (open-loop chunks, flagged open_loop)
      o.allow_open_loop = true;
      auto instance = random::random_instance(seed, o);
      auto opt = optimal_values(instance.mdp);
      const int S = instance.mdp.num_states();
      const bool same_start = std::uniform_int_distribution<int>(0, 1)(rng) == 0;
      std::map<int, Rational> star_start, open_start;
      for (int s = 0; s < S; ++s) star_start[s] = Rational(1, S);
      if (same_start) {
        open_start = star_start;
      } else {
        for (const auto& [s, p] : random::random_distribution(rng, random::range(S), 2 * S)) open_start[s] = p;
        for (int s = 0; s < S; ++s) open_start.try_emplace(s, Rational(0));
        Rational total(0);
        for (auto& [s, p] : open_start) p += Rational(1, 2 * S), total += p;
        for (auto& [s, p] : open_start) p /= total;
      }
      auto star = detail::greedy_component(instance.mdp, opt, star_start, "data.components[0]");
      Component<Rational> open;
      open.name = "open loop";
      open.json_path = "data.components[1]";
      open.open_loop = true;
      open.start = open_start;
      OpenLoopBehaviour<Rational> b;
      b.chunks_at.resize(static_cast<std::size_t>(S));
      for (int s = 0; s < S; ++s) {
        std::vector<int> chunk;
        for (int k = 0; k < instance.segment_length(); ++k)
          chunk.push_back(std::uniform_int_distribution<int>(0, instance.mdp.num_actions() - 1)(rng));
        b.chunks_at[static_cast<std::size_t>(s)].push_back({chunk, Rational(1)});
      }
      open.behaviour = std::move(b);
      const Rational beta(std::uniform_int_distribution<int>(1, 3)(rng), 4);
      star.weight = beta;
      open.weight = 1 - beta;
      instance.data.components = {std::move(star), std::move(open)};
      return instance;
    }
  }
}

}  // namespace olc::test
