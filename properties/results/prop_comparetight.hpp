// prop:comparetight (tightness): V+_ac - V+_n = delta~_n / (1 - gamma) - sigma
// is attainable with V* = V+_ac on supp(P_D*(s_t)). The panel shows the
// instance's delta~_n (def:suboptdata-complete) and what it attains.
#pragma once

#include "properties/results/common.hpp"

namespace olc::results {

template <class S>
ResultRow<S> prop_comparetight(const Analysis<S>& a);

// Compiled once per scalar in properties/results/prop_comparetight.cpp.
#define OLC_PROP_COMPARETIGHT_INSTANTIATIONS(PREFIX, S) \
  PREFIX template ResultRow<S> prop_comparetight<S>(const Analysis<S>& a);
OLC_FOR_EACH_SCALAR(OLC_PROP_COMPARETIGHT_INSTANTIATIONS, extern)

}  // namespace olc::results
