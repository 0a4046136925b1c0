// The bodies of mdp/validate.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "mdp/validate.hpp"

namespace olc {

template <class S>
void check_support_closed(const Mdp<S>& mdp, const DataDistribution<S>& data, int h) {
  auto starts = start_distribution(data);
  std::map<int, int> outside;  // reached state -> a start state that reaches it
  const auto support = support_states(data);
  auto reached = parallel_map<S>(support.size(), [&](std::size_t i) {
    return data_marginals(mdp, data, support[i], h).state[static_cast<std::size_t>(h)];
  });
  for (std::size_t i = 0; i < support.size(); ++i)
    for (const auto& [x, q] : reached[i])
      if (q != S(0) && !starts.count(x) && !mdp.is_terminal(x)) outside.emplace(x, support[i]);
  if (outside.empty()) return;
  // A few examples, not all of them: the message stays one short line.
  std::string list;
  std::size_t shown = 0;
  for (const auto& [x, s] : outside) {
    if (shown++ == 5) {
      list += " and " + std::to_string(outside.size() - 5) + " more";
      break;
    }
    list += (list.empty() ? "" : ", ") + quoted_name(mdp.state_names[static_cast<std::size_t>(x)]) + " (reached from " +
            quoted_name(mdp.state_names[static_cast<std::size_t>(s)]) + ")";
  }
  throw InputError(data.json_path, "the data support is not closed: s_{t+h} = " + list +
                                       " is never a start state s_t of the data; the theory needs P_D(s_{t+h}) "
                                       "inside supp(P_D(s_t)). Add data starting there, or list the state in "
                                       "\"terminal\" if it ends episodes");
}

OLC_FOR_EACH_SCALAR(OLC_VALIDATE_INSTANTIATIONS, )

}  // namespace olc
