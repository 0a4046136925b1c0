// What olc_check checks of an instance before it analyses it, for tools that
// write instances (olc_import): an instance that passes is analysed.
#pragma once

#include "mdp/data.hpp"

namespace olc {

// What olc_check checks before it analyses: the support of D and of D* is
// closed at s_{t+h}, and the data's chunks executed blind never meet an
// unavailable action. Throws InputError with the JSON path in the instance.
void check_imported(const Instance<Rational>& instance);

}  // namespace olc
