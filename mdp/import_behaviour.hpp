// The data half of an imported instance (docs/importers.md): the uniform
// behaviour by default, a policy table, or recorded episodes, assembled with
// the imported MDP into an olc-mdp/1 instance through the one reader.
#pragma once

#include <string>
#include <vector>

#include "mdp/data.hpp"
#include "mdp/import_common.hpp"

namespace olc {

struct DataOptions {
  int h = 1;
  int n = 0;                         // 0: n = h
  std::vector<std::string> initial;  // names or indices; empty: the model's own, else every state
  NumberRules rules;
};

// The uniform policy over the available actions (the lowest action at an
// absorbing state), started uniformly at every state it reaches from the
// initial states.
Instance<Rational> with_uniform_behaviour(const ImportedModel& model, const DataOptions& options);

// A policy table, {state: {action: p}} or pi[S][A]; started uniformly at every
// state it reaches from the initial states. At an absorbing state it does not
// cover, it plays the lowest action.
Instance<Rational> with_policy(const ImportedModel& model, const std::string& text, const std::string& file,
                               const DataOptions& options);

// Recorded episodes: [{"states": [...], "actions": [...], "weight": w}] or
// [[[state, action, reward, next_state, ...], ...]] (Gymnasium step tuples);
// an episode ending in an absorbing state is padded there with max(h, n)
// steps of its lowest action. Cut by a sliding window as olc-mdp/1 episodes.
Instance<Rational> with_episodes(const ImportedModel& model, const std::string& text, const std::string& file,
                                 const DataOptions& options);

}  // namespace olc
