// Sweeps of the closed-loop and appendix results: thm:optvar,
// thm:optvartight, thm:ddyn-con, prop:comparetight, thm:ssf-bound, each
// added here once its construction or property has landed.
#include "reports/sweep_util.hpp"

namespace olc::reports::detail {

void add_closed_loop_sweeps(std::vector<Sweep>&) {}

}  // namespace olc::reports::detail
