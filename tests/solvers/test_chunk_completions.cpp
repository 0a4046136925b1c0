// Chunk-executed values at uncovered states range over chunk completions
// (docs/values.md): checked by hand on a small instance and against a brute
// force over every deterministic stationary completion, written without the
// product's rollouts or solvers.
#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <random>

#include "mdp/json_io.hpp"
#include "solvers/chunk_values.hpp"

using namespace olc;

namespace test_chunk_completions {
namespace {

// A: a -> B, B: a -> W (reward 0); W: x -> X1 or X2 (1/2 each); X1: u -> A with
// reward 1, v -> A with 0; X2 the other way round. gamma = 1/2, h = 2, the
// chunk policy plays (a, a) at A and nothing at W, X1, X2.
// Blind chunks from W are (x, u) or (x, v): each earns gamma * 1/2 = 1/4 and
// lands in A, so V(W) = 1/4 + V(A)/4 and V(A) = V(W)/4: V(A) = 1/15, V(W) =
// 4/15 for every completion. Single actions at W, X1, X2 could react to the
// coin and earn 1/2 per cycle (V(A) up to 2/15), or never collect (0).
TEST(ChunkCompletions, HandComputedInstance) {
  auto instance = read_instance_string(R"({"gamma": "1/2", "h": 2, "states": ["A", "B", "W", "X1", "X2"],
    "actions": ["a", "x", "u", "v"],
    "transitions": {"A": {"a": {"B": 1}}, "B": {"a": {"W": 1}}, "W": {"x": {"X1": "1/2", "X2": "1/2"}},
                    "X1": {"u": {"A": 1}, "v": {"A": 1}}, "X2": {"u": {"A": 1}, "v": {"A": 1}}},
    "rewards": {"X1": {"u": 1}, "X2": {"v": 1}},
    "data": {"components": [{"weight": 1, "start": {"A": 1}, "policy": {"A": {"a": 1}, "B": {"a": 1}}}]}})");
  const auto& mdp = instance.mdp;
  auto chunk = chunk_policy_value(mdp, {{0, {{0, 0}}}});
  EXPECT_EQ(chunk.lo[0], Rational(1, 15));
  EXPECT_EQ(chunk.hi[0], Rational(1, 15));
  EXPECT_EQ(chunk.lo[2], Rational(4, 15));
  EXPECT_EQ(chunk.hi[2], Rational(4, 15));
  EXPECT_EQ(chunk.uncovered, std::vector<int>{2});  // W; B, X1, X2 are passed inside chunks
  // The same policy's first actions executed closed loop: single-step completions.
  auto single = closed_loop_value(mdp, std::map<int, std::vector<int>>{{0, {0}}});
  EXPECT_EQ(single.lo[0], 0);
  EXPECT_EQ(single.hi[0], Rational(2, 15));
}

// --- The brute-force reference ---

struct Rollout {
  Rational reward, discount;
  std::map<int, Rational> law;
};

// Every path of the chunk from `s`, with its probability; nullopt when some
// path meets a state where the chunk's action is unavailable.
std::optional<Rollout> rollout_by_paths(const Mdp<Rational>& mdp, int s, const std::vector<int>& chunk) {
  Rollout out{0, 1, {}};
  bool ok = true;
  std::function<void(int, std::size_t, Rational, Rational)> walk = [&](int x, std::size_t k, Rational p,
                                                                       Rational discount) {
    if (!ok) return;
    if (k == chunk.size()) {
      out.law[x] += p;
      return;
    }
    const int a = chunk[k];
    if (mdp.transitions[mdp.index(x, a)].empty()) {
      ok = false;
      return;
    }
    out.reward += discount * p * mdp.rewards[mdp.index(x, a)];
    for (const auto& t : mdp.transitions[mdp.index(x, a)]) walk(t.next, k + 1, p * t.probability, discount * mdp.gamma);
  };
  walk(s, 0, Rational(1), Rational(1));
  for (std::size_t k = 0; k < chunk.size(); ++k) out.discount *= mdp.gamma;
  if (!ok) return std::nullopt;
  return out;
}

// V = R + d P V for one rollout per state, by Gauss-Jordan elimination.
std::vector<Rational> solve_exactly(const std::vector<Rollout>& choice) {
  const std::size_t n = choice.size();
  std::vector<std::vector<Rational>> m(n, std::vector<Rational>(n + 1, Rational(0)));
  for (std::size_t s = 0; s < n; ++s) {
    m[s][s] = 1;
    for (const auto& [t, p] : choice[s].law) m[s][static_cast<std::size_t>(t)] -= choice[s].discount * p;
    m[s][n] = choice[s].reward;
  }
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    while (m[pivot][c] == 0) ++pivot;
    std::swap(m[c], m[pivot]);
    for (std::size_t r = 0; r < n; ++r) {
      if (r == c || m[r][c] == 0) continue;
      const Rational f = m[r][c] / m[c][c];
      for (std::size_t k = c; k <= n; ++k) m[r][k] -= f * m[c][k];
    }
  }
  std::vector<Rational> v(n);
  for (std::size_t s = 0; s < n; ++s) v[s] = m[s][n] / m[s][s];
  return v;
}

std::vector<std::vector<int>> all_chunks(int actions, int h) {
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

struct Extremes {
  std::vector<Rational> lo, hi;
  bool defined = true;  // every free state has an executable chunk
};

// Min and max over every assignment: a listed chunk at each covered state,
// any executable chunk of A^h at each free one.
Extremes brute_force(const Mdp<Rational>& mdp, int h, const std::map<int, std::vector<std::vector<int>>>& covered) {
  const int n = mdp.num_states();
  std::vector<std::vector<Rollout>> choices(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) {
    auto it = covered.find(s);
    for (const auto& c : it != covered.end() ? it->second : all_chunks(mdp.num_actions(), h))
      if (auto r = rollout_by_paths(mdp, s, c)) choices[static_cast<std::size_t>(s)].push_back(*r);
    if (choices[static_cast<std::size_t>(s)].empty()) return {{}, {}, false};
  }
  Extremes out;
  std::vector<std::size_t> pick(static_cast<std::size_t>(n), 0);
  for (bool first = true;; first = false) {
    std::vector<Rollout> choice;
    for (int s = 0; s < n; ++s)
      choice.push_back(choices[static_cast<std::size_t>(s)][pick[static_cast<std::size_t>(s)]]);
    auto v = solve_exactly(choice);
    if (first) {
      out.lo = out.hi = v;
    } else {
      for (std::size_t s = 0; s < v.size(); ++s)
        out.lo[s] = std::min(out.lo[s], v[s]), out.hi[s] = std::max(out.hi[s], v[s]);
    }
    std::size_t s = 0;
    while (s < pick.size() && ++pick[s] == choices[s].size()) pick[s++] = 0;
    if (s == pick.size()) break;
  }
  return out;
}

Mdp<Rational> random_mdp(std::mt19937_64& rng, int& h) {
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int S = uniform(2, 4), A = 2;
  h = uniform(1, 2);
  std::vector<std::string> states, actions{"a0", "a1"};
  for (int s = 0; s < S; ++s) states.push_back("s" + std::to_string(s));
  auto mdp = make_mdp<Rational>(states, actions, Rational(uniform(1, 9), 10));
  for (int s = 0; s < S; ++s) {
    const int unavailable = uniform(0, 3) == 0 ? uniform(0, A - 1) : -1;  // at most one, so one stays
    for (int a = 0; a < A; ++a) {
      if (a == unavailable) continue;
      const int den = uniform(1, 3);
      std::vector<int> counts(static_cast<std::size_t>(S), 0);
      for (int k = 0; k < den; ++k) ++counts[static_cast<std::size_t>(uniform(0, S - 1))];
      for (int t = 0; t < S; ++t)
        if (counts[static_cast<std::size_t>(t)])
          set_transition(mdp, s, a, t, Rational(counts[static_cast<std::size_t>(t)], den));
      set_reward(mdp, s, a, Rational(uniform(0, 4), 4));
    }
  }
  return mdp;
}

}  // namespace

// V+_ac-style chunk policies (some states covered, with ties) and V*_ac
// (every state free): the product's extremes equal the brute force exactly.
TEST(ChunkCompletions, AgreeWithBruteForceOverEveryCompletion) {
  int compared = 0, with_free_states = 0, undefined = 0, star_compared = 0;
  for (std::uint64_t seed = 0; seed < 420; ++seed) {
    std::mt19937_64 rng(seed);
    int h = 1;
    auto mdp = random_mdp(rng, h);
    std::map<int, std::vector<std::vector<int>>> covered;
    const auto chunks = all_chunks(mdp.num_actions(), h);
    for (int s = 0; s < mdp.num_states(); ++s) {
      if (std::uniform_int_distribution<int>(0, 2)(rng) == 0) continue;  // free
      for (const auto& c : chunks)
        if (rollout_by_paths(mdp, s, c) && std::uniform_int_distribution<int>(0, 1)(rng)) covered[s].push_back(c);
    }
    const auto reference = brute_force(mdp, h, covered);
    if (!reference.defined) {
      ++undefined;
      EXPECT_THROW(chunk_policy_value(mdp, covered, h), UndefinedQuantity) << "seed " << seed;
      continue;
    }
    ++compared;
    if (static_cast<int>(covered.size()) < mdp.num_states()) ++with_free_states;
    auto value = chunk_policy_value(mdp, covered, h);
    for (int s = 0; s < mdp.num_states(); ++s) {
      EXPECT_EQ(value.lo[static_cast<std::size_t>(s)], reference.lo[static_cast<std::size_t>(s)]) << "seed " << seed;
      EXPECT_EQ(value.hi[static_cast<std::size_t>(s)], reference.hi[static_cast<std::size_t>(s)]) << "seed " << seed;
    }
    const auto free_everywhere = brute_force(mdp, h, {});
    if (!free_everywhere.defined) {
      EXPECT_THROW(optimal_chunk_value(mdp, h), UndefinedQuantity) << "seed " << seed;
      continue;
    }
    auto v_star_ac = optimal_chunk_value(mdp, h);
    ++star_compared;
    for (int s = 0; s < mdp.num_states(); ++s)
      EXPECT_EQ(v_star_ac.V[static_cast<std::size_t>(s)], free_everywhere.hi[static_cast<std::size_t>(s)])
          << "seed " << seed;
  }
  EXPECT_GE(compared, 300);
  EXPECT_GE(with_free_states, 200);
  EXPECT_GE(star_compared, 350);
  std::cout << "[completions] " << compared << " instances compared (" << with_free_states << " with free states, "
            << star_compared << " with V*_ac), " << undefined << " with a state where no chunk runs blind\n";
}

}  // namespace test_chunk_completions
