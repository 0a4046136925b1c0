// thm:ssf-bound: D alpha-open-loop mixed (D = beta D* + (1 - beta) D°, D*
// optimal, D° strongly open-loop consistent, eq:ssf-bound-c2) and M free of
// theta_h-stochastic shortcuts give, on supp(P_D*(s_t)),
//   V* - V-bullet <= alpha/((1-gamma)^2 (1-gamma^h(1-alpha))) + theta gamma^h/((1-gamma)(1-gamma^h)).
// Random exact instances: D* a stationary optimal policy, D° open-loop
// chunks, both starting everywhere (so beta is one constant); the hypotheses
// are the module's (properties/results/thm_ssf_bound.hpp): the decomposition,
// D*'s optimality, D°'s strong OLC (eps 0), one beta in [0, 1), the least
// alpha and the least theta with the discount. Then a local search for a
// violation.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "support/optvar_checks.hpp"
#include "support/optvar_random.hpp"

using namespace olc;

namespace test_thm_ssf_bound {
namespace {

struct SsfMeasure {
  bool in_scope = false;
  std::string why;
  Rational alpha, theta, bound, worst_gap{0};
  int worst = -1;
};

SsfMeasure measure_ssf(const Instance<Rational>& instance) {
  const auto& mdp = instance.mdp;
  const int h = instance.h;
  SsfMeasure m;
  const auto a = compute_facts(instance);
  const auto hypotheses = results::thm_ssf_bound_hypotheses(a);
  for (const auto& hypothesis : hypotheses.list())
    if (hypothesis.holds != Truth::yes) return m.why = hypothesis.name + ": " + hypothesis.witness, m;
  if (!test::rewards_in_unit(mdp)) return m.why = "rewards outside [0, 1]", m;
  const auto& opt = a.optimal;
  m.alpha = *hypotheses.alpha.constant;
  m.theta = *hypotheses.shortcuts.constant;
  m.bound = bounds::ssf_bound(mdp.gamma, h, m.alpha, m.theta);
  auto fp = chunked_fixed_point(mdp, instance.data, h);
  auto bullet = closed_loop_value(mdp, first_actions(fp.best));
  for (int s : support_states(a.open_loop_mix.star)) {
    Rational g = opt.V[static_cast<std::size_t>(s)] - bullet.lo[static_cast<std::size_t>(s)];
    if (m.worst < 0 || g > m.worst_gap) m.worst = s, m.worst_gap = g;
  }
  m.in_scope = true;
  return m;
}

// D* (optimal, share beta) and D° (open-loop chunks, some of them D*'s own
// chunks with a small probability so that alpha is small but positive).
Instance<Rational> ssf_random_instance(std::uint64_t seed) {
  random::RandomInstanceOptions o;
  o.max_components = 1;
  o.allow_open_loop = false;
  auto instance = random::random_instance(seed, o);
  std::mt19937_64 rng(seed * 31337 + 7);
  auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const auto& mdp = instance.mdp;
  const int n = mdp.num_states(), A = mdp.num_actions(), h = instance.h;
  instance.data.components.clear();
  test::set_random_star(instance, rng, true, Rational(uniform(1, 3), 4));
  // set_random_star rescales the others to 1 - share: add D° with weight 1 - share.
  const Rational share = instance.data.components[0].weight;
  auto opt = optimal_values(mdp);
  Component<Rational> open;
  open.name = "D° (open-loop)";
  open.json_path = "data.components[1]";
  open.weight = 1 - share;
  open.open_loop = true;
  for (int s = 0; s < n; ++s) open.start[s] = Rational(1, n);
  OpenLoopBehaviour<Rational> b;
  b.chunks_at.resize(static_cast<std::size_t>(n));
  const int mode = uniform(0, 2);  // 0: random chunks; 1: plus an optimal-looking chunk; 2: mostly D*'s first actions
  for (int s = 0; s < n; ++s) {
    auto& chunks = b.chunks_at[static_cast<std::size_t>(s)];
    const int count = uniform(1, 3);
    for (int j = 0; j < count; ++j) {
      std::vector<int> c;
      for (int k = 0; k < h; ++k) c.push_back(uniform(0, A - 1));
      if (mode == 2) c[0] = opt.greedy[static_cast<std::size_t>(s)][0];
      chunks.push_back({c, Rational(1)});
    }
    if (mode >= 1) {
      // Follow greedy actions along the most likely successor: often a D* chunk.
      std::vector<int> c;
      int x = s;
      for (int k = 0; k < h; ++k) {
        int a = opt.greedy[static_cast<std::size_t>(x)][0];
        c.push_back(a);
        x = mdp.next(x, a).front().next;
      }
      chunks.push_back({c, Rational(1)});
    }
    const int total = static_cast<int>(chunks.size());
    for (auto& c : chunks) c.probability = Rational(1, total);
  }
  open.behaviour = std::move(b);
  instance.data.components.push_back(std::move(open));
  return instance;
}

}  // namespace

TEST(ThmSsfBound, RandomInstances) {
  int instances = 0, in_scope = 0, positive_alpha = 0;
  double ratio = 0;
  for (std::uint64_t seed = 1; seed <= 1150; ++seed) {
    auto instance = ssf_random_instance(seed);
    auto m = measure_ssf(instance);
    ++instances;
    if (!m.in_scope) continue;
    ++in_scope;
    if (m.alpha > 0) ++positive_alpha;
    EXPECT_LE(m.worst_gap, m.bound) << "seed " << seed;
    if (m.bound > 0) ratio = std::max(ratio, to_double(m.worst_gap / m.bound));
  }
  std::cout << "[thm:ssf-bound] random: " << instances << " instances, " << in_scope << " in scope ("
            << 100.0 * in_scope / instances << "%), alpha > 0 on " << positive_alpha << "; largest actual/bound "
            << ratio << "\n";
  EXPECT_GE(in_scope, 1000);
  EXPECT_GE(positive_alpha, 500);  // the alpha term is exercised, not only theta
}

// Local search for a violation: mutate a reward, a transition row, D*'s
// share or one open-loop chunk; keep the mutation when it stays in scope and
// actual/bound grows.
TEST(ThmSsfBound, HillClimb) {
  double best = 0;
  int evaluations = 0, in_scope = 0, climbs = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed * 7777);
    auto instance = ssf_random_instance(seed + 9000);
    auto score = [&](const Instance<Rational>& in) -> std::optional<double> {
      ++evaluations;
      auto m = measure_ssf(in);
      if (!m.in_scope) return std::nullopt;
      ++in_scope;
      EXPECT_LE(m.worst_gap, m.bound) << "hill-climb seed " << seed;
      return m.bound > 0 ? to_double(m.worst_gap / m.bound) : 0.0;
    };
    auto current = score(instance);
    if (!current) continue;
    ++climbs;
    for (int step = 0; step < 25; ++step) {
      auto next = instance;
      auto& mdp = next.mdp;
      const int s = std::uniform_int_distribution<int>(0, mdp.num_states() - 1)(rng);
      const int a = std::uniform_int_distribution<int>(0, mdp.num_actions() - 1)(rng);
      const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
      if (kind == 0) set_reward(mdp, s, a, Rational(std::uniform_int_distribution<int>(0, 4)(rng), 4));
      if (kind == 1) {
        mdp.transitions[mdp.index(s, a)].clear();
        for (const auto& [y, p] : random::random_distribution(rng, random::range(mdp.num_states()), 6))
          set_transition(mdp, s, a, y, p);
      }
      if (kind == 2) {
        auto& ol = std::get<OpenLoopBehaviour<Rational>>(next.data.components[1].behaviour);
        auto& chunk = ol.chunks_at[static_cast<std::size_t>(s)][0].actions;
        chunk[static_cast<std::size_t>(std::uniform_int_distribution<int>(0, next.h - 1)(rng))] = a;
      }
      // Keep D* optimal after the change (its policy re-drawn from the greedy sets).
      auto open = next.data.components[1];
      next.data.components.resize(1);
      test::set_random_star(next, rng, true, Rational(std::uniform_int_distribution<int>(1, 3)(rng), 4));
      open.weight = 1 - next.data.components[0].weight;
      next.data.components.push_back(open);
      auto v = score(next);
      if (v && *v >= *current) instance = std::move(next), current = v;
    }
    best = std::max(best, *current);
  }
  std::cout << "[thm:ssf-bound] hill-climb: " << climbs << " climbs, " << in_scope << " of " << evaluations
            << " evaluations in scope, largest actual/bound " << best << "\n";
  ::testing::Test::RecordProperty("largest_ratio", std::to_string(best));
  EXPECT_GE(climbs, 8);
  EXPECT_GE(in_scope, 100);
  EXPECT_LE(best, 1.0);
}

namespace {

// A targeted attempt at the alpha term. X, Y: the optimal action (oX at X, oY
// at Y, reward 1) moves to X or Y with probability 1/2; the other one of the
// two earns 0 and falls into Z (absorbing, 0). u (reward 1 - epsilon) and d
// (reward 1 - kappa) move to X or Y. No stochastic shortcut (theta = 0). D°
// replays every chunk of D* blind (diluting Qhat+ of D*'s chunks by alpha)
// with probability p_in, and otherwise plays (d, u, ..., u): pi+_ac takes that
// chunk once kappa is small enough, and pi-bullet loses kappa per step.
Instance<Rational> dilution(const Rational& g, int h, const Rational& beta, const Rational& p_in, const Rational& kappa,
                            const Rational& epsilon) {
  enum { X, Y, Z };
  enum { oX, oY, u, d };
  Instance<Rational> instance;
  instance.h = instance.n = h;
  auto& mdp = instance.mdp = make_mdp<Rational>({"X", "Y", "Z"}, {"oX", "oY", "u", "d"}, g);
  const Rational half(1, 2);
  for (int s : {int(X), int(Y)}) {
    const int good = s == X ? oX : oY, bad = s == X ? oY : oX;
    for (int a : {good, int(u), int(d)}) set_transition(mdp, s, a, X, half), set_transition(mdp, s, a, Y, half);
    set_transition(mdp, s, bad, Z, Rational(1));
    set_reward(mdp, s, good, Rational(1));
    set_reward(mdp, s, u, 1 - epsilon);
    set_reward(mdp, s, d, 1 - kappa);
  }
  for (int a = 0; a < 4; ++a) set_transition(mdp, Z, a, Z, Rational(1));
  Component<Rational> star;
  star.name = "D*";
  star.json_path = "data.components[0]";
  star.weight = beta;
  star.optimal = true;
  for (int s : {int(X), int(Y), int(Z)}) star.start[s] = Rational(1, 3);
  MarkovBehaviour<Rational> pi;
  pi.steps.resize(1);
  pi.steps[0].at_state = {{{oX, Rational(1)}}, {{oY, Rational(1)}}, {{oX, Rational(1)}}};
  star.behaviour = pi;
  Component<Rational> open;
  open.name = "D°";
  open.json_path = "data.components[1]";
  open.weight = 1 - beta;
  open.open_loop = true;
  open.start = star.start;
  OpenLoopBehaviour<Rational> ol;
  ol.chunks_at.resize(3);
  for (int s : {int(X), int(Y)}) {
    auto& chunks = ol.chunks_at[static_cast<std::size_t>(s)];
    const int tails = 1 << (h - 1);
    for (int bits = 0; bits < tails; ++bits) {  // every chunk of D* from s
      std::vector<int> c{s == X ? oX : oY};
      for (int k = 1; k < h; ++k) c.push_back((bits >> (k - 1)) & 1 ? oY : oX);
      chunks.push_back({c, p_in / tails});
    }
    std::vector<int> c(static_cast<std::size_t>(h), u);
    c[0] = d;
    if (p_in < 1) chunks.push_back({c, 1 - p_in});
  }
  ol.chunks_at[Z].push_back({std::vector<int>(static_cast<std::size_t>(h), oX), Rational(1)});
  open.behaviour = ol;
  instance.data.components = {star, open};
  return instance;
}

}  // namespace

TEST(ThmSsfBound, TargetedDilution) {
  double best = 0;
  int n = 0;
  for (const Rational& g : {Rational(1, 2), Rational(9, 10)})
    for (int h : {2, 3, 4})
      for (const Rational& beta : {Rational(1, 10), Rational(1, 2), Rational(9, 10)})
        for (const Rational& p_in : {Rational(1, 10), Rational(1, 2), Rational(9, 10)}) {
          // Bisection on kappa for the largest one (to 2^-20) at which pi+_ac(X) is (d, u, ..., u).
          Rational lo(0), hi(1);
          auto chooses_d = [&](const Rational& kappa) {
            auto in = dilution(g, h, beta, p_in, kappa, Rational(1, 1000));
            auto fp = chunked_fixed_point(in.mdp, in.data, h);
            for (const auto& c : fp.best.at(0))
              if (c[0] == 3) return true;
            return false;
          };
          for (int i = 0; i < 20; ++i) {
            Rational mid = (lo + hi) / 2;
            (chooses_d(mid) ? lo : hi) = mid;
          }
          auto m = measure_ssf(dilution(g, h, beta, p_in, lo, Rational(1, 1000)));
          ASSERT_TRUE(m.in_scope) << m.why;
          EXPECT_EQ(m.theta, 0);
          EXPECT_LE(m.worst_gap, m.bound);
          ++n;
          if (m.bound > 0) best = std::max(best, to_double(m.worst_gap / m.bound));
        }
  std::cout << "[thm:ssf-bound] targeted dilution: " << n << " instances, largest actual/bound " << best << "\n";
}

}  // namespace test_thm_ssf_bound
