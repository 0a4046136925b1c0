// The bodies of properties/data_star.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/data_star.hpp"

#include <algorithm>
#include <set>

namespace olc {

template <class S>
DataDistribution<S> flagged_optimal_components(const DataDistribution<S>& data) {
  DataDistribution<S> flagged;
  flagged.json_path = data.json_path;
  S total(0);
  for (const auto& c : data.components)
    if (c.optimal && c.weight != S(0)) flagged.components.push_back(c), total += c.weight;
  for (auto& c : flagged.components) c.weight /= total;
  return flagged;
}

template <class S>
DataStar<S> resolve_data_star(const Instance<S>& instance, const OptimalValues<S>& opt) {
  if (instance.data_star) return {*instance.data_star, "data_star"};
  auto flagged = flagged_optimal_components(instance.data);
  if (!flagged.components.empty()) return {flagged, "optimal components"};
  const auto& mdp = instance.mdp;
  Component<S> c;
  c.name = "default D* (greedy optimal policy from P_D(s_t))";
  c.json_path = "data_star (default)";
  c.weight = S(1);
  c.start = start_distribution(instance.data);
  c.optimal = true;
  MarkovBehaviour<S> b;
  b.steps.resize(1);
  b.steps[0].at_state.resize(static_cast<std::size_t>(mdp.num_states()));
  for (int s = 0; s < mdp.num_states(); ++s)
    b.steps[0].at_state[static_cast<std::size_t>(s)] = {{opt.greedy[static_cast<std::size_t>(s)].front(), S(1)}};
  c.behaviour = std::move(b);
  DataDistribution<S> d;
  d.json_path = c.json_path;
  d.components.push_back(std::move(c));
  return {d, "default"};
}

template <class S>
OptimalityCheck collected_optimally(const Mdp<S>& mdp, const DataDistribution<S>& data, int length,
                                    const OptimalValues<S>& opt) {
  OptimalityCheck out;
  for (int s : support_states(data)) {
    auto m = data_marginals(mdp, data, s, length);
    for (std::size_t k = 0; k < m.state_action.size(); ++k)
      for (const auto& [xa, p] : m.state_action[k]) {
        if (p == S(0)) continue;
        const auto x = static_cast<std::size_t>(xa.first);
        const auto& g = opt.greedy[x];
        const bool listed = std::find(g.begin(), g.end(), xa.second) != g.end();
        if (listed && opt.greedy_certain[x]) continue;
        std::string where = "action '" + mdp.action_names[static_cast<std::size_t>(xa.second)] + "' at state '" +
                            mdp.state_names[x] + "' (step " + std::to_string(k) + " of a segment from '" +
                            mdp.state_names[static_cast<std::size_t>(s)] + "')";
        if (!listed) return {Truth::no, where + " is not optimal"};
        if (out.optimal == Truth::yes)
          out = {Truth::undecided, where + " is optimal within rounding only (a near-tie)"};
      }
  }
  return out;
}

template <class S>
std::optional<std::string> not_optimal_witness(const Mdp<S>& mdp, const DataDistribution<S>& data, int length,
                                               const OptimalValues<S>& opt) {
  auto check = collected_optimally(mdp, data, length, opt);
  if (check.optimal == Truth::no) return check.witness;
  return std::nullopt;
}

template <class S>
std::optional<std::string> chunk_support_gap(const Mdp<S>& mdp, const DataDistribution<S>& data,
                                             const DataDistribution<S>& star, int h,
                                             const std::map<int, std::vector<ChunkEntry<S>>>* data_chunks) {
  auto starts = start_distribution(data);
  for (int s : support_states(star)) {
    std::set<std::vector<int>> have;  // ordered: the chunks with a given prefix are adjacent
    if (starts.count(s)) {
      if (data_chunks && data_chunks->count(s))
        for (const auto& entry : data_chunks->at(s)) have.insert(entry.actions);
      else
        for_each_supported_chunk(mdp, data, s, h, [&](const ChunkLeaf<S>& leaf) { have.insert(leaf.actions); });
    }
    std::optional<std::string> gap;
    for_each_supported_chunk(mdp, star, s, h, [&](const ChunkLeaf<S>& leaf) {
      if (gap) return;
      // Actions played once D*'s chunk is surely in a terminal state (absorbing,
      // reward 0: no value depends on them) are not compared (docs/values.md).
      std::size_t matter = static_cast<std::size_t>(h);
      for (std::size_t k = 0; k < matter; ++k)
        if (std::all_of(leaf.joint[k].begin(), leaf.joint[k].end(),
                        [&](const auto& xp) { return xp.second == S(0) || mdp.is_terminal(xp.first); }))
          matter = k;
      const std::vector<int> prefix(leaf.actions.begin(), leaf.actions.begin() + static_cast<long>(matter));
      auto it = have.lower_bound(prefix);
      if (it != have.end() && std::equal(prefix.begin(), prefix.end(), it->begin())) return;
      std::string chunk;
      for (int a : leaf.actions)
        chunk += (chunk.empty() ? "" : ", ") + shortened(mdp.action_names[static_cast<std::size_t>(a)]);
      gap = "D* plays chunk (" + chunk + ") from " + quoted_name(mdp.state_names[static_cast<std::size_t>(s)]) +
            ", which D does not" +
            (matter < leaf.actions.size()
                 ? " (its first " + std::to_string(matter) + " actions; it is in a terminal state after them)"
                 : std::string());
    });
    if (gap) return gap;
  }
  return std::nullopt;
}

template <class S>
std::optional<std::string> star_closure_gap(const Mdp<S>& mdp, const DataDistribution<S>& star, int h) {
  const auto support = support_states(star);
  const std::set<int> inside(support.begin(), support.end());
  for (int s : support) {
    const auto m = data_marginals(mdp, star, s, h);
    for (const auto& [next, p] : m.state.back())
      // A terminal state needs no coverage: nothing follows it (V* = V~_ac = 0 there).
      if (p != S(0) && !inside.count(next) && !mdp.is_terminal(next))
        return "from '" + mdp.state_names[static_cast<std::size_t>(s)] + "' D*'s segments reach '" +
               mdp.state_names[static_cast<std::size_t>(next)] + "' at s_{t+h}, outside supp(P_D*(s_t))";
  }
  return std::nullopt;
}

template <class S>
std::optional<std::string> state_support_gap(const Mdp<S>& mdp, const DataDistribution<S>& data,
                                             const DataDistribution<S>& star) {
  auto starts = start_distribution(data);
  for (int s : support_states(star))
    if (!starts.count(s))
      return "D* starts at '" + mdp.state_names[static_cast<std::size_t>(s)] + "', which D never does";
  return std::nullopt;
}

template <class S>
std::optional<int> star_coverage_gap(const Mdp<S>& mdp, const DataDistribution<S>* data,
                                     const DataDistribution<S>& star, int h,
                                     const std::map<int, std::vector<int>>& bullet) {
  auto star_starts = start_distribution(star);
  StateDistribution<S> data_starts;
  if (data) data_starts = start_distribution(*data);
  std::set<int> seen;
  std::deque<int> queue;
  for (const auto& [s, p] : star_starts) seen.insert(s), queue.push_back(s);
  while (!queue.empty()) {
    int s = queue.front();
    queue.pop_front();
    if (!star_starts.count(s) && !mdp.is_terminal(s)) return s;
    std::vector<int> next;
    auto it = bullet.find(s);
    for (int a = 0; a < mdp.num_actions(); ++a) {
      if (!mdp.available(s, a)) continue;
      if (it != bullet.end() && std::find(it->second.begin(), it->second.end(), a) == it->second.end()) continue;
      for (const auto& t : mdp.next(s, a)) next.push_back(t.next);
    }
    if (data && data_starts.count(s)) {
      const auto marginals = data_marginals(mdp, *data, s, h);
      for (const auto& [x, q] : marginals.state[static_cast<std::size_t>(h)])
        if (q != S(0)) next.push_back(x);
    }
    for (int x : next)
      if (seen.insert(x).second) queue.push_back(x);
  }
  return std::nullopt;
}

template <class S>
std::optional<int> star_coverage_gap(const Mdp<S>& mdp, const DataDistribution<S>& data,
                                     const DataDistribution<S>& star, int h,
                                     const std::map<int, std::vector<int>>& bullet) {
  return star_coverage_gap(mdp, &data, star, h, bullet);
}

OLC_FOR_EACH_SCALAR(OLC_DATA_STAR_INSTANTIATIONS, )

}  // namespace olc
