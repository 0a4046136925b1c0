// The bodies of mdp/reachable.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "mdp/reachable.hpp"

#include <algorithm>
#include <stdexcept>

namespace olc {

namespace {

template <class S>
void add_data_states(const DataDistribution<S>& data, std::vector<int>& out) {
  for (const auto& c : data.components) {
    for (const auto& [s, p] : c.start) out.push_back(s);
    if (const auto* b = std::get_if<EmpiricalBehaviour<S>>(&c.behaviour))
      for (const auto& segment : b->segments) out.insert(out.end(), segment.states.begin(), segment.states.end());
  }
}

// `in` with its states renumbered: `renumber[s]` is s's new number (-1: not
// kept), `size` the number of states kept.
template <class S>
DataDistribution<S> induced_data(const DataDistribution<S>& in, const std::vector<int>& renumber, std::size_t size) {
  auto at = [&](int s) {
    const int t = renumber[static_cast<std::size_t>(s)];
    if (t < 0) throw std::logic_error("induced_instance: the data leaves the kept states");
    return t;
  };
  // A behaviour indexed by state keeps its entries at the kept states.
  auto keep = [&](auto& by_state) {
    std::decay_t<decltype(by_state)> kept(size);
    for (std::size_t s = 0; s < by_state.size() && s < renumber.size(); ++s)
      if (renumber[s] >= 0) kept[static_cast<std::size_t>(renumber[s])] = std::move(by_state[s]);
    by_state = std::move(kept);
  };
  DataDistribution<S> out = in;
  for (auto& c : out.components) {
    StateDistribution<S> start;
    for (const auto& [s, p] : c.start) start.emplace(at(s), p);
    c.start = std::move(start);
    std::visit(
        [&](auto& b) {
          using B = std::decay_t<decltype(b)>;
          if constexpr (std::is_same_v<B, MarkovBehaviour<S>>) {
            for (auto& step : b.steps) keep(step.at_state);
          } else if constexpr (std::is_same_v<B, OpenLoopBehaviour<S>>) {
            keep(b.chunks_at);
          } else {
            for (auto& segment : b.segments)
              for (int& s : segment.states) s = at(s);
            std::map<int, std::vector<int>> by_start;
            for (auto& [s, indices] : b.by_start) by_start.emplace(at(s), std::move(indices));
            b.by_start = std::move(by_start);
          }
        },
        c.behaviour);
  }
  return out;
}

}  // namespace

template <class S>
std::vector<int> data_states(const Instance<S>& instance) {
  std::vector<int> out;
  add_data_states(instance.data, out);
  if (instance.data_star) add_data_states(*instance.data_star, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

template <class S>
std::vector<char> reachable_states(const Mdp<S>& mdp, const std::vector<int>& from) {
  std::vector<char> reached(static_cast<std::size_t>(mdp.num_states()), 0);
  std::vector<int> frontier;
  for (int s : from)
    if (!reached[static_cast<std::size_t>(s)]) reached[static_cast<std::size_t>(s)] = 1, frontier.push_back(s);
  while (!frontier.empty()) {
    const int s = frontier.back();
    frontier.pop_back();
    for (int a = 0; a < mdp.num_actions(); ++a)
      for (const auto& t : mdp.next(s, a))
        if (t.probability != S(0) && !reached[static_cast<std::size_t>(t.next)]) {
          reached[static_cast<std::size_t>(t.next)] = 1;
          frontier.push_back(t.next);
        }
  }
  return reached;
}

template <class S>
std::vector<int> data_closure(const Instance<S>& instance) {
  const auto reached = reachable_states(instance.mdp, data_states(instance));
  std::vector<int> out;
  for (std::size_t s = 0; s < reached.size(); ++s)
    if (reached[s]) out.push_back(static_cast<int>(s));
  return out;
}

template <class S>
Instance<S> induced_instance(const Instance<S>& instance, const std::vector<int>& kept) {
  const auto& mdp = instance.mdp;
  std::vector<int> renumber(static_cast<std::size_t>(mdp.num_states()), -1);
  for (std::size_t i = 0; i < kept.size(); ++i) renumber[static_cast<std::size_t>(kept[i])] = static_cast<int>(i);
  Instance<S> out;
  std::vector<std::string> names;
  for (int s : kept) names.push_back(mdp.state_names[static_cast<std::size_t>(s)]);
  out.mdp = make_mdp<S>(std::move(names), mdp.action_names, mdp.gamma);
  out.mdp.rounding = mdp.rounding;  // a bound over the kept rows too
  if (!mdp.terminal.empty())
    for (int s : kept) out.mdp.terminal.push_back(mdp.terminal[static_cast<std::size_t>(s)]);
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (int a = 0; a < mdp.num_actions(); ++a) {
      const auto j = out.mdp.index(static_cast<int>(i), a);
      out.mdp.rewards[j] = mdp.reward(kept[i], a);
      for (const auto& t : mdp.next(kept[i], a)) {
        const int next = renumber[static_cast<std::size_t>(t.next)];
        if (next < 0) throw std::logic_error("induced_instance: the kept states are not closed under T");
        out.mdp.transitions[j].push_back({next, t.probability});
      }
    }
  out.h = instance.h;
  out.n = instance.n;
  const auto size = kept.size();
  out.data = induced_data(instance.data, renumber, size);
  if (instance.data_star) out.data_star = induced_data(*instance.data_star, renumber, size);
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_REACHABLE_INSTANTIATIONS, )

}  // namespace olc
