// thm:lottery (tightness): under weak OLC alone, V* - V+_ac = V*_ac - V+_ac =
// gamma c / (1 - gamma) is attainable for c < 1/2. The panel shows what the
// instance attains; there is nothing to violate.
#pragma once

#include "properties/results/common.hpp"

namespace olc::results {

template <class S>
ResultRow<S> thm_lottery(const Analysis<S>& a);

// Compiled once per scalar in properties/results/thm_lottery.cpp.
#define OLC_THM_LOTTERY_INSTANTIATIONS(PREFIX, S) PREFIX template ResultRow<S> thm_lottery<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_THM_LOTTERY_INSTANTIATIONS, extern)

}  // namespace olc::results
