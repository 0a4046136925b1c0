#include "properties/admissible.hpp"

#include "mdp/distributions.hpp"
#include "mdp/validate.hpp"
#include "properties/data_star.hpp"
#include "solvers/optimal.hpp"

namespace olc {

void check_imported(const Instance<Rational>& instance) {
  const auto& mdp = instance.mdp;
  check_support_closed(mdp, instance.data, instance.h);
  for (int s : support_states(instance.data)) open_loop_marginals(mdp, instance.data, s, instance.h);
  auto star = resolve_data_star(instance, optimal_values(mdp));
  check_support_closed(mdp, star.data, instance.h);
}

}  // namespace olc
