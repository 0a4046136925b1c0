// Small random instances written as olc-mdp/1 JSON text, with what the
// shared generator never makes: unavailable actions, terminal states, data
// that leaves the states it starts from (uncovered states), blind execution
// that meets an unavailable action (P°_D undefined), rewards outside [0, 1],
// and n != h. The data is recorded episodes or segments (their empirical
// transitions differ from T) or a mixture of Markov and open-loop components.
// For recorded data the reference reads the windows from the JSON itself,
// not from the product's reader.
#pragma once

#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "tests/reference/brute_force.hpp"

namespace olc::reference {

enum class RecordedKind { episodes, segments, components };

inline const char* recorded_name(RecordedKind k) {
  return k == RecordedKind::episodes   ? "recorded episodes"
         : k == RecordedKind::segments ? "recorded segments"
                                       : "sparse components";
}

struct Recorded {
  std::string json;
  // The MDP as the generator wrote it (terminal states absorbing under every
  // action with reward 0), built without the product's reader.
  Mdp<Q> mdp;
  int h = 1, n = 1;
  RecordedKind kind;
  // Recorded data: every window (segment of L = max(h, n) steps) with its weight.
  std::vector<std::pair<Path, Q>> windows;
};

namespace recorded_detail {

// Built by appending: GCC 12 warns falsely (-Wrestrict) on a literal + std::string&&.
inline std::string name(char prefix, int i) {
  std::string out(1, prefix);
  out += std::to_string(i);
  return out;
}

inline std::string fraction(int p, int q) {
  std::string out = std::to_string(p);
  out += '/';
  out += std::to_string(q);
  return out;
}

}  // namespace recorded_detail

inline Recorded random_recorded(RecordedKind kind, std::uint64_t seed) {
  using recorded_detail::fraction;
  using recorded_detail::name;
  std::mt19937_64 rng(seed * 104729 + static_cast<std::uint64_t>(kind) * 31 + 5);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int S = uniform(2, 4), A = 2;
  const int h = uniform(1, 3), n = uniform(1, 3), L = std::max(h, n);
  const int terminal = S >= 3 && uniform(0, 2) == 0 ? S - 1 : -1;
  nlohmann::json j;
  const int gamma = uniform(0, 9);
  j["gamma"] = fraction(gamma, 10);
  j["h"] = h;
  j["n"] = n;
  for (int s = 0; s < S; ++s) j["states"].push_back(name('s', s));
  for (int a = 0; a < A; ++a) j["actions"].push_back(name('a', a));
  if (terminal >= 0) j["terminal"].push_back(name('s', terminal));
  // available[s][a] and T's support, kept for the walks below.
  std::vector<std::vector<std::vector<int>>> next(static_cast<std::size_t>(S),
                                                  std::vector<std::vector<int>>(static_cast<std::size_t>(A)));
  j["transitions"] = nlohmann::json::object();
  j["rewards"] = nlohmann::json::object();
  const std::vector<std::string> rewards{"-1/2", "0", "1/4", "1/2", "3/4", "1", "0"};
  const std::vector<Q> reward_values{Q(-1) / 2, Q(0), Q(1) / 4, Q(1) / 2, Q(3) / 4, Q(1), Q(0)};
  std::vector<std::string> state_names, action_names;
  for (int s = 0; s < S; ++s) state_names.push_back(name('s', s));
  for (int a = 0; a < A; ++a) action_names.push_back(name('a', a));
  Mdp<Q> own;
  own.state_names = state_names;
  own.action_names = action_names;
  own.gamma = Q(gamma) / 10;
  own.transitions.assign(static_cast<std::size_t>(S * A), {});
  own.rewards.assign(static_cast<std::size_t>(S * A), Q(0));
  if (terminal >= 0) {
    own.terminal.assign(static_cast<std::size_t>(S), 0);
    own.terminal[static_cast<std::size_t>(terminal)] = 1;
  }
  for (int s = 0; s < S; ++s) {
    if (s == terminal) {
      for (int a = 0; a < A; ++a) {
        next[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)] = {s};
        own.transitions[static_cast<std::size_t>(s * A + a)].push_back({s, Q(1)});
      }
      continue;
    }
    const int always = uniform(0, A - 1);
    for (int a = 0; a < A; ++a) {
      if (a != always && uniform(0, 3) == 0) continue;  // unavailable
      const int den = uniform(1, 4);
      std::vector<int> counts(static_cast<std::size_t>(S), 0);
      for (int k = 0; k < den; ++k) ++counts[static_cast<std::size_t>(uniform(0, S - 1))];
      for (int t = 0; t < S; ++t)
        if (counts[static_cast<std::size_t>(t)]) {
          j["transitions"][name('s', s)][name('a', a)][name('s', t)] =
              fraction(counts[static_cast<std::size_t>(t)], den);
          next[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)].push_back(t);
          own.transitions[static_cast<std::size_t>(s * A + a)].push_back(
              {t, Q(counts[static_cast<std::size_t>(t)]) / den});
        }
      const int r = uniform(0, 6);
      j["rewards"][name('s', s)][name('a', a)] = rewards[static_cast<std::size_t>(r)];
      own.rewards[static_cast<std::size_t>(s * A + a)] = reward_values[static_cast<std::size_t>(r)];
    }
  }
  auto available = [&](int s) {
    std::vector<int> out;
    for (int a = 0; a < A; ++a)
      if (!next[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)].empty()) out.push_back(a);
    return out;
  };
  // A walk: available actions uniformly, next states uniformly over T's
  // support (so the recorded frequencies need not follow T).
  auto walk = [&](int start, int length) {
    Path p{{start}, {}};
    for (int k = 0; k < length; ++k) {
      auto acts = available(p.states.back());
      const int a = acts[static_cast<std::size_t>(uniform(0, static_cast<int>(acts.size()) - 1))];
      const auto& t = next[static_cast<std::size_t>(p.states.back())][static_cast<std::size_t>(a)];
      p.actions.push_back(a);
      p.states.push_back(t[static_cast<std::size_t>(uniform(0, static_cast<int>(t.size()) - 1))]);
    }
    return p;
  };
  auto to_json = [&](const Path& p, int weight) {
    nlohmann::json e;
    for (int s : p.states) e["states"].push_back(name('s', s));
    for (int a : p.actions) e["actions"].push_back(name('a', a));
    e["weight"] = weight;
    return e;
  };
  Recorded out;
  out.kind = kind;
  if (kind == RecordedKind::episodes) {
    for (int e = 0, count = uniform(1, 3); e < count; ++e) {
      const Path p = walk(uniform(0, S - 1), L + uniform(0, 3 * S));
      const int weight = uniform(1, 3);
      j["data"]["episodes"].push_back(to_json(p, weight));
      for (std::size_t t = 0; t + static_cast<std::size_t>(L) <= p.actions.size(); ++t)
        out.windows.push_back({Path{std::vector<int>(p.states.begin() + static_cast<long>(t),
                                                     p.states.begin() + static_cast<long>(t) + L + 1),
                                    std::vector<int>(p.actions.begin() + static_cast<long>(t),
                                                     p.actions.begin() + static_cast<long>(t) + L)},
                               Q(weight)});
    }
  } else if (kind == RecordedKind::segments) {
    for (int s = 0; s < S; ++s) {
      if (s != 0 && uniform(0, 3) == 0) continue;  // no data from s: maybe uncovered
      for (int i = 0, count = uniform(1, 3); i < count; ++i) {
        const Path p = walk(s, L);
        const int weight = uniform(1, 3);
        j["data"]["segments"].push_back(to_json(p, weight));
        out.windows.push_back({p, Q(weight)});
      }
    }
  } else {
    const int components = uniform(1, 2);
    for (int i = 0; i < components; ++i) {
      nlohmann::json c;
      c["weight"] = fraction(1, components);
      for (int s = 0; s < S; ++s) c["start"][name('s', s)] = fraction(1, S);
      if (uniform(0, 1) == 0) {  // a stationary policy over the available actions
        for (int s = 0; s < S; ++s) {
          auto acts = available(s);
          if (acts.size() == 1 || uniform(0, 1) == 0) {
            c["policy"][name('s', s)]
             [name('a', acts[static_cast<std::size_t>(uniform(0, static_cast<int>(acts.size()) - 1))])] = 1;
          } else {
            const int third = uniform(1, 2);
            c["policy"][name('s', s)][name('a', acts[0])] = fraction(third, 3);
            c["policy"][name('s', s)][name('a', acts[1])] = fraction(3 - third, 3);
          }
        }
      } else {  // open-loop chunks, each executable blind from its start
        for (int s = 0; s < S; ++s) {
          const int count = uniform(1, 2);
          for (int k = 0; k < count; ++k) {
            std::vector<int> reach{s};
            nlohmann::json chunk;
            for (int step = 0; step < L; ++step) {
              std::vector<int> ok;
              for (int a = 0; a < A; ++a) {
                bool everywhere = true;
                for (int x : reach)
                  everywhere = everywhere && !next[static_cast<std::size_t>(x)][static_cast<std::size_t>(a)].empty();
                if (everywhere) ok.push_back(a);
              }
              const int a = ok.empty() ? uniform(0, A - 1)
                                       : ok[static_cast<std::size_t>(uniform(0, static_cast<int>(ok.size()) - 1))];
              chunk.push_back(name('a', a));
              std::vector<int> after;
              for (int x : reach)
                for (int y : next[static_cast<std::size_t>(x)][static_cast<std::size_t>(a)])
                  if (std::find(after.begin(), after.end(), y) == after.end()) after.push_back(y);
              reach = after;
            }
            c["chunks"][name('s', s)].push_back({{"actions", chunk}, {"p", fraction(1, count)}});
          }
        }
      }
      j["data"]["components"].push_back(c);
    }
  }
  out.json = j.dump();
  out.mdp = std::move(own);
  out.h = h, out.n = n;
  return out;
}

// P_D read from the windows of recorded data: P_D(s_t) their weighted share,
// P_D(. | s_t) the weighted windows from s_t, cut to `length` steps.
inline DataLaw windows_law(const std::vector<std::pair<Path, Q>>& windows) {
  DataLaw law;
  Q total(0);
  for (const auto& [p, w] : windows) total = total + w;
  for (const auto& [p, w] : windows) add_mass(law.start, p.states[0], w / total);
  law.paths = [&windows](int start, int length) {
    PathLaw out;
    Q from(0);
    for (const auto& [p, w] : windows)
      if (p.states[0] == start) from = from + w;
    for (const auto& [p, w] : windows) {
      if (p.states[0] != start) continue;
      add_mass(out,
               Path{std::vector<int>(p.states.begin(), p.states.begin() + length + 1),
                    std::vector<int>(p.actions.begin(), p.actions.begin() + length)},
               w / from);
    }
    return out;
  };
  return law;
}

}  // namespace olc::reference
