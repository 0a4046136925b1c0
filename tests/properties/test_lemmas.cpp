// The utility lemmas, each asserted on random exact instances (the values
// computed by the kernel) or, where the lemma is about distributions, on
// random exact distributions.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "mdp/random_instances.hpp"
#include "properties/shortcuts.hpp"
#include "properties/suboptimality.hpp"
#include "solvers/chunk_values.hpp"

using namespace olc;

namespace {

using Dist = std::vector<Rational>;

// A random distribution on {0..n-1}, probabilities multiples of 1/den, some zero.
Dist random_dist(std::mt19937_64& rng, int n, int den, bool full_support = false) {
  Dist p(static_cast<std::size_t>(n), Rational(0));
  std::vector<int> support = random::range(n);
  if (!full_support) {
    std::shuffle(support.begin(), support.end(), rng);
    support.resize(std::uniform_int_distribution<std::size_t>(1, support.size())(rng));
  }
  std::vector<int> counts(support.size(), 1);
  std::uniform_int_distribution<std::size_t> pick(0, support.size() - 1);
  for (int left = den; left > 0; --left) ++counts[pick(rng)];
  int total = 0;
  for (int c : counts) total += c;
  for (std::size_t i = 0; i < support.size(); ++i) p[static_cast<std::size_t>(support[i])] = Rational(counts[i], total);
  return p;
}

Rational tv(const Dist& p, const Dist& q) {
  Rational s(0);
  for (std::size_t i = 0; i < p.size(); ++i) s += abs_value(p[i] - q[i]);
  return s / 2;
}

Rational unit(std::mt19937_64& rng, int den = 12) {
  return Rational(std::uniform_int_distribution<int>(0, den)(rng), den);
}

}  // namespace

// lemma:mvp-cp: P(x, y) = alpha_hat(y) P1(x, y) + (1 - alpha_hat(y)) P2(x, y) with
// alpha_hat <= alpha. For every y with P(y) > 0, P(. | y) = beta(y) P1(. | y) +
// (1 - beta(y)) P2(. | y) with beta(y) = alpha_hat(y) P1(y) / P(y), and some y has
// beta(y) <= alpha: any y with P1(y) <= P2(y), P2(y) > 0 (one exists since both sum to 1).
// (The printed proof "integrates" with alpha_hat(y) pulled out as a constant;
// the argument above does not need it.)
TEST(LemmaMvpCp, RandomDistributions) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 500; ++trial) {
    const int nx = std::uniform_int_distribution<int>(1, 4)(rng), ny = std::uniform_int_distribution<int>(1, 4)(rng);
    Dist p1 = random_dist(rng, nx * ny, 12), p2 = random_dist(rng, nx * ny, 12);
    const Rational alpha = Rational(std::uniform_int_distribution<int>(1, 11)(rng), 12);
    std::vector<Rational> ahat(static_cast<std::size_t>(ny));
    for (auto& a : ahat) a = alpha * unit(rng);
    auto at = [&](const Dist& d, int x, int y) { return d[static_cast<std::size_t>(y * nx + x)]; };
    bool found = false;
    for (int y = 0; y < ny; ++y) {
      Rational P1y(0), P2y(0), Py(0);
      for (int x = 0; x < nx; ++x) {
        P1y += at(p1, x, y), P2y += at(p2, x, y);
        Py += ahat[y] * at(p1, x, y) + (1 - ahat[y]) * at(p2, x, y);
      }
      if (Py == 0) continue;
      const Rational beta = ahat[y] * P1y / Py;
      for (int x = 0; x < nx; ++x) {
        Rational cond = (ahat[y] * at(p1, x, y) + (1 - ahat[y]) * at(p2, x, y)) / Py;
        Rational mix = (P1y > 0 ? beta * at(p1, x, y) / P1y : Rational(0)) +
                       (P2y > 0 ? (1 - beta) * at(p2, x, y) / P2y : Rational(0));
        ASSERT_EQ(cond, mix);
      }
      if (beta <= alpha) found = true;
      if (P2y > 0 && P1y <= P2y) {
        EXPECT_LE(beta, ahat[y]);
      }
    }
    EXPECT_TRUE(found) << "trial " << trial;
  }
}

// lemma:ttvbf: f, g: X -> [0, 1], TV(P, Q) <= eps, |f - g| <= delta on supp(P) and supp(Q):
// |E_P f - E_Q g| <= (1 - eps) delta + eps.
TEST(LemmaTtvbf, RandomDistributions) {
  std::mt19937_64 rng(12);
  double ratio = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 5)(rng);
    Dist p = random_dist(rng, n, 10), q = random_dist(rng, n, 10);
    Dist f(static_cast<std::size_t>(n)), g(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) f[i] = unit(rng), g[i] = unit(rng);
    if (trial % 2) g = f;  // often delta = 0: the eps term alone
    Rational delta(0);
    for (int i = 0; i < n; ++i)
      if (p[i] > 0 && q[i] > 0) delta = std::max(delta, abs_value(f[i] - g[i]));
    const Rational eps = tv(p, q);
    Rational ep(0), eq(0);
    for (int i = 0; i < n; ++i) ep += p[i] * f[i], eq += q[i] * g[i];
    const Rational lhs = abs_value(ep - eq), rhs = (1 - eps) * delta + eps;
    ASSERT_LE(lhs, rhs) << "trial " << trial;
    // Any larger eps' and delta' (<= 1) also bound it.
    const Rational eps2 = eps + (1 - eps) * unit(rng), delta2 = delta + (1 - delta) * unit(rng);
    ASSERT_LE(lhs, (1 - eps2) * delta2 + eps2);
    if (rhs > 0) ratio = std::max(ratio, to_double(lhs / rhs));
  }
  std::cout << "[lemma:ttvbf] 2000 draws, largest lhs/rhs " << ratio << "\n";
}

// lemma:tvc: TV(P(X | Y = y) || P(X)) = (1 - P(y)) TV(P(X | y) || P(X | Y != y)) <= 1 - P(Y = y).
TEST(LemmaTvc, RandomJointDistributions) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 1000; ++trial) {
    const int nx = std::uniform_int_distribution<int>(1, 4)(rng), ny = std::uniform_int_distribution<int>(1, 4)(rng);
    Dist joint = random_dist(rng, nx * ny, 12);
    Dist px(static_cast<std::size_t>(nx), Rational(0));
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) px[x] += joint[static_cast<std::size_t>(y * nx + x)];
    for (int y = 0; y < ny; ++y) {
      Rational py(0);
      for (int x = 0; x < nx; ++x) py += joint[static_cast<std::size_t>(y * nx + x)];
      if (py == 0) continue;
      Dist cond(static_cast<std::size_t>(nx)), rest(static_cast<std::size_t>(nx), Rational(0));
      for (int x = 0; x < nx; ++x) {
        cond[x] = joint[static_cast<std::size_t>(y * nx + x)] / py;
        if (py < 1) rest[x] = (px[x] - joint[static_cast<std::size_t>(y * nx + x)]) / (1 - py);
      }
      const Rational d = tv(cond, px);
      ASSERT_LE(d, 1 - py);
      if (py < 1) {
        ASSERT_EQ(d, (1 - py) * tv(cond, rest));
      }
    }
  }
}

// lemma:dpi-fdiv: D_f(P_A || P_B) >= D_f(P_g(A) || P_g(B)) for a deterministic
// map g; f = |t - 1| (TV, twice), (t - 1)^2 (chi^2), (t - 1)^2/(t + 1) (triangular).
TEST(LemmaDpiFdiv, RandomDistributionsAndMaps) {
  std::mt19937_64 rng(14);
  auto fdiv = [](const Dist& p, const Dist& q, int which) {
    Rational s(0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Rational t = p[i] / q[i];
      s += q[i] * (which == 0 ? abs_value(t - 1) : which == 1 ? (t - 1) * (t - 1) : (t - 1) * (t - 1) / (t + 1));
    }
    return s;
  };
  for (int trial = 0; trial < 1000; ++trial) {
    const int n = std::uniform_int_distribution<int>(1, 6)(rng), m = std::uniform_int_distribution<int>(1, 3)(rng);
    Dist a = random_dist(rng, n, 12), b = random_dist(rng, n, 12, true);  // P_B > 0: every f-divergence finite
    std::vector<int> g(static_cast<std::size_t>(n));
    for (auto& y : g) y = std::uniform_int_distribution<int>(0, m - 1)(rng);
    Dist ga(static_cast<std::size_t>(m), Rational(0)), gb(static_cast<std::size_t>(m), Rational(0));
    for (int i = 0; i < n; ++i) ga[g[i]] += a[i], gb[g[i]] += b[i];
    Dist ga2, gb2;  // images of g only (P_B > 0 everywhere, so P_g(B) > 0 there)
    for (int j = 0; j < m; ++j)
      if (gb[j] > 0) ga2.push_back(ga[j]), gb2.push_back(gb[j]);
    for (int which = 0; which < 3; ++which) ASSERT_GE(fdiv(a, b, which), fdiv(ga2, gb2, which)) << trial;
    ASSERT_GE(tv(a, b), tv(ga, gb));
  }
}

// lemma:opt-comp: 0 < eps1 < eps2 < 1, gamma~ in [0, 1):
// eps1/(1-(1-eps1) gamma~) < eps2/(1-(1-eps2) gamma~). (The proof writes (1-gamma) for (1-gamma~).)
TEST(LemmaOptComp, RandomRationals) {
  std::mt19937_64 rng(15);
  for (int trial = 0; trial < 5000; ++trial) {
    const Rational gt = trial == 0 ? Rational(0) : Rational(std::uniform_int_distribution<int>(0, 99)(rng), 100);
    Rational e1 = Rational(std::uniform_int_distribution<int>(1, 98)(rng), 99), e2 = e1;
    while (e2 == e1) e2 = Rational(std::uniform_int_distribution<int>(1, 98)(rng), 99);
    if (e2 < e1) std::swap(e1, e2);
    ASSERT_LT(e1 / (1 - (1 - e1) * gt), e2 / (1 - (1 - e2) * gt));
    ASSERT_EQ((e2 / (1 - (1 - e2) * gt) - e1 / (1 - (1 - e1) * gt)) * (1 - (1 - e1) * gt) * (1 - (1 - e2) * gt),
              (1 - gt) * (e2 - e1));  // the proof's identity, with (1 - gamma~)
  }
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
      if (bound > 0 && over > 0) ratio = std::max(ratio, to_double(over / bound));
    }
  }
  std::cout << "[lemma:ss-bound] 400 instances, largest (Vhat+_ac - V*)/(theta/(1-gamma^h)) " << ratio << "\n";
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
}
