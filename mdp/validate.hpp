// Checks that need the data distribution itself, not only the text.
#pragma once

#include <string>

#include "mdp/distributions.hpp"
#include "mdp/parallel.hpp"
#include "mdp/text.hpp"

namespace olc {

// The theory needs every s_{t+h} the data reaches to be a start state again
// (so that V-hat(s_{t+h}) is defined), or terminal (its value is 0): throws
// naming the states that are neither.
// Computing P_D(s_{t+h} | s_t) also surfaces a policy silent at a reached state.
template <class S>
void check_support_closed(const Mdp<S>& mdp, const DataDistribution<S>& data, int h);

// Compiled once per scalar in mdp/validate.cpp.
#define OLC_VALIDATE_INSTANTIATIONS(PREFIX, S) \
  PREFIX template void check_support_closed<S>(const Mdp<S>& mdp, const DataDistribution<S>& data, int h);
OLC_FOR_EACH_SCALAR(OLC_VALIDATE_INSTANTIATIONS, extern)

}  // namespace olc
