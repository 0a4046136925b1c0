// The bodies of solvers/optimal.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "solvers/optimal.hpp"

namespace olc {

template <class S>
bool same_action_data(const Mdp<S>& mdp, int s, int a, int b) {
  if (mdp.reward(s, a) != mdp.reward(s, b)) return false;
  const auto& x = mdp.next(s, a);
  const auto& y = mdp.next(s, b);
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i].next != y[i].next || x[i].probability != y[i].probability) return false;
  return true;
}

template <class S>
SemiMdp<S> primitive_model(const Mdp<S>& mdp, std::vector<std::vector<int>>* tags) {
  SemiMdp<S> model;
  model.options.resize(static_cast<std::size_t>(mdp.num_states()));
  if (tags) tags->assign(static_cast<std::size_t>(mdp.num_states()), {});
  for (int s = 0; s < mdp.num_states(); ++s)
    for (int a = 0; a < mdp.num_actions(); ++a) {
      if (!mdp.available(s, a)) continue;
      Option<S> o{mdp.reward(s, a), mdp.gamma, {}};
      for (const auto& t : mdp.next(s, a)) o.next.push_back({t.next, t.probability});
      model.options[static_cast<std::size_t>(s)].push_back(std::move(o));
      if (tags) (*tags)[static_cast<std::size_t>(s)].push_back(a);
    }
  return model;
}

template <class S>
OptimalValues<S> optimal_values(const Mdp<S>& mdp) {
  auto model = primitive_model(mdp);
  auto solution = solve_semi_mdp(model, true);
  OptimalValues<S> out;
  out.V = solution.value;
  out.error_bound = solution.error_bound;
  out.Q.assign(static_cast<std::size_t>(mdp.num_states() * mdp.num_actions()), S(0));
  out.greedy.resize(static_cast<std::size_t>(mdp.num_states()));
  out.greedy_certain.assign(static_cast<std::size_t>(mdp.num_states()), 1);
  // Ties: exact equality in exact mode; in the floating modes within the
  // certified error of both sides plus the comparison tolerance, so that the
  // list contains every exactly optimal action (and never is empty).
  const S tie = S(2) * out.error_bound * (S(1) + mdp.gamma) + improvement_tolerance<S>();
  for (int s = 0; s < mdp.num_states(); ++s) {
    auto& greedy = out.greedy[static_cast<std::size_t>(s)];
    int argmax = -1;
    for (int a = 0; a < mdp.num_actions(); ++a) {
      if (!mdp.available(s, a)) continue;
      S q = mdp.reward(s, a);
      for (const auto& t : mdp.next(s, a)) q += mdp.gamma * t.probability * out.V[static_cast<std::size_t>(t.next)];
      out.Q[mdp.index(s, a)] = q;
      if (argmax < 0 || q > out.Q[mdp.index(s, argmax)]) argmax = a;
      if (is_exact<S>() ? q == out.V[static_cast<std::size_t>(s)]
                        : abs_value(q - out.V[static_cast<std::size_t>(s)]) <= tie)
        greedy.push_back(a);
    }
    if (greedy.empty() && argmax >= 0) greedy.push_back(argmax);
    if constexpr (!is_exact<S>())
      for (int a : greedy)
        if (!same_action_data(mdp, s, greedy.front(), a)) out.greedy_certain[static_cast<std::size_t>(s)] = 0;
  }
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_OPTIMAL_INSTANTIATIONS, )

}  // namespace olc
