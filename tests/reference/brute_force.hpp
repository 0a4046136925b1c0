// A brute-force reference for the core quantities of the theory, written
// without the product's recursions: every trajectory of the data and every
// chunk of A^h is enumerated path by path, in exact rationals, and every
// fixed point is found by policy iteration over explicitly listed options
// with a Gauss-Jordan solve of its own. Only the product's types (Mdp,
// DataDistribution, Component and the behaviours) are used; nothing from
// mdp/distributions.hpp, mdp/chunk_tree.hpp, properties/ or solvers/.
#pragma once

#include <algorithm>
#include <compare>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mdp/data.hpp"
#include "mdp/mdp.hpp"

namespace olc::reference {

using Q = Rational;

// The reference cannot say what this instance means (a policy silent where
// its data goes, an open-loop component whose own chunk is impossible):
// the caller skips it.
struct Unsupported : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline Q absolute(const Q& x) { return x < 0 ? Q(-x) : x; }

inline Q discount_power(const Q& gamma, int k) {
  Q out(1);
  for (int i = 0; i < k; ++i) out = out * gamma;
  return out;
}

// --- The model, read straight from the tables ---

inline const std::vector<Transition<Q>>& row_of(const Mdp<Q>& mdp, int x, int a) {
  return mdp.transitions[static_cast<std::size_t>(x) * mdp.action_names.size() + static_cast<std::size_t>(a)];
}
inline bool can_play(const Mdp<Q>& mdp, int x, int a) { return !row_of(mdp, x, a).empty(); }
inline Q reward_of(const Mdp<Q>& mdp, int x, int a) {
  return mdp.rewards[static_cast<std::size_t>(x) * mdp.action_names.size() + static_cast<std::size_t>(a)];
}
inline bool terminal_state(const Mdp<Q>& mdp, int x) {
  return !mdp.terminal.empty() && mdp.terminal[static_cast<std::size_t>(x)] != 0;
}

// --- Trajectories ---

struct Path {
  std::vector<int> states;   // s_0 .. s_k
  std::vector<int> actions;  // a_0 .. a_{k-1}
  auto operator<=>(const Path&) const = default;
};
using PathLaw = std::map<Path, Q>;  // a law over paths of one length from one start

template <class K>
void add_mass(std::map<K, Q>& d, const K& key, const Q& p) {
  if (p == 0) return;
  auto [it, inserted] = d.try_emplace(key, p);
  if (!inserted) it->second = it->second + p;
}

template <class K>
std::map<K, Q> without_zeros(const std::map<K, Q>& d) {
  std::map<K, Q> out;
  for (const auto& [k, p] : d)
    if (p != 0) out.emplace(k, p);
  return out;
}

// Every path of a Markov behaviour (step k uses steps[k mod size]).
inline void markov_paths(const Mdp<Q>& mdp, const MarkovBehaviour<Q>& b, int length, Path& path, const Q& p,
                         PathLaw& out) {
  const std::size_t k = path.actions.size();
  if (static_cast<int>(k) == length) {
    add_mass(out, path, p);
    return;
  }
  const int x = path.states.back();
  const auto& row = b.steps[k % b.steps.size()].at_state[static_cast<std::size_t>(x)];
  if (row.empty()) throw Unsupported("a policy is silent at a state its data reaches");
  for (const auto& [a, q] : row) {
    if (q == 0) continue;
    for (const auto& t : row_of(mdp, x, a)) {
      path.actions.push_back(a);
      path.states.push_back(t.next);
      markov_paths(mdp, b, length, path, p * q * t.probability, out);
      path.states.pop_back();
      path.actions.pop_back();
    }
  }
}

// Every path of `actions` executed blind from `start`, each with p times its
// probability under T. False when some path meets a state where its action
// is unavailable.
inline bool blind_paths(const Mdp<Q>& mdp, int start, const std::vector<int>& actions, const Q& p, PathLaw& out) {
  bool ok = true;
  Path path{{start}, {}};
  std::function<void(const Q&)> walk = [&](const Q& q) {
    if (!ok) return;
    const std::size_t k = path.actions.size();
    if (k == actions.size()) {
      add_mass(out, path, q);
      return;
    }
    const int x = path.states.back(), a = actions[k];
    if (!can_play(mdp, x, a)) {
      ok = false;
      return;
    }
    for (const auto& t : row_of(mdp, x, a)) {
      path.actions.push_back(a);
      path.states.push_back(t.next);
      walk(q * t.probability);
      path.states.pop_back();
      path.actions.pop_back();
    }
  };
  walk(p);
  return ok;
}

// One component's law over paths of `length` steps given s_t = start.
inline PathLaw component_law(const Mdp<Q>& mdp, const Component<Q>& c, int start, int length) {
  PathLaw out;
  if (const auto* m = std::get_if<MarkovBehaviour<Q>>(&c.behaviour)) {
    Path path{{start}, {}};
    markov_paths(mdp, *m, length, path, Q(1), out);
  } else if (const auto* o = std::get_if<OpenLoopBehaviour<Q>>(&c.behaviour)) {
    for (const auto& chunk : o->chunks_at[static_cast<std::size_t>(start)]) {
      if (chunk.probability == 0) continue;
      std::vector<int> prefix(chunk.actions.begin(), chunk.actions.begin() + length);
      if (!blind_paths(mdp, start, prefix, chunk.probability, out))
        throw Unsupported("an open-loop component plays an unavailable action");
    }
  } else {
    // Scans every segment (not the product's index by start).
    const auto& e = std::get<EmpiricalBehaviour<Q>>(c.behaviour);
    Q total(0);
    for (const auto& seg : e.segments)
      if (seg.states[0] == start) total = total + seg.weight;
    for (const auto& seg : e.segments) {
      if (seg.states[0] != start || seg.weight == 0) continue;
      Path path{std::vector<int>(seg.states.begin(), seg.states.begin() + length + 1),
                std::vector<int>(seg.actions.begin(), seg.actions.begin() + length)};
      add_mass(out, path, seg.weight / total);
    }
  }
  return out;
}

// Where the data comes from: P_D(s_t) and P_D(path of `length` | s_t).
struct DataLaw {
  std::map<int, Q> start;
  std::function<PathLaw(int start, int length)> paths;
};

// A mixture of components: P_D(s_t) = sum_i w_i mu_i(s_t) / sum_i w_i, and
// given s_t the components weighted by w_i mu_i(s_t).
inline DataLaw law_of(const Mdp<Q>& mdp, const DataDistribution<Q>& data) {
  DataLaw law;
  Q weights(0);
  for (const auto& c : data.components) weights = weights + c.weight;
  for (const auto& c : data.components)
    for (const auto& [s, p] : c.start) add_mass(law.start, s, c.weight * p / weights);
  law.paths = [&mdp, &data](int start, int length) {
    std::vector<Q> share;
    Q total(0);
    for (const auto& c : data.components) {
      auto it = c.start.find(start);
      share.push_back(it == c.start.end() ? Q(0) : Q(c.weight * it->second));
      total = total + share.back();
    }
    PathLaw out;
    if (total == 0) return out;
    for (std::size_t i = 0; i < data.components.size(); ++i) {
      if (share[i] == 0) continue;
      for (const auto& [path, p] : component_law(mdp, data.components[i], start, length))
        add_mass(out, path, share[i] / total * p);
    }
    return out;
  };
  return law;
}

// --- Marginals of a path law ---

struct Marginals {
  std::vector<std::map<std::pair<int, int>, Q>> state_action;  // k < length
  std::vector<std::map<int, Q>> state;                         // k <= length
};

inline Marginals marginals_of(const PathLaw& law, int length) {
  Marginals m;
  m.state_action.resize(static_cast<std::size_t>(length));
  m.state.resize(static_cast<std::size_t>(length) + 1);
  for (const auto& [path, p] : law) {
    for (int k = 0; k < length; ++k)
      add_mass(m.state_action[static_cast<std::size_t>(k)],
               std::pair{path.states[static_cast<std::size_t>(k)], path.actions[static_cast<std::size_t>(k)]}, p);
    for (int k = 0; k <= length; ++k)
      add_mass(m.state[static_cast<std::size_t>(k)], path.states[static_cast<std::size_t>(k)], p);
  }
  return m;
}

// P_D(a_{t:t+h} | s_t) from the paths of length h.
inline std::map<std::vector<int>, Q> chunk_law(const PathLaw& law) {
  std::map<std::vector<int>, Q> out;
  for (const auto& [path, p] : law) add_mass(out, path.actions, p);
  return out;
}

// P°_D(. | s_t): each chunk drawn from P_D(a_{t:t+h} | s_t), executed blind.
// nullopt when blind execution of a supported chunk plays an unavailable action.
inline std::optional<PathLaw> open_loop_law(const Mdp<Q>& mdp, const PathLaw& law) {
  PathLaw out;
  if (law.empty()) return out;
  for (const auto& [chunk, p] : chunk_law(law)) {
    const int start = law.begin()->first.states[0];
    if (!blind_paths(mdp, start, chunk, p, out)) return std::nullopt;
  }
  return out;
}

template <class K>
Q total_variation(const std::map<K, Q>& p, const std::map<K, Q>& q) {
  std::set<K> keys;
  for (const auto& [k, x] : p) keys.insert(k);
  for (const auto& [k, x] : q) keys.insert(k);
  Q sum(0);
  for (const auto& k : keys) {
    auto i = p.find(k);
    auto j = q.find(k);
    sum = sum + absolute((i == p.end() ? Q(0) : i->second) - (j == q.end() ? Q(0) : j->second));
  }
  return sum / 2;
}

// def:olc at one start state: weak[h'] for h' = 1..h (eq:weakoc for h' < h,
// eq:weakoc2 for h' = h); strong[chunk][h'] the terms of eq:strongoc.
struct OlcTerms {
  std::vector<Q> weak;  // index h' (entry 0 unused)
  std::map<std::vector<int>, std::vector<Q>> strong;
  Q weak_eps{0}, strong_eps{0};
};

inline OlcTerms olc_terms(const Mdp<Q>& mdp, const PathLaw& data, const PathLaw& open_loop, int h) {
  OlcTerms out;
  const auto d = marginals_of(data, h), o = marginals_of(open_loop, h);
  out.weak.assign(static_cast<std::size_t>(h) + 1, Q(0));
  for (int k = 1; k < h; ++k)
    out.weak[static_cast<std::size_t>(k)] =
        total_variation(o.state_action[static_cast<std::size_t>(k)], d.state_action[static_cast<std::size_t>(k)]);
  out.weak[static_cast<std::size_t>(h)] =
      total_variation(o.state[static_cast<std::size_t>(h)], d.state[static_cast<std::size_t>(h)]);
  for (const auto& t : out.weak) out.weak_eps = std::max(out.weak_eps, t);
  out.strong_eps = out.weak_eps;
  if (data.empty()) return out;
  const int start = data.begin()->first.states[0];
  for (const auto& [chunk, p] : chunk_law(data)) {
    // P_D(s_{t+h'} | s_t, a_{t:t+h}): the paths playing exactly this chunk.
    PathLaw given;
    for (const auto& [path, q] : data)
      if (path.actions == chunk) add_mass(given, path, q / p);
    PathLaw blind;
    blind_paths(mdp, start, chunk, Q(1), blind);
    const auto g = marginals_of(given, h), b = marginals_of(blind, h);
    auto& terms = out.strong[chunk];
    terms.assign(static_cast<std::size_t>(h) + 1, Q(0));
    for (int k = 1; k <= h; ++k) {
      terms[static_cast<std::size_t>(k)] =
          total_variation(b.state[static_cast<std::size_t>(k)], g.state[static_cast<std::size_t>(k)]);
      out.strong_eps = std::max(out.strong_eps, terms[static_cast<std::size_t>(k)]);
    }
  }
  return out;
}

// --- Fixed points over explicit options ---

struct Option {
  Q reward, discount;
  std::map<int, Q> next;
};
using Model = std::vector<std::vector<Option>>;  // per state; a state without options has value 0

inline Q option_value(const Option& o, const std::vector<Q>& v) {
  Q sum(0);
  for (const auto& [x, p] : o.next) sum = sum + p * v[static_cast<std::size_t>(x)];
  return o.reward + o.discount * sum;
}

// V = r + d P V for one option per state, by Gauss-Jordan elimination.
inline std::vector<Q> evaluate(const Model& model, const std::vector<std::size_t>& choice) {
  const std::size_t n = model.size();
  std::vector<std::vector<Q>> m(n, std::vector<Q>(n + 1, Q(0)));
  for (std::size_t s = 0; s < n; ++s) {
    m[s][s] = 1;
    if (model[s].empty()) continue;
    const Option& o = model[s][choice[s]];
    for (const auto& [t, p] : o.next)
      m[s][static_cast<std::size_t>(t)] = m[s][static_cast<std::size_t>(t)] - o.discount * p;
    m[s][n] = o.reward;
  }
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    while (m[pivot][c] == 0) ++pivot;  // I - dP with d < 1 is invertible
    std::swap(m[c], m[pivot]);
    for (std::size_t r = 0; r < n; ++r) {
      if (r == c || m[r][c] == 0) continue;
      const Q f = m[r][c] / m[c][c];
      for (std::size_t k = c; k <= n; ++k) m[r][k] = m[r][k] - f * m[c][k];
    }
  }
  std::vector<Q> v(n);
  for (std::size_t s = 0; s < n; ++s) v[s] = m[s][n] / m[s][s];
  return v;
}

// The max (or min) fixed point: policy iteration with strict improvements
// only; at the end no option at any state beats the value (checked).
inline std::vector<Q> extreme_values(const Model& model, bool maximize) {
  std::vector<std::size_t> choice(model.size(), 0);
  for (;;) {
    auto v = evaluate(model, choice);
    bool changed = false;
    for (std::size_t s = 0; s < model.size(); ++s)
      for (std::size_t o = 0; o < model[s].size(); ++o) {
        const Q q = option_value(model[s][o], v), current = option_value(model[s][choice[s]], v);
        if (maximize ? q > current : q < current) choice[s] = o, changed = true;
      }
    if (!changed) {
      for (std::size_t s = 0; s < model.size(); ++s)
        for (const auto& o : model[s]) {
          const Q q = option_value(o, v);
          if (maximize ? q > v[s] : q < v[s]) throw std::logic_error("reference: policy iteration stopped early");
        }
      return v;
    }
  }
}

// The option of a chunk executed blind from `start` (reward summed path by
// path); nullopt when it plays an unavailable action somewhere it can reach.
inline std::optional<Option> blind_option(const Mdp<Q>& mdp, int start, const std::vector<int>& chunk) {
  PathLaw paths;
  if (!blind_paths(mdp, start, chunk, Q(1), paths)) return std::nullopt;
  Option o{Q(0), discount_power(mdp.gamma, static_cast<int>(chunk.size())), {}};
  for (const auto& [path, p] : paths) {
    Q ret(0);
    for (std::size_t k = 0; k < chunk.size(); ++k)
      ret = ret + discount_power(mdp.gamma, static_cast<int>(k)) * reward_of(mdp, path.states[k], path.actions[k]);
    o.reward = o.reward + p * ret;
    add_mass(o.next, path.states.back(), p);
  }
  return o;
}

inline Option action_option(const Mdp<Q>& mdp, int s, int a) {
  Option o{reward_of(mdp, s, a), mdp.gamma, {}};
  for (const auto& t : row_of(mdp, s, a)) add_mass(o.next, t.next, t.probability);
  return o;
}

// Every chunk of A^h, in lexicographic order.
inline std::vector<std::vector<int>> every_chunk(int actions, int h) {
  std::vector<std::vector<int>> out{{}};
  for (int k = 0; k < h; ++k) {
    std::vector<std::vector<int>> next;
    for (const auto& c : out)
      for (int a = 0; a < actions; ++a) {
        next.push_back(c);
        next.back().push_back(a);
      }
    out = std::move(next);
  }
  return out;
}

// The nominal option of a path law: expected discounted reward over its
// `length` steps and the law of its last state (the paths are already
// conditioned on whatever the option stands for).
inline Option nominal_option(const Mdp<Q>& mdp, const PathLaw& law, int length) {
  Option o{Q(0), discount_power(mdp.gamma, length), {}};
  for (const auto& [path, p] : law) {
    Q ret(0);
    for (int k = 0; k < length; ++k)
      ret = ret + discount_power(mdp.gamma, k) * reward_of(mdp, path.states[static_cast<std::size_t>(k)],
                                                           path.actions[static_cast<std::size_t>(k)]);
    o.reward = o.reward + p * ret;
    add_mass(o.next, path.states[static_cast<std::size_t>(length)], p);
  }
  return o;
}

// A value executed where some states are covered (their options given) and
// the rest free: at a free state any blind chunk of A^h (steps = h) or any
// available action (steps = 1). Terminal states are covered by definition.
struct Executed {
  bool defined = true;  // every free state has a chunk it can execute blind
  std::vector<Q> lo, hi;
  std::vector<int> uncovered;  // uncovered states reachable from the covered ones
};

inline Executed executed(const Mdp<Q>& mdp, std::vector<std::vector<Option>> covered, int steps, bool chunks) {
  const int n = mdp.num_states();
  for (int s = 0; s < n; ++s)
    if (terminal_state(mdp, s) && covered[static_cast<std::size_t>(s)].empty())
      covered[static_cast<std::size_t>(s)].push_back({Q(0), discount_power(mdp.gamma, steps), {{s, Q(1)}}});
  Model model(static_cast<std::size_t>(n));
  Executed out;
  for (int s = 0; s < n; ++s) {
    auto& options = model[static_cast<std::size_t>(s)];
    if (!covered[static_cast<std::size_t>(s)].empty()) {
      options = covered[static_cast<std::size_t>(s)];
    } else if (chunks) {
      for (const auto& c : every_chunk(mdp.num_actions(), steps))
        if (auto o = blind_option(mdp, s, c)) options.push_back(*o);
      if (options.empty()) out.defined = false;
    } else {
      for (int a = 0; a < mdp.num_actions(); ++a)
        if (can_play(mdp, s, a)) options.push_back(action_option(mdp, s, a));
    }
  }
  if (!out.defined) return out;
  out.lo = extreme_values(model, false);
  out.hi = extreme_values(model, true);
  // Reachability at decision points: through the covered options' end laws;
  // from a free state, wherever any `steps` available actions can lead.
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::vector<int> queue;
  for (int s = 0; s < n; ++s)
    if (!covered[static_cast<std::size_t>(s)].empty()) seen[static_cast<std::size_t>(s)] = 1, queue.push_back(s);
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const int s = queue[i];
    std::set<int> targets;
    if (!covered[static_cast<std::size_t>(s)].empty()) {
      for (const auto& o : covered[static_cast<std::size_t>(s)])
        for (const auto& [t, p] : o.next)
          if (p != 0) targets.insert(t);
    } else {
      std::set<int> layer{s};
      for (int k = 0; k < steps; ++k) {
        std::set<int> next;
        for (int x : layer)
          for (int a = 0; a < mdp.num_actions(); ++a)
            for (const auto& t : row_of(mdp, x, a)) next.insert(t.next);
        layer = std::move(next);
      }
      targets = std::move(layer);
    }
    for (int t : targets)
      if (!seen[static_cast<std::size_t>(t)]) {
        seen[static_cast<std::size_t>(t)] = 1;
        queue.push_back(t);
        out.uncovered.push_back(t);
      }
  }
  std::sort(out.uncovered.begin(), out.uncovered.end());
  return out;
}

// --- The quantities of the theory on one instance ---

struct ChunkRow {
  Q probability;  // P_D(chunk | s_t)
  Option nominal;
  Q q;
};

struct Reference {
  int h = 1, n = 1;
  std::map<int, Q> start;
  std::map<int, Marginals> data_h, data_n, data_full;  // P_D(.|s_t) over h, n and L steps
  std::map<int, std::optional<Marginals>> open_loop;   // P°_D(.|s_t); nullopt: undefined
  bool open_loop_defined = true;
  std::map<int, OlcTerms> olc;
  std::map<int, std::map<std::vector<int>, ChunkRow>> chunks;  // supported chunks
  // Qhat+_ac: undefined when some s_{t+h} of the data is neither a start nor terminal.
  bool chunked_defined = true;
  std::map<int, Q> vhat_plus_ac;
  std::map<int, std::vector<std::vector<int>>> pi_plus_ac;  // every tied argmax, sorted
  std::optional<Executed> v_plus_ac, v_bullet;              // nullopt: a tied chunk cannot be executed blind
  Executed v_star_ac;
  bool nstep_defined = true;
  std::map<std::pair<int, int>, Q> q_plus_n;
  std::map<int, Q> vhat_plus_n;
  std::map<int, std::vector<int>> pi_plus_n;
  Executed v_plus_n;
  bool vhat_ac_defined = true;
  std::map<int, Q> vhat_ac;
  std::optional<Executed> v_ac;  // nullopt: P°_D undefined
};

inline bool reaches_outside(const Mdp<Q>& mdp, const std::map<int, Q>& start, const std::map<int, Q>& law) {
  for (const auto& [x, p] : law)
    if (p != 0 && !start.count(x) && !terminal_state(mdp, x)) return true;
  return false;
}

inline Reference compute(const Mdp<Q>& mdp, const DataLaw& data, int h, int n) {
  Reference r;
  r.h = h, r.n = n;
  r.start = without_zeros(data.start);
  const int L = std::max(h, n);
  const int S = mdp.num_states();
  std::map<int, PathLaw> paths_h, paths_n;
  for (const auto& [s, p] : r.start) {
    paths_h[s] = data.paths(s, h);
    paths_n[s] = data.paths(s, n);
    r.data_h[s] = marginals_of(paths_h[s], h);
    r.data_n[s] = marginals_of(paths_n[s], n);
    r.data_full[s] = marginals_of(data.paths(s, L), L);
    auto o = open_loop_law(mdp, paths_h[s]);
    if (o) {
      r.open_loop[s] = marginals_of(*o, h);
      r.olc[s] = olc_terms(mdp, paths_h[s], *o, h);
    } else {
      r.open_loop[s] = std::nullopt;
      r.open_loop_defined = false;
    }
  }
  // Qhat+_ac over the supported chunks (eq:acp).
  Model model(static_cast<std::size_t>(S));
  for (const auto& [s, p] : r.start)
    for (const auto& [chunk, q] : chunk_law(paths_h[s])) {
      PathLaw given;
      for (const auto& [path, x] : paths_h[s])
        if (path.actions == chunk) add_mass(given, path, x / q);
      Option nominal = nominal_option(mdp, given, h);
      if (reaches_outside(mdp, r.start, nominal.next)) r.chunked_defined = false;
      r.chunks[s][chunk] = {q, nominal, Q(0)};
      model[static_cast<std::size_t>(s)].push_back(nominal);
    }
  if (r.chunked_defined) {
    auto v = extreme_values(model, true);
    std::vector<std::vector<Option>> covered(static_cast<std::size_t>(S)), firsts(static_cast<std::size_t>(S));
    bool executable = true;
    for (auto& [s, rows] : r.chunks) {
      r.vhat_plus_ac[s] = v[static_cast<std::size_t>(s)];
      std::set<int> first;
      for (auto& [chunk, row] : rows) {
        row.q = option_value(row.nominal, v);
        if (row.q != v[static_cast<std::size_t>(s)]) continue;
        r.pi_plus_ac[s].push_back(chunk);
        if (auto o = blind_option(mdp, s, chunk))
          covered[static_cast<std::size_t>(s)].push_back(*o);
        else
          executable = false;
        first.insert(chunk[0]);
      }
      for (int a : first) firsts[static_cast<std::size_t>(s)].push_back(action_option(mdp, s, a));
    }
    if (executable) r.v_plus_ac = executed(mdp, covered, h, true);
    r.v_bullet = executed(mdp, firsts, 1, false);
  }
  r.v_star_ac = executed(mdp, std::vector<std::vector<Option>>(static_cast<std::size_t>(S)), h, true);
  // Qhat+_n (eq:nsp): one option per (s_t, a_t) in the data.
  Model nmodel(static_cast<std::size_t>(S));
  std::map<int, std::vector<int>> option_action;
  for (const auto& [s, p] : r.start) {
    std::map<int, Q> first;
    for (const auto& [path, q] : paths_n[s]) add_mass(first, path.actions[0], q);
    for (const auto& [a, q] : first) {
      PathLaw given;
      for (const auto& [path, x] : paths_n[s])
        if (path.actions[0] == a) add_mass(given, path, x / q);
      Option nominal = nominal_option(mdp, given, n);
      if (reaches_outside(mdp, r.start, nominal.next)) r.nstep_defined = false;
      nmodel[static_cast<std::size_t>(s)].push_back(nominal);
      option_action[s].push_back(a);
    }
  }
  if (r.nstep_defined) {
    auto v = extreme_values(nmodel, true);
    std::vector<std::vector<Option>> covered(static_cast<std::size_t>(S));
    for (const auto& [s, actions] : option_action) {
      r.vhat_plus_n[s] = v[static_cast<std::size_t>(s)];
      for (std::size_t i = 0; i < actions.size(); ++i) {
        const Q q = option_value(nmodel[static_cast<std::size_t>(s)][i], v);
        r.q_plus_n[{s, actions[i]}] = q;
        if (q == v[static_cast<std::size_t>(s)]) {
          r.pi_plus_n[s].push_back(actions[i]);
          covered[static_cast<std::size_t>(s)].push_back(action_option(mdp, s, actions[i]));
        }
      }
    }
    r.v_plus_n = executed(mdp, covered, 1, false);
  }
  // Vhat_ac and V_ac (thm:bcvbias): the behaviour's chunk step, nominal and open-loop.
  Model bmodel(static_cast<std::size_t>(S));
  std::vector<std::vector<Option>> open(static_cast<std::size_t>(S));
  for (const auto& [s, p] : r.start) {
    Option nominal = nominal_option(mdp, paths_h[s], h);
    if (reaches_outside(mdp, r.start, nominal.next)) r.vhat_ac_defined = false;
    bmodel[static_cast<std::size_t>(s)].push_back(nominal);
    if (auto o = open_loop_law(mdp, paths_h[s]))
      open[static_cast<std::size_t>(s)].push_back(nominal_option(mdp, *o, h));
  }
  if (r.vhat_ac_defined) {
    auto v = extreme_values(bmodel, true);
    for (const auto& [s, p] : r.start) r.vhat_ac[s] = v[static_cast<std::size_t>(s)];
  }
  if (r.open_loop_defined) r.v_ac = executed(mdp, open, h, true);
  return r;
}

}  // namespace olc::reference
