// pymdptoolbox arrays: transitions P[A][S][S'] and rewards R[S][A], R[S] or
// R[A][S][S'], as one JSON file or as CSV matrices (docs/importers.md).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mdp/import_common.hpp"

namespace olc {

// {"P": [[[...]]], "R": ..., "states": [names], "actions": [names]}; R,
// states and actions are optional.
ImportedModel import_mdptoolbox_json(const std::string& text, const std::string& file, const Rational& gamma,
                                     const NumberRules& rules = {});

// A named text: (file name for messages, contents).
using NamedText = std::pair<std::string, std::string>;

// One CSV per action, P[a] as S rows of S numbers; rewards: none, one file
// S x A (R[S][A]) or S x 1 (R[S]), or one S x S file per action (R[A][S][S']).
ImportedModel import_mdptoolbox_csv(const std::vector<NamedText>& transitions, const std::vector<NamedText>& rewards,
                                    const Rational& gamma, const NumberRules& rules = {});

}  // namespace olc
