// The utility lemmas, on the product's own quantities: the distributions,
// total variation, mixtures and closed forms the theorems' proofs apply them
// to (mdp/distributions.hpp, mdp/chunk_tree.hpp, properties/), each checked at
// hand-computed points and, on random exact instances, against the lemma and
// an independent computation of the same quantity.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "mdp/json_io.hpp"
#include "mdp/random_instances.hpp"
#include "properties/bounds.hpp"
#include "properties/open_loop_mix.hpp"
#include "properties/shortcuts.hpp"
#include "properties/suboptimality.hpp"
#include "solvers/chunk_values.hpp"
#include "support/instances.hpp"
#include "support/representations.hpp"

using namespace olc;

namespace test_lemmas {
namespace {

// A chunk leaf's distribution as the map the expectations are written in.
StateDistribution<Rational> as_map(const SparseDistribution<Rational>& d) { return {d.begin(), d.end()}; }

constexpr int A = 0, B = 1, C = 2, u = 0, v = 1;

template <class K>
std::map<K, Rational> nonzero(std::map<K, Rational> d) {
  std::erase_if(d, [](const auto& entry) { return entry.second == 0; });
  return d;
}

// E_d[f] for a law d on states or on (state, action) pairs.
template <class K, class F>
Rational expectation(const std::map<K, Rational>& d, F f) {
  Rational sum(0);
  for (const auto& [key, p] : d) sum += p * f(key);
  return sum;
}

// The law of the action a_{t+k}: (s_{t+k}, a_{t+k}) mapped to its action.
std::map<int, Rational> action_law(const StateActionDistribution<Rational>& d) {
  std::map<int, Rational> out;
  for (const auto& [xa, p] : d) add_to(out, xa.second, p);
  return out;
}

// The law of s_{t+k}: (s_{t+k}, a_{t+k}) mapped to its state.
std::map<int, Rational> state_law(const StateActionDistribution<Rational>& d) {
  std::map<int, Rational> out;
  for (const auto& [xa, p] : d) add_to(out, xa.first, p);
  return out;
}

// P_D(a_{t:t+h} | s_t) from the product's chunk tree.
std::map<std::vector<int>, Rational> chunk_law(const Mdp<Rational>& mdp, const DataDistribution<Rational>& data,
                                               int start, int h) {
  std::map<std::vector<int>, Rational> out;
  for_each_supported_chunk(mdp, data, start, h,
                           [&](const ChunkLeaf<Rational>& leaf) { out.emplace(leaf.actions, leaf.probability); });
  return out;
}

// The triangular discrimination sum (p - q)^2 / (p + q), the f-divergence of
// f(t) = (t - 1)^2 / (t + 1): finite for any two laws.
template <class K>
Rational triangular(const std::map<K, Rational>& p, const std::map<K, Rational>& q) {
  std::map<K, std::pair<Rational, Rational>> both;
  for (const auto& [k, x] : p) both[k].first = x;
  for (const auto& [k, y] : q) both[k].second = y;
  Rational sum(0);
  for (const auto& [k, xy] : both)
    if (xy.first + xy.second != 0) sum += (xy.first - xy.second) * (xy.first - xy.second) / (xy.first + xy.second);
  return sum;
}

DataDistribution<Rational> only_component(const DataDistribution<Rational>& data, std::size_t i) {
  DataDistribution<Rational> out = data;
  out.components = {data.components[i]};
  out.components[0].weight = 1;
  return out;
}

// A --u--> {B, C} half each, A --v--> {B: 1/4, C: 3/4}, B, C --> A; the data
// plays u and v half each at A, u at B, v at C. h = 2, gamma = 9/10.
Instance<Rational> tilted_fork() {
  return read_instance_string(R"({"gamma": "9/10", "h": 2, "states": ["A", "B", "C"], "actions": ["u", "v"],
    "transitions": {"A": {"u": {"B": "1/2", "C": "1/2"}, "v": {"B": "1/4", "C": "3/4"}},
                    "B": {"u": {"A": 1}, "v": {"A": 1}}, "C": {"u": {"A": 1}, "v": {"A": 1}}},
    "rewards": {"B": {"u": 1}},
    "data": {"components": [{"weight": 1, "start": {"A": 1},
             "policy": {"A": {"u": "1/2", "v": "1/2"}, "B": {"u": 1}, "C": {"v": 1}}}]}})");
}

}  // namespace

// lemma:mvp-cp, as thm:ssf-bound's proof uses it: D = beta D* + (1 - beta) D°
// given s_t; for a chunk c in supp(P_D*(. | s_t)),
//   P_D(. | s_t, c) = (1 - alpha~(c)) P_D*(. | s_t, c) + alpha~(c) P_D°(. | s_t, c),
//   alpha~(c) = (1 - beta) P_D°(c | s_t) / P_D(c | s_t),
// and some such c has alpha~(c) <= alpha(s_t) (properties/open_loop_mix.hpp).
// (The printed proof "integrates" with alpha_hat(y) pulled out as a constant;
// the argument that some y has P1(y) <= P2(y) does not need it.)
//
// By hand on the fork (h = 2): D* (weight 1/2, flagged optimal) plays u at A
// and B, v at C: chunks (u,u) and (u,v), 1/2 each, (u,u) revealing s_{t+1} = B.
// D° (weight 1/2): chunks (u,u) 1/2, (v,u) 1/4, (v,v) 1/4. beta = 1/2,
// alpha_hat = P_D°[(u,u) or (u,v)] = 1/2, alpha = (1/4)/(1/2 + 1/4) = 1/3.
// P_D((u,u)) = 1/4 + 1/4 = 1/2, alpha~((u,u)) = (1/4)/(1/2) = 1/2 > alpha;
// P_D((u,v)) = 1/4, alpha~((u,v)) = 0 <= alpha. P_D(s_{t+1} | (u,u)) =
// 1/2 {B: 1} + 1/2 {B: 1/2, C: 1/2} = {B: 3/4, C: 1/4}; P_D(s_{t+1} | (u,v)) = {C: 1}.
TEST(LemmaMvpCp, FlaggedMixByHand) {
  auto instance = read_instance_string(test::fork_mdp(R"({"components": [
      {"weight": "1/2", "optimal": true, "start": {"A": 1}, "policy": {"A": {"u": 1}, "B": {"u": 1}, "C": {"v": 1}}},
      {"weight": "1/2", "start": {"A": 1}, "chunks": {"A": [{"actions": ["u", "u"], "p": "1/2"},
          {"actions": ["v", "u"], "p": "1/4"}, {"actions": ["v", "v"], "p": "1/4"}]}}]})"));
  const auto& mdp = instance.mdp;
  auto mix = open_loop_mix(mdp, instance.data, 2);
  ASSERT_TRUE(mix.decomposable) << mix.not_decomposable;
  const auto& at = mix.per_state.at(A);
  EXPECT_EQ(at.beta, Rational(1, 2));
  EXPECT_EQ(at.alpha_hat, Rational(1, 2));
  EXPECT_EQ(at.alpha, Rational(1, 3));
  EXPECT_EQ(mix.alpha, Rational(1, 3));
  std::map<std::vector<int>, StateDistribution<Rational>> next_state;
  std::map<std::vector<int>, Rational> probability;
  for_each_supported_chunk(mdp, instance.data, A, 2, [&](const ChunkLeaf<Rational>& leaf) {
    probability[leaf.actions] = leaf.probability;
    next_state[leaf.actions] = as_map(scaled(leaf.joint[1], 1 / leaf.probability));
  });
  EXPECT_EQ(
      probability,
      (std::map<std::vector<int>, Rational>{
          {{u, u}, Rational(1, 2)}, {{u, v}, Rational(1, 4)}, {{v, u}, Rational(1, 8)}, {{v, v}, Rational(1, 8)}}));
  const std::vector<int> uu{u, u}, uv{u, v};
  EXPECT_EQ(next_state[uu], (StateDistribution<Rational>{{B, Rational(3, 4)}, {C, Rational(1, 4)}}));
  EXPECT_EQ(next_state[uv], (StateDistribution<Rational>{{C, Rational(1)}}));
  const auto open = chunk_law(mdp, mix.open_loop, A, 2);
  EXPECT_EQ(open.count(uv), 0u);
  // alpha~ of the two D* chunks: 1/2 > alpha, 0 <= alpha.
  EXPECT_EQ((1 - at.beta) * open.at(uu) / probability.at(uu), Rational(1, 2));
}

// lemma:mvp-cp on random flagged D* + D° mixes: the mixture identity at every
// step h' = 0..h from three separate walks of the product's chunk tree (on D,
// D*, D°), and the lemma's chunk with alpha~ <= alpha(s_t).
TEST(LemmaMvpCp, RandomFlaggedMixes) {
  int states = 0, overlapping = 0, some_above = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    auto instance = test::random_instance_of(test::Representation::flagged_mix, seed);
    const auto& mdp = instance.mdp;
    const int h = instance.h;
    auto mix = open_loop_mix(mdp, instance.data, h);
    ASSERT_TRUE(mix.decomposable) << "seed " << seed;
    for (const auto& [s, at] : mix.per_state) {
      std::map<std::vector<int>, ChunkLeaf<Rational>> in_d, in_star, in_open;
      // The start by value: clang 14 cannot capture a structured binding.
      auto collect = [&, start = s](const DataDistribution<Rational>& d, auto& into) {
        if (start_distribution(d).count(start))
          for_each_supported_chunk(mdp, d, start, h,
                                   [&](const ChunkLeaf<Rational>& leaf) { into.emplace(leaf.actions, leaf); });
      };
      collect(instance.data, in_d);
      collect(mix.star, in_star);
      collect(mix.open_loop, in_open);
      if (in_star.empty()) continue;
      ++states;
      bool found = false, above = false;
      for (const auto& [chunk, star_leaf] : in_star) {
        ASSERT_TRUE(in_d.count(chunk)) << "seed " << seed;
        const auto& leaf = in_d.at(chunk);
        const Rational open_p = in_open.count(chunk) ? in_open.at(chunk).probability : Rational(0);
        // P_D(c) = beta P_D*(c) + (1 - beta) P_D°(c).
        ASSERT_EQ(leaf.probability, at.beta * star_leaf.probability + (1 - at.beta) * open_p) << "seed " << seed;
        const Rational tilde = (1 - at.beta) * open_p / leaf.probability;
        for (int k = 0; k <= h; ++k) {
          StateDistribution<Rational> mixed =
              as_map(scaled(star_leaf.joint[static_cast<std::size_t>(k)], (1 - tilde) / star_leaf.probability));
          if (open_p != 0)
            for (const auto& [x, q] : in_open.at(chunk).joint[static_cast<std::size_t>(k)])
              add_to(mixed, x, tilde * q / open_p);
          ASSERT_EQ(as_map(scaled(leaf.joint[static_cast<std::size_t>(k)], 1 / leaf.probability)), mixed)
              << "seed " << seed << " step " << k;
        }
        if (tilde <= at.alpha) found = true;
        if (tilde > at.alpha) above = true;
      }
      EXPECT_TRUE(found) << "seed " << seed << " state " << s;
      if (at.alpha_hat > 0) ++overlapping;
      if (above) ++some_above;
    }
  }
  std::cout << "[lemma:mvp-cp] " << states << " start states with D* chunks, " << overlapping << " with alpha_hat > 0, "
            << some_above << " with a chunk whose alpha~ exceeds alpha\n";
  EXPECT_GE(states, 300);
  EXPECT_GE(overlapping, 100);
  EXPECT_GE(some_above, 50);  // where the lemma's choice of chunk matters
}

// lemma:ttvbf: f, g: X -> [0, 1], TV(P, Q) <= eps, |f - g| <= delta on
// supp(P) and supp(Q): |E_P f - E_Q g| <= (1 - eps) delta + eps.
//
// By hand, the product's total_variation: P = {0: 1/2, 1: 1/2}, Q = {1: 1/4,
// 2: 3/4}: TV = (1/2 + 1/4 + 3/4)/2 = 3/4. f = (1, 1/2, 0), g = (0, 1/4, 1):
// E_P f = 3/4, E_Q g = 1/16 + 3/4 = 13/16, delta = |1/2 - 1/4| = 1/4 (x = 1
// only): 1/16 <= (1/4)(1/4) + 3/4 = 13/16. Disjoint P = {0: 1}, Q = {1: 1}
// with f(0) = 1, g(1) = 0: both sides 1 (the bound is attained).
TEST(LemmaTtvbf, TotalVariationByHand) {
  const std::map<int, Rational> p{{0, Rational(1, 2)}, {1, Rational(1, 2)}},
      q{{1, Rational(1, 4)}, {2, Rational(3, 4)}};
  const Rational eps = total_variation(p, q);
  EXPECT_EQ(eps, Rational(3, 4));
  const std::vector<Rational> f{1, Rational(1, 2), 0}, g{0, Rational(1, 4), 1};
  const Rational lhs = abs_value(expectation(p, [&](int x) { return f[static_cast<std::size_t>(x)]; }) -
                                 expectation(q, [&](int x) { return g[static_cast<std::size_t>(x)]; }));
  EXPECT_EQ(lhs, Rational(1, 16));
  EXPECT_LE(lhs, (1 - eps) * Rational(1, 4) + eps);
  EXPECT_EQ(total_variation(std::map<int, Rational>{{0, 1}}, std::map<int, Rational>{{1, 1}}), Rational(1));
}

// lemma:ttvbf as thm:bcvbias's proof uses it, on the fork (f = g = r at step
// h' = 1, delta = 0). By hand: P_D(s_1, a_1 | A) = {(B,u): 1/2, (C,v): 1/2},
// P°_D uniform 1/4 on {B, C} x {u, v}: eps = (1/4 + 1/4 + 1/4 + 1/4)/2 = 1/2;
// E_D r = 1/2 r(B,u) = 1/2, E_D° r = (r(B,u) + r(C,u))/4 = 5/16. The chunk's
// reward terms differ by gamma (1/2 - 5/16) = 27/160 <= gamma eps = 9/20.
TEST(LemmaTtvbf, ForkRewardTermByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  const auto& mdp = instance.mdp;
  auto data = data_marginals(mdp, instance.data, A, 2);
  auto open = open_loop_marginals(mdp, instance.data, A, 2);
  const Rational eps = total_variation(open.state_action[1], data.state_action[1]);
  EXPECT_EQ(eps, Rational(1, 2));
  auto reward = [&](const std::pair<int, int>& xa) { return mdp.reward(xa.first, xa.second); };
  EXPECT_EQ(expectation(data.state_action[1], reward), Rational(1, 2));
  EXPECT_EQ(expectation(open.state_action[1], reward), Rational(5, 16));
  const Rational gap = expected_return(mdp, data, 2) - expected_return(mdp, open, 2);
  EXPECT_EQ(gap, Rational(27, 160));
  EXPECT_LE(abs_value(gap), mdp.gamma * eps);
}

// lemma:ttvbf on random instances, with P = P_D and Q = P°_D (the product's
// marginals and total_variation): f = g = r on (s_{t+h'}, a_{t+h'}) for
// h' = 1..h-1, and on s_{t+h} f = (1 - gamma) V*, g = (1 - gamma) Q*(., a_0)
// (both in [0, 1]), delta their largest difference on supp(P) and supp(Q).
TEST(LemmaTtvbf, RandomInstances) {
  int reward_terms = 0, value_terms = 0;
  double ratio = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    auto instance = random::random_instance(seed);
    const auto& mdp = instance.mdp;
    const int h = instance.h;
    auto opt = optimal_values(mdp);
    const Rational scale = 1 - mdp.gamma;
    for (int s : support_states(instance.data)) {
      auto data = data_marginals(mdp, instance.data, s, h);
      auto open = open_loop_marginals(mdp, instance.data, s, h);
      auto reward = [&](const std::pair<int, int>& xa) { return mdp.reward(xa.first, xa.second); };
      for (int k = 1; k < h; ++k) {
        const auto& p = data.state_action[static_cast<std::size_t>(k)];
        const auto& q = open.state_action[static_cast<std::size_t>(k)];
        const Rational eps = total_variation(p, q);
        const Rational lhs = abs_value(expectation(p, reward) - expectation(q, reward));
        ASSERT_LE(lhs, eps) << "seed " << seed;
        if (eps > 0 && lhs > 0) ++reward_terms, ratio = std::max(ratio, to_double(lhs / eps));
      }
      const auto& p = data.state[static_cast<std::size_t>(h)];
      const auto& q = open.state[static_cast<std::size_t>(h)];
      auto f = [&](int x) { return scale * opt.V[static_cast<std::size_t>(x)]; };
      auto g = [&](int x) { return scale * opt.Q[mdp.index(x, 0)]; };
      Rational delta(0);
      for (const auto& [x, px] : p)
        if (q.count(x)) delta = std::max(delta, abs_value(f(x) - g(x)));
      const Rational eps = total_variation(p, q);
      const Rational lhs = abs_value(expectation(p, f) - expectation(q, g)), rhs = (1 - eps) * delta + eps;
      ASSERT_LE(lhs, rhs) << "seed " << seed;
      if (eps > 0 && delta > 0) ++value_terms, ratio = std::max(ratio, to_double(lhs / rhs));
    }
  }
  std::cout << "[lemma:ttvbf] " << reward_terms << " reward terms and " << value_terms
            << " value terms with eps, delta > 0; largest lhs/rhs " << ratio << "\n";
  EXPECT_GE(reward_terms, 1000);
  EXPECT_GE(value_terms, 500);
}

// lemma:tvc: TV(P(X | Y = y) || P(X)) = (1 - P(y)) TV(P(X | y) || P(X | Y != y)) <= 1 - P(Y = y).
// By hand with Y = a_t, X = s_{t+1} on the tilted fork: P(a_t = v) = 1/2,
// P(s_1) = {B: 3/8, C: 5/8}, P(s_1 | v) = {B: 1/4, C: 3/4}: TV = 1/8;
// P(s_1 | u) = {B: 1/2, C: 1/2}, TV(P(. | v), P(. | u)) = 1/4, (1 - 1/2) 1/4 = 1/8.
TEST(LemmaTvc, TiltedForkByHand) {
  auto instance = tilted_fork();
  const auto& mdp = instance.mdp;
  auto all = data_marginals(mdp, instance.data, A, 1);
  auto joint_v = data_marginals(mdp, instance.data, A, 1, v), joint_u = data_marginals(mdp, instance.data, A, 1, u);
  const Rational p = joint_v.state[0].at(A);
  EXPECT_EQ(p, Rational(1, 2));
  EXPECT_EQ(all.state[1], (StateDistribution<Rational>{{B, Rational(3, 8)}, {C, Rational(5, 8)}}));
  const auto given_v = scaled(joint_v.state[1], 1 / p), given_u = scaled(joint_u.state[1], 1 / (1 - p));
  EXPECT_EQ(given_v, (StateDistribution<Rational>{{B, Rational(1, 4)}, {C, Rational(3, 4)}}));
  EXPECT_EQ(total_variation(given_v, all.state[1]), Rational(1, 8));
  EXPECT_EQ(total_variation(given_v, given_u), Rational(1, 4));
  EXPECT_LE(total_variation(given_v, all.state[1]), 1 - p);
}

// lemma:tvc on random instances with Y = a_t and X = s_{t+h} or (s_{t+1},
// a_{t+1}): P(X | y) by the product's first-action path of data_marginals,
// P(X) by its plain path (total probability over y ties the two), the rest
// P(X | Y != y) from both.
TEST(LemmaTvc, RandomInstances) {
  int events = 0, positive = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    auto instance = random::random_instance(seed);
    const auto& mdp = instance.mdp;
    const int h = instance.h;
    for (int s : support_states(instance.data)) {
      auto all = data_marginals(mdp, instance.data, s, h);
      std::map<int, Rational> total_state;
      StateActionDistribution<Rational> total_pair;
      for (const auto& [a, pa] : action_law(all.state_action[0])) {
        auto joint = data_marginals(mdp, instance.data, s, h, a);
        const Rational p = joint.state[0].at(s);
        ASSERT_EQ(p, pa) << "seed " << seed;
        for (const auto& [x, q] : joint.state[static_cast<std::size_t>(h)]) add_to(total_state, x, q);
        for (const auto& [xa, q] : joint.state_action[1]) add_to(total_pair, xa, q);
        if (p == 1) continue;
        auto check = [&](const auto& joint_x, const auto& all_x) {
          using Law = std::decay_t<decltype(all_x)>;
          Law given = joint_x, rest = all_x;
          for (auto& [key, q] : given) q /= p;
          for (const auto& [key, q] : joint_x) add_to(rest, key, -q);
          for (auto& [key, q] : rest) q /= 1 - p;
          const Rational d = total_variation(given, all_x);
          ASSERT_LE(d, 1 - p) << "seed " << seed;
          ASSERT_EQ(d, (1 - p) * total_variation(given, rest)) << "seed " << seed;
          ++events;
          if (d > 0) ++positive;
        };
        check(joint.state[static_cast<std::size_t>(h)], all.state[static_cast<std::size_t>(h)]);
        check(joint.state_action[1], all.state_action[1]);
      }
      ASSERT_EQ(nonzero(total_state), nonzero(all.state[static_cast<std::size_t>(h)])) << "seed " << seed;
      ASSERT_EQ(nonzero(total_pair), nonzero(all.state_action[1])) << "seed " << seed;
    }
  }
  std::cout << "[lemma:tvc] " << events << " events a_t = y with P(y) < 1, " << positive << " with TV > 0\n";
  EXPECT_GE(events, 3000);
  EXPECT_GE(positive, 3000);
}

// lemma:dpi-fdiv, as thm:ddyn-con's proof uses it: a deterministic map of
// both laws cannot increase an f-divergence. Maps: (s, a) -> s on def:olc's
// terms, and a chunk a_{t:t+h} -> its k-th action a_{t+k}. f = |t - 1| gives
// 2 TV (the printed "TV is an f-divergence with f = |x - 1|" is off by 2); the
// triangular discrimination is f = (t - 1)^2 / (t + 1).
//
// By hand on the fork at h' = 1: P_D = {(B,u): 1/2, (C,v): 1/2}, P°_D = 1/4
// on each pair: TV 1/2, triangular 2 (1/4)^2/(3/4) + 2 (1/4)^2/(1/4) = 2/3;
// the states are {B: 1/2, C: 1/2} in both: 0. Chunk laws of D (four chunks,
// 1/4 each) and of "always u" ((u,u): 1): TV (3/4 + 3 * 1/4)/2 = 3/4; their
// first actions {u: 1/2, v: 1/2} and {u: 1}: 1/2; their second actions
// P(a_1 = u) = P(s_1 = B) = 1/2 and 1: 1/2.
TEST(LemmaDpiFdiv, ForkByHand) {
  auto instance = read_instance_string(test::fork_mdp(test::fork_components));
  const auto& mdp = instance.mdp;
  auto data = data_marginals(mdp, instance.data, A, 2);
  auto open = open_loop_marginals(mdp, instance.data, A, 2);
  EXPECT_EQ(total_variation(data.state_action[1], open.state_action[1]), Rational(1, 2));
  EXPECT_EQ(triangular(data.state_action[1], open.state_action[1]), Rational(2, 3));
  EXPECT_EQ(total_variation(data.state[1], open.state[1]), Rational(0));
  auto always_u = read_instance_string(test::fork_mdp(R"({"components": [{"weight": 1, "start": {"A": 1},
      "policy": {"A": {"u": 1}, "B": {"u": 1}, "C": {"u": 1}}}]})"));
  EXPECT_EQ(total_variation(chunk_law(mdp, instance.data, A, 2), chunk_law(mdp, always_u.data, A, 2)), Rational(3, 4));
  auto other = data_marginals(mdp, always_u.data, A, 2);
  for (int k : {0, 1})
    EXPECT_EQ(total_variation(action_law(data.state_action[static_cast<std::size_t>(k)]),
                              action_law(other.state_action[static_cast<std::size_t>(k)])),
              Rational(1, 2));
}

// lemma:dpi-fdiv on random instances: (s, a) -> s between P_D and P°_D at
// every step, and chunk -> a_{t+k} between the chunk laws of two components;
// the image of the chunk tree's law equals the product's marginal of a_{t+k}
// (two independent computations of the same law).
TEST(LemmaDpiFdiv, RandomInstances) {
  int projections = 0, strict = 0, chunk_maps = 0, chunk_strict = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    auto instance = random::random_instance(seed);
    const auto& mdp = instance.mdp;
    const int h = instance.h;
    for (int s : support_states(instance.data)) {
      auto data = data_marginals(mdp, instance.data, s, h);
      auto open = open_loop_marginals(mdp, instance.data, s, h);
      for (int k = 1; k < h; ++k) {
        const auto& p = data.state_action[static_cast<std::size_t>(k)];
        const auto& q = open.state_action[static_cast<std::size_t>(k)];
        ASSERT_EQ(state_law(p), data.state[static_cast<std::size_t>(k)]) << "seed " << seed;
        const Rational tv = total_variation(p, q), tv_image = total_variation(state_law(p), state_law(q));
        ASSERT_GE(tv, tv_image) << "seed " << seed;
        ASSERT_GE(triangular(p, q), triangular(state_law(p), state_law(q))) << "seed " << seed;
        ++projections;
        if (tv > tv_image) ++strict;
      }
      if (instance.data.components.size() < 2) continue;
      const auto first = only_component(instance.data, 0), second = only_component(instance.data, 1);
      const auto law1 = chunk_law(mdp, first, s, h), law2 = chunk_law(mdp, second, s, h);
      const auto m1 = data_marginals(mdp, first, s, h), m2 = data_marginals(mdp, second, s, h);
      for (int k = 0; k < h; ++k) {
        std::map<int, Rational> image1, image2;
        for (const auto& [chunk, p] : law1) add_to(image1, chunk[static_cast<std::size_t>(k)], p);
        for (const auto& [chunk, p] : law2) add_to(image2, chunk[static_cast<std::size_t>(k)], p);
        ASSERT_EQ(image1, action_law(m1.state_action[static_cast<std::size_t>(k)])) << "seed " << seed;
        ASSERT_EQ(image2, action_law(m2.state_action[static_cast<std::size_t>(k)])) << "seed " << seed;
        const Rational tv = total_variation(law1, law2), tv_image = total_variation(image1, image2);
        ASSERT_GE(tv, tv_image) << "seed " << seed;
        ASSERT_GE(triangular(law1, law2), triangular(image1, image2)) << "seed " << seed;
        ++chunk_maps;
        if (tv > tv_image) ++chunk_strict;
      }
    }
  }
  std::cout << "[lemma:dpi-fdiv] " << projections << " (s, a) -> s projections (" << strict << " strict), "
            << chunk_maps << " chunk -> a_{t+k} maps (" << chunk_strict << " strict)\n";
  EXPECT_GE(projections, 1500);
  EXPECT_GE(strict, 1000);
  EXPECT_GE(chunk_maps, 1500);
  EXPECT_GE(chunk_strict, 1000);
}

// lemma:opt-comp: eps/(1-(1-eps) gamma~) is increasing in eps on (0, 1) for
// gamma~ in [0, 1); with gamma~ = gamma^h it is the product's thm:bcvbias
// bound times (1-gamma)/gamma, and thm:suboptact's bound is two such terms
// (eps and 2 eps). By hand at gamma = 1/2, h = 2 (gamma^h = 1/4):
// eps = 1/4: (1/4)/(1 - 3/16) = 4/13; eps = 1/2: (1/2)/(1 - 1/8) = 4/7;
// gamma/(1-gamma) = 1, so bcvbias = 4/13 and 4/7, and suboptact(1/4) =
// 4/7 + 4/13 = 80/91. The proof's identity, with (1 - gamma~) where the
// proof writes (1 - gamma): (4/7 - 4/13) (13/16) (7/8) = 3/16 = (3/4)(1/4).
TEST(LemmaOptComp, ClosedFormsByHand) {
  const Rational g(1, 2);
  EXPECT_EQ(bounds::bcvbias(g, 2, Rational(1, 4)), Rational(4, 13));
  EXPECT_EQ(bounds::bcvbias(g, 2, Rational(1, 2)), Rational(4, 7));
  EXPECT_EQ(bounds::suboptact(g, 2, Rational(1, 4)), Rational(80, 91));
  EXPECT_EQ((bounds::bcvbias(g, 2, Rational(1, 2)) - bounds::bcvbias(g, 2, Rational(1, 4))) * Rational(13, 16) *
                Rational(7, 8),
            Rational(3, 16));
}

// On a grid: bcvbias strictly increasing in eps (gamma > 0), with the proof's
// identity (b(e2) - b(e1)) (1-gamma)/gamma (1-(1-e1)g~)(1-(1-e2)g~) = (1-g~)(e2-e1)
// on the product's bound; suboptact strictly increasing for eps < 1/2.
TEST(LemmaOptComp, ClosedFormsIncreaseInEps) {
  int checked = 0;
  for (int gi = 1; gi < 20; ++gi)
    for (int h = 1; h <= 3; ++h)
      for (int a = 1; a < 20; ++a)
        for (int b = a + 1; b < 20; ++b) {
          const Rational g(gi, 20), e1(a, 20), e2(b, 20), gh = power(g, h);
          const Rational b1 = bounds::bcvbias(g, h, e1), b2 = bounds::bcvbias(g, h, e2);
          ASSERT_LT(b1, b2);
          ASSERT_EQ((b2 - b1) * (1 - g) / g * (1 - (1 - e1) * gh) * (1 - (1 - e2) * gh), (1 - gh) * (e2 - e1));
          if (b < 10) {
            ASSERT_LT(bounds::suboptact(g, h, e1), bounds::suboptact(g, h, e2));
          }
          ++checked;
        }
  EXPECT_EQ(checked, 19 * 3 * 171);
}

// lemma:ns: D delta_n-sub-optimal (def:suboptdata, properties/suboptimality.hpp) gives
// Q*(s, a) >= Qhat+_n(s, a) + delta_n/(1-gamma^n) on supp(P_D(s_t, a_t)), and
// V*(s) >= Vhat+_n(s) + delta_n/(1-gamma^n) on supp(P_D(s_t)) (Q*_n, V*_n of the
// lemma are the fixed point of eq:nsp over the supported actions).
TEST(LemmaNs, RandomInstances) {
  int positive = 0, n_checked = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    auto instance = random::random_instance(seed);
    const auto& mdp = instance.mdp;
    const int n = instance.n;
    auto opt = optimal_values(mdp);
    auto sub = data_suboptimality(mdp, instance.data, n, opt.V, opt.Q);
    ASSERT_GE(sub.delta, 0);
    auto fp = nstep_fixed_point(mdp, instance.data, n);
    const Rational shift = sub.delta / (1 - power(mdp.gamma, n));
    for (const auto& [sa, q] : fp.Q) ASSERT_GE(opt.Q[mdp.index(sa.first, sa.second)], q + shift) << "seed " << seed;
    for (const auto& [s, v] : fp.V) ASSERT_GE(opt.V[static_cast<std::size_t>(s)], v + shift) << "seed " << seed;
    if (sub.delta > 0) ++positive;
    ++n_checked;
  }
  std::cout << "[lemma:ns] " << n_checked << " instances, delta_n > 0 on " << positive << "\n";
  EXPECT_GT(positive, 100);
}

// lemma:ss-bound: free of theta_h-stochastic shortcuts (def:ss with gamma^h)
// gives Vhat+_ac - V* <= theta_h/(1-gamma^h) on supp(P_D(s_t)). As printed the
// lemma bounds V+_ac (the true value), which is trivial (V+_ac <= V*); the
// proof bounds the nominal Vhat+_ac. Both asserted; also with the undiscounted
// theta of def:ss as printed (larger when V* >= 0, so a weaker statement).
TEST(LemmaSsBound, RandomInstances) {
  double ratio = 0;
  int positive = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    auto instance = random::random_instance(seed);
    const auto& mdp = instance.mdp;
    const int h = instance.h;
    auto opt = optimal_values(mdp);
    const auto ss = stochastic_shortcuts(mdp, h, opt.V);
    const Rational bound = ss.theta / (1 - power(mdp.gamma, h));
    auto fp = chunked_fixed_point(mdp, instance.data, h);
    auto plus = chunk_policy_value(mdp, fp.best);
    for (const auto& [s, v] : fp.V) {
      const Rational over = v - opt.V[static_cast<std::size_t>(s)];
      ASSERT_LE(over, bound) << "seed " << seed;
      ASSERT_LE(over, stochastic_shortcuts(mdp, h, opt.V, false).theta / (1 - power(mdp.gamma, h)));
      ASSERT_LE(plus.hi[static_cast<std::size_t>(s)] - opt.V[static_cast<std::size_t>(s)], 0);
      if (bound > 0 && over > 0) ratio = std::max(ratio, to_double(over / bound)), ++positive;
    }
  }
  std::cout << "[lemma:ss-bound] 400 instances, " << positive
            << " states with Vhat+_ac > V*, largest (Vhat+_ac - V*)/(theta/(1-gamma^h)) " << ratio << "\n";
  EXPECT_GE(positive, 200);
  EXPECT_LE(ratio, 1.0);
}

// lemma:opt-mono: for every s_t and chunk a_{t:t+h} (executable blind),
// V*(s_t) >= Q*(s_t, a_t) >= E_{T(. | s_t, a_{t:t+h})}[R_{t:t+h} + gamma^h V*(s_{t+h})]
// (P_{D°}(. | s_t, a_{t:t+h}) of open-loop data is that rollout); and so for
// every prefix length.
TEST(LemmaOptMono, RandomInstancesAndChunks) {
  std::mt19937_64 rng(16);
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    auto instance = random::random_instance(seed);
    const auto& mdp = instance.mdp;
    auto opt = optimal_values(mdp);
    for (int s = 0; s < mdp.num_states(); ++s)
      for (int trial = 0; trial < 4; ++trial) {
        std::vector<int> chunk;
        Rational previous = opt.Q[mdp.index(s, 0)];
        for (int k = 0; k < instance.h; ++k) {
          chunk.push_back(std::uniform_int_distribution<int>(0, mdp.num_actions() - 1)(rng));
          if (k == 0) previous = opt.Q[mdp.index(s, chunk[0])];
          auto o = blind_rollout(mdp, s, chunk);
          ASSERT_TRUE(o);
          Rational value = option_value(*o, opt.V);
          ASSERT_LE(value, previous) << "seed " << seed;  // monotone in the prefix length
          previous = value;
          ++checked;
        }
        ASSERT_LE(opt.Q[mdp.index(s, chunk[0])], opt.V[static_cast<std::size_t>(s)]);
      }
  }
  std::cout << "[lemma:opt-mono] " << checked << " (state, chunk prefix) pairs\n";
  EXPECT_GE(checked, 10000);
}

}  // namespace test_lemmas
