// Gymnasium-style transition tables (env.unwrapped.P dumped as JSON):
// {state: {action: [[p, next_state, reward, terminated], ...]}}. Mapping in
// docs/importers.md.
#pragma once

#include <string>

#include "mdp/import_common.hpp"

namespace olc {

// `file` names the source in messages. Throws InputError("FILE: P.s.a[i]", ...).
ImportedModel import_gymnasium(const std::string& text, const std::string& file, const Rational& gamma,
                               const NumberRules& rules = {});

}  // namespace olc
