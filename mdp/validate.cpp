// The bodies of mdp/validate.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "mdp/validate.hpp"

#include "mdp/data_index.hpp"

namespace olc {

template <class S>
void check_support_closed(const Mdp<S>& mdp, const DataDistribution<S>& data, int h) {
  IndexParts parts;
  parts.first_actions = parts.open_loop = false;
  build_data_index(mdp, data, h, h, parts);  // closed: throws where it is not
}

OLC_FOR_EACH_SCALAR(OLC_VALIDATE_INSTANTIATIONS, )

}  // namespace olc
