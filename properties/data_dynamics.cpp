// The bodies of properties/data_dynamics.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/data_dynamics.hpp"

namespace olc {

template <class S>
DataDynamics<S> data_dynamics(const Mdp<S>& mdp, const DataDistribution<S>& data) {
  DataDynamics<S> out;
  // history (s_0, a_0, ..., s_k, a_k) -> law of s_{k+1}, unnormalised
  std::map<std::vector<int>, std::map<int, S>> next_given;
  for (const auto& c : data.components) {
    const auto* b = std::get_if<EmpiricalBehaviour<S>>(&c.behaviour);
    if (!b || c.weight == S(0)) continue;
    out.empirical = true;
    S total(0);
    for (const auto& segment : b->segments) total += segment.weight;
    if (total == S(0)) continue;
    for (const auto& segment : b->segments) {
      const S mass = c.weight * segment.weight / total;
      if (mass == S(0)) continue;
      std::vector<int> history;
      for (std::size_t k = 0; k < segment.actions.size(); ++k) {
        history.push_back(segment.states[k]);
        history.push_back(segment.actions[k]);
        add_to(next_given[history], segment.states[k + 1], mass);
      }
    }
  }
  for (const auto& [history, law] : next_given) {
    const S mass = total_mass(law);
    const int x = history[history.size() - 2], a = history.back();
    StateDistribution<S> empirical, model;
    for (const auto& [y, p] : law) empirical.emplace(y, p / mass);
    for (const auto& t : mdp.next(x, a)) add_to(model, t.next, t.probability);
    S tv = total_variation(empirical, model);
    if (tv > out.tv) {
      out.tv = tv;
      out.step = static_cast<int>(history.size() / 2) - 1;
      out.history_states.clear();
      out.history_actions.clear();
      for (std::size_t i = 0; i < history.size(); i += 2)
        out.history_states.push_back(history[i]), out.history_actions.push_back(history[i + 1]);
    }
  }
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_DATA_DYNAMICS_INSTANTIATIONS, )

}  // namespace olc
