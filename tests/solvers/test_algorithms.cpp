// The paper's algorithms at their tabular fixed points (solvers/algorithms.hpp,
// docs/algorithms.md): hand-derived values on the two bundled examples, the
// kappa = 1, N = infinity limits against the theory's values, and the
// defining equations on random instances.
#include <gtest/gtest.h>

#include <algorithm>

#include "mdp/json_io.hpp"
#include "properties/facts.hpp"
#include "solvers/algorithms.hpp"
#include "support/random_instances.hpp"

using namespace olc;

namespace test_algorithms {
namespace {

Instance<Rational> example(const std::string& name) {
  return read_instance_file(std::string(OLC_SOURCE_DIR) + "/examples/" + name);
}

int state(const Instance<Rational>& instance, const std::string& name) {
  const auto& names = instance.mdp.state_names;
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

AlgorithmParameters parameters(const Instance<Rational>& instance, int h_a, Rational kappa_d = 1, Rational kappa_b = 1,
                               std::uint64_t best_of = 0) {
  AlgorithmParameters p;
  p.h = instance.h, p.h_a = h_a, p.n = instance.n;
  p.kappa_d = kappa_d, p.kappa_b = kappa_b, p.best_of = best_of;
  return p;
}

const Rational gamma_examples(9, 10);

}  // namespace

// Direct cases of the two implicit maxima.
TEST(ImplicitMaximum, ExpectileAndQuantileByHand) {
  // kappa = 3/4 on {0 (1/2), 1 (1/2)}: 3/4 (1 - t) = 1/4 t, t = 3/4.
  auto e = expectile<Rational>({0, 1}, {Rational(1, 2), Rational(1, 2)}, Rational(3, 4));
  EXPECT_EQ(e.value, Rational(3, 4));
  EXPECT_EQ(e.side, (std::vector<char>{0, 1}));
  // kappa = 1/2 is the mean: (0 + 2 + 4) / 3.
  EXPECT_EQ(expectile<Rational>({4, 0, 2}, {Rational(1, 3), Rational(1, 3), Rational(1, 3)}, Rational(1, 2)).value,
            Rational(2));
  // kappa = 9/10 on {0, 1, 2} (1/3 each) lies in [1, 2]: 9 (2 - t) = (t - 0) + (t - 1), t = 19/11.
  EXPECT_EQ(expectile<Rational>({0, 1, 2}, {Rational(1, 3), Rational(1, 3), Rational(1, 3)}, Rational(9, 10)).value,
            Rational(19, 11));
  // kappa = 1: the maximum over the support.
  EXPECT_EQ(expectile<Rational>({0, 5, 2}, {Rational(1, 3), Rational(1, 3), Rational(1, 3)}, Rational(1)).value,
            Rational(5));
  // The lower quantile: F(1) = 1/2 reaches kappa = 1/2 at the atom 1, F(1) < 3/5.
  std::vector<Rational> x{3, 1}, w{Rational(1, 2), Rational(1, 2)};
  EXPECT_EQ(lower_quantile(x, w, Rational(1, 2)), 1u);
  EXPECT_EQ(lower_quantile(x, w, Rational(3, 5)), 0u);
  EXPECT_EQ(lower_quantile(x, w, Rational(1)), 0u);
}

// Best-of-N: P(max of N draws = v) = F(v)^N - F(v-)^N, ties split by P_D.
TEST(ImplicitMaximum, BestOfNLawByHand) {
  std::vector<Rational> qp{2, 1, 2}, w{Rational(1, 4), Rational(1, 2), Rational(1, 4)};
  auto law = best_of_n(qp, w, 2, Rational(0));
  EXPECT_EQ(law.probability[1], Rational(1, 4));  // F(1)^2
  EXPECT_EQ(law.probability[0], Rational(3, 8));  // (1 - 1/4) split 1/4 : 1/4
  EXPECT_EQ(law.probability[2], Rational(3, 8));
  auto argmax = best_of_n(qp, w, 0, Rational(0));
  EXPECT_EQ(argmax.argmax, (std::vector<int>{0, 2}));
}

// examples/algorithms_dqc_wins.json, kappa = 1, N = infinity, h = n = 2,
// h_a = 1, gamma = 9/10. By hand (docs/algorithms.md):
//   Q(X, (u, g)) = gamma P(Y | u, g) = gamma (1/4) / (5/16) = 18/25,
//   Q(X, (u, b)) = gamma (7/16) / (11/16) = 63/110, Q(X, (v, .)) = 27/40;
//   QC plays (u, g) blind: gamma 1/2 = 9/20. DQC plays u, then g at Y and b
//   at Z: gamma = 9/10 = V*(X). NS (n = 2): Q(X, u) = gamma 11/16 = 99/160 <
//   Q(X, v) = 27/40, so v: 27/40. OS: Q(X, u) = gamma V(Y) = 9/10.
TEST(Algorithms, DqcWinsByHand) {
  auto instance = example("algorithms_dqc_wins.json");
  const int X = state(instance, "X"), Y = state(instance, "Y");
  auto results = run_algorithms(instance.mdp, instance.data, parameters(instance, 1));
  std::map<Algorithm, const AlgorithmResult<Rational>*> by;
  for (const auto& r : results) {
    ASSERT_FALSE(r.not_evaluated) << algorithm_name(r.algorithm) << ": " << *r.not_evaluated;
    by[r.algorithm] = &r;
  }
  auto nominal = [&](Algorithm a) { return by.at(a)->fixed_point.V[static_cast<std::size_t>(X)]; };
  auto true_value = [&](Algorithm a) {
    EXPECT_TRUE(by.at(a)->executed.exact_at(X)) << algorithm_name(a);
    return by.at(a)->executed.lo[static_cast<std::size_t>(X)];
  };
  EXPECT_EQ(nominal(Algorithm::qc), Rational(18, 25));
  EXPECT_EQ(true_value(Algorithm::qc), Rational(9, 20));
  EXPECT_EQ(nominal(Algorithm::dqc), Rational(18, 25));
  EXPECT_EQ(true_value(Algorithm::dqc), Rational(9, 10));
  EXPECT_EQ(true_value(Algorithm::dqc_naive), Rational(9, 10));  // QC's chunk's first action
  EXPECT_EQ(nominal(Algorithm::ns), Rational(27, 40));
  EXPECT_EQ(true_value(Algorithm::ns), Rational(27, 40));
  EXPECT_EQ(nominal(Algorithm::os), Rational(9, 10));
  EXPECT_EQ(true_value(Algorithm::os), Rational(9, 10));
  EXPECT_EQ(nominal(Algorithm::qc_ns), Rational(27, 40));  // h_a = 1: the NS critic
  EXPECT_EQ(true_value(Algorithm::qc_ns), Rational(27, 40));
  // The partial critic at X: u's completions (u, g), (u, b); max = 18/25.
  const auto& dqc = *by.at(Algorithm::dqc);
  const auto& x_model = dqc.at(X);
  ASSERT_EQ(x_model.policy.size(), 2u);
  EXPECT_EQ(x_model.policy[0].actions, std::vector<int>{0});  // u
  EXPECT_EQ(x_model.policy[0].probability, Rational(1, 2));
  EXPECT_EQ(dqc.policy.at(X).argmax, std::vector<int>{0});
  EXPECT_EQ(dqc.fixed_point.V[static_cast<std::size_t>(Y)], Rational(1));
  EXPECT_TRUE(dqc.executed.uncovered.empty());
}

// The same example with kappa_d < 1, kappa_b < 1 and N = 2 (DQC, h_a = 1).
// Given u, the completions have P_D = 5/16 (u, g) and 11/16 (u, b).
//   kappa_d = 9/10: 9 * 5 (18/25 - t) = 11 (t - 63/110), t = 387/560 > 27/40:
//   Q^P(X, u) = 387/560; V(X) = the 7/10-quantile of {387/560, 27/40} (1/2 each) = 387/560.
//   N = 2 picks u with 1 - (1/2)^2 = 3/4. At Y it picks g with 3/4 (true 3/4),
//   at Z b with 1 - (1/8)^2 = 63/64, at W anything (3/4): true V(X) =
//   gamma (3/4 (3/4 + 63/64) / 2 + 1/4 * 3/4) = 3861/5120.
TEST(Algorithms, ExpectileQuantileAndBestOfNByHand) {
  auto instance = example("algorithms_dqc_wins.json");
  const int X = state(instance, "X"), Y = state(instance, "Y"), Z = state(instance, "Z");
  auto r = run_algorithm(instance.mdp, instance.data, Algorithm::dqc,
                         parameters(instance, 1, Rational(9, 10), Rational(7, 10), 2));
  const auto& qp = r.fixed_point.step.QP;
  std::size_t x_index = 0;
  while (r.fixed_point.model.states[x_index].state != X) ++x_index;
  EXPECT_EQ(qp[x_index][0], Rational(387, 560));
  EXPECT_EQ(qp[x_index][1], Rational(27, 40));
  EXPECT_EQ(r.fixed_point.V[static_cast<std::size_t>(X)], Rational(387, 560));
  EXPECT_EQ(r.policy.at(X).probability, (std::vector<Rational>{Rational(3, 4), Rational(1, 4)}));
  EXPECT_EQ(r.executed.lo[static_cast<std::size_t>(Y)], Rational(3, 4));
  EXPECT_EQ(r.executed.lo[static_cast<std::size_t>(Z)], Rational(63, 64));
  EXPECT_TRUE(r.executed.exact_at(X));
  EXPECT_EQ(r.executed.lo[static_cast<std::size_t>(X)], Rational(3861, 5120));
  // kappa_d = 3/4: 15 (18/25 - t) = 11 (t - 63/110), t = 171/260 < 27/40.
  // kappa_b = 1/2 is reached exactly at the lower atom: V(X) = 171/260,
  // and at Y (g: 1, b: 0, 1/2 each) V(Y) = 0.
  auto low = run_algorithm(instance.mdp, instance.data, Algorithm::dqc,
                           parameters(instance, 1, Rational(3, 4), Rational(1, 2)));
  EXPECT_EQ(low.fixed_point.step.QP[x_index][0], Rational(171, 260));
  EXPECT_EQ(low.fixed_point.V[static_cast<std::size_t>(X)], Rational(171, 260));
  EXPECT_EQ(low.fixed_point.V[static_cast<std::size_t>(Y)], Rational(0));
  // kappa_d = 1/2 is the mean over completions: the n-step critic, 99/160.
  auto mean =
      run_algorithm(instance.mdp, instance.data, Algorithm::dqc, parameters(instance, 1, Rational(1, 2), Rational(1)));
  EXPECT_EQ(mean.fixed_point.step.QP[x_index][0], Rational(99, 160));
}

// examples/algorithms_dqc_loses.json: the data that starts at Y plays b (0),
// the data from X plays g at Y (1). QC's (u, g) blind: gamma = 9/10 = V*(X).
// DQC (h_a = 1) and NS play u, then b at Y: 0. OS sees V(Y) = 0 and plays v:
// gamma 1/2 = 9/20.
TEST(Algorithms, DqcLosesByHand) {
  auto instance = example("algorithms_dqc_loses.json");
  const int X = state(instance, "X");
  auto results = run_algorithms(instance.mdp, instance.data, parameters(instance, 1));
  std::map<Algorithm, Rational> nominal, truth;
  for (const auto& r : results) {
    ASSERT_FALSE(r.not_evaluated) << algorithm_name(r.algorithm);
    ASSERT_TRUE(r.executed.exact_at(X));
    nominal[r.algorithm] = r.fixed_point.V[static_cast<std::size_t>(X)];
    truth[r.algorithm] = r.executed.lo[static_cast<std::size_t>(X)];
  }
  EXPECT_EQ(nominal[Algorithm::qc], Rational(9, 10));
  EXPECT_EQ(truth[Algorithm::qc], Rational(9, 10));
  EXPECT_EQ(nominal[Algorithm::dqc], Rational(9, 10));
  EXPECT_EQ(truth[Algorithm::dqc], Rational(0));
  EXPECT_EQ(truth[Algorithm::dqc_naive], Rational(0));
  EXPECT_EQ(nominal[Algorithm::ns], Rational(9, 10));
  EXPECT_EQ(truth[Algorithm::ns], Rational(0));
  EXPECT_EQ(nominal[Algorithm::os], Rational(9, 20));
  EXPECT_EQ(truth[Algorithm::os], Rational(9, 20));
  EXPECT_EQ(truth[Algorithm::qc_ns], Rational(0));
}

TEST(Algorithms, ParametersOutsideTheirRanges) {
  auto instance = example("algorithms_dqc_wins.json");
  auto p = parameters(instance, 3);  // h_a > h
  EXPECT_THROW(algorithm_shape(Algorithm::dqc, p), std::invalid_argument);
  p = parameters(instance, 1, Rational(0));
  EXPECT_THROW(algorithm_shape(Algorithm::dqc, p), std::invalid_argument);
  p = parameters(instance, 2);
  p.n = 1;
  EXPECT_THROW(algorithm_shape(Algorithm::qc_ns, p), UndefinedQuantity);
}

namespace {

template <class S>
bool same_values(const ExecutedValue<S>& a, const ExecutedValue<S>& b) {
  return a.lo == b.lo && a.hi == b.hi && a.uncovered == b.uncovered;
}

// The defining equations checked from their definitions, not through the
// solver's piece search: Q from the critic's options, the expectile by its
// first-order condition, the quantile by F(V) >= kappa > F(V-).
template <class S>
::testing::AssertionResult satisfies_definition(const AlgorithmFixedPoint<S>& fp) {
  const auto& model = fp.model;
  for (std::size_t i = 0; i < model.states.size(); ++i) {
    const auto& st = model.states[i];
    std::vector<S> qp;
    for (const auto& p : st.policy) {
      S t = fp.step.QP[i][qp.size()];
      S above(0), below(0), max_q;
      bool first = true;
      for (int c : p.completions) {
        const auto& k = st.critic[static_cast<std::size_t>(c)];
        const S q = option_value(k.nominal, fp.V);
        if (q != fp.step.Q[i][static_cast<std::size_t>(c)]) return ::testing::AssertionFailure() << "Q";
        if (q > t) above += k.probability * (q - t);
        if (q < t) below += k.probability * (t - q);
        if (first || q > max_q) max_q = q, first = false;
      }
      if (model.kappa_d == S(1) ? t != max_q : model.kappa_d * above != (S(1) - model.kappa_d) * below)
        return ::testing::AssertionFailure() << "expectile at state " << st.state;
      qp.push_back(t);
    }
    const S v = fp.V[static_cast<std::size_t>(st.state)];
    S at(0), strictly_below(0);
    bool attained = false;
    for (std::size_t j = 0; j < qp.size(); ++j) {
      if (qp[j] <= v) at += st.policy[j].probability;
      if (qp[j] < v) strictly_below += st.policy[j].probability;
      attained = attained || qp[j] == v;
    }
    if (!attained || at < model.kappa_b || strictly_below >= model.kappa_b)
      return ::testing::AssertionFailure() << "quantile at state " << st.state;
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

// kappa = 1 and N = infinity: QC's nominal value is Vhat+_ac and its true
// value V+_ac; DQC's nominal value is Vhat+_ac for every h_a, and with
// h_a = 1 its true value is V-bullet, as is DQC-naive's; NS is Vhat+_n /
// V+_n and OS the same at n = 1; N = 1 makes QC's policy the behaviour's
// chunk law: V_ac.
TEST(Algorithms, HardMaximumRecoversTheTheorysValues) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    auto instance = test::random_instance(seed);
    const auto& mdp = instance.mdp;
    const int h = instance.h;
    auto fp = chunked_fixed_point(mdp, instance.data, h);
    auto v_plus_ac = chunk_policy_value(mdp, fp.best, h);
    auto v_bullet = closed_loop_value(mdp, first_actions(fp.best));
    auto nstep = nstep_fixed_point(mdp, instance.data, instance.n);
    auto v_plus_n = closed_loop_value(mdp, nstep.best);
    auto onestep = nstep_fixed_point(mdp, instance.data, 1);
    auto v_plus_1 = closed_loop_value(mdp, onestep.best);
    auto v_ac = cloned_chunk_policy_value(mdp, instance.data, h);
    for (int h_a = 1; h_a <= h; ++h_a) {
      auto p = parameters(instance, h_a);
      auto dqc = run_algorithm(mdp, instance.data, Algorithm::dqc, p);
      for (const auto& [s, v] : fp.V) ASSERT_EQ(dqc.fixed_point.V[static_cast<std::size_t>(s)], v) << seed;
      if (h_a == 1) {
        EXPECT_TRUE(same_values(dqc.executed, v_bullet)) << seed;
        EXPECT_TRUE(same_values(run_algorithm(mdp, instance.data, Algorithm::dqc_naive, p).executed, v_bullet)) << seed;
      }
    }
    auto p = parameters(instance, h);
    auto qc = run_algorithm(mdp, instance.data, Algorithm::qc, p);
    for (const auto& [s, v] : fp.V) ASSERT_EQ(qc.fixed_point.V[static_cast<std::size_t>(s)], v) << seed;
    EXPECT_TRUE(same_values(qc.executed, v_plus_ac)) << seed;
    auto ns = run_algorithm(mdp, instance.data, Algorithm::ns, p);
    for (const auto& [s, v] : nstep.V) ASSERT_EQ(ns.fixed_point.V[static_cast<std::size_t>(s)], v) << seed;
    EXPECT_TRUE(same_values(ns.executed, v_plus_n)) << seed;
    auto os = run_algorithm(mdp, instance.data, Algorithm::os, p);
    for (const auto& [s, v] : onestep.V) ASSERT_EQ(os.fixed_point.V[static_cast<std::size_t>(s)], v) << seed;
    EXPECT_TRUE(same_values(os.executed, v_plus_1)) << seed;
    auto cloned = run_algorithm(mdp, instance.data, Algorithm::qc, parameters(instance, h, 1, 1, 1));
    EXPECT_TRUE(same_values(cloned.executed, v_ac)) << seed;
    ++compared;
  }
  EXPECT_GE(compared, 100);
}

// On random instances and random parameters: the exact fixed point satisfies
// its defining equations exactly, the best-of-N law is a distribution, the
// double fixed point is within its certified bound of the exact one (plus
// what the rounding of the input can move it, ErrorModel::value_input).
TEST(Algorithms, RandomInstancesSatisfyTheirDefinitions) {
  const Rational kappas_d[] = {Rational(7, 10), Rational(9, 10), Rational(1), Rational(1, 2)};
  const Rational kappas_b[] = {Rational(3, 5), Rational(7, 10), Rational(1), Rational(1, 2)};
  const std::uint64_t best_of[] = {0, 1, 3, 8};
  int in_scope = 0, compared_double = 0, soft = 0, several_rounds = 0;
  for (std::uint64_t seed = 1000; seed < 1320; ++seed) {
    auto instance = test::random_instance(seed);
    std::mt19937_64 rng(seed);
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };
    const int h_a = 1 + pick(instance.h);
    const int kd = pick(4), kb = pick(4);
    auto p = parameters(instance, h_a, kappas_d[kd], kappas_b[kb], best_of[pick(4)]);
    p.n = h_a + pick(instance.h - h_a + 1);  // QC-NS needs n >= h_a; n <= L
    auto double_instance = convert_instance<double>(instance);
    // ErrorModel::value_input bounds what the rounding of the input moves a value.
    const double input_error = error_model(double_instance, 0).value_input;
    for (Algorithm a : all_algorithms) {
      auto exact = run_algorithm(instance.mdp, instance.data, a, p);
      ASSERT_FALSE(exact.not_evaluated);
      ASSERT_TRUE(satisfies_definition(exact.fixed_point)) << seed << " " << algorithm_name(a);
      if (exact.fixed_point.piece_rounds > 1) ++several_rounds;
      for (const auto& [s, law] : exact.policy) {
        Rational total(0);
        for (const auto& q : law.probability) total += q;
        ASSERT_EQ(total, 1) << seed;
      }
      for (std::size_t s = 0; s < exact.executed.lo.size(); ++s) ASSERT_LE(exact.executed.lo[s], exact.executed.hi[s]);
      ++in_scope;
      // The double solve, against the exact one (boundary kappas excluded:
      // there F(v) = kappa exactly, which rounding may cross).
      if (kd == 3 || kb == 3) continue;
      auto floating = run_algorithm(double_instance.mdp, double_instance.data, a, p);
      const double bound = floating.fixed_point.error_bound + input_error;
      EXPECT_LT(floating.fixed_point.error_bound, 1e-6) << seed;
      for (std::size_t s = 0; s < exact.fixed_point.V.size(); ++s)
        ASSERT_LE(std::fabs(floating.fixed_point.V[s] - to_double(exact.fixed_point.V[s])), bound)
            << seed << " " << algorithm_name(a) << " state " << s;
      if (a == Algorithm::dqc && exact.shape.policy < exact.shape.critic) ++soft;
      ++compared_double;
    }
  }
  EXPECT_GE(in_scope, 6 * 300);
  EXPECT_GE(compared_double, 6 * 150);
  EXPECT_GE(soft, 40);  // DQC with a genuine partial critic among them
  std::cout << "instances x algorithms: " << in_scope << ", compared in double: " << compared_double
            << ", exact solves needing more than one round of pieces: " << several_rounds << "\n";
}

// MPFR: the certified bound holds too.
TEST(Algorithms, MpfrWithinItsCertifiedBound) {
  Mpfr::default_precision(50);
  int compared = 0;
  for (std::uint64_t seed = 2000; seed < 2040; ++seed) {
    auto instance = test::random_instance(seed);
    auto p = parameters(instance, 1, Rational(9, 10), Rational(7, 10), 3);
    auto exact = run_algorithm(instance.mdp, instance.data, Algorithm::dqc, p);
    auto mp_instance = convert_instance<Mpfr>(instance);
    auto mp = run_algorithm(mp_instance.mdp, mp_instance.data, Algorithm::dqc, p);
    const Mpfr bound = mp.fixed_point.error_bound + error_model(mp_instance, 0).value_input;
    EXPECT_LT(mp.fixed_point.error_bound, Mpfr(1e-30));
    for (std::size_t s = 0; s < exact.fixed_point.V.size(); ++s)
      ASSERT_LE(abs_value(mp.fixed_point.V[s] - from_rational<Mpfr>(exact.fixed_point.V[s])), bound) << seed;
    ++compared;
  }
  EXPECT_GE(compared, 40);
}

}  // namespace test_algorithms

// The readings where the paper is silent (docs/algorithms.md, "Readings").
namespace test_algorithms {
namespace {

Instance<Rational> test_instance(const std::string& name) {
  return read_instance_file(std::string(OLC_SOURCE_DIR) + "/tests/solvers/instances/" + name);
}

}  // namespace
}  // namespace test_algorithms

TEST(ImplicitMaximum, QuantileTieEnds) {
  // {3 (1/2), 1 (1/2)}: F(1) = 1/2, so at kappa = 1/2 every t in [1, 3]
  // minimises the quantile loss: lower 1, upper 3; at kappa = 3/5 both are 3.
  std::vector<Rational> x{3, 1}, w{Rational(1, 2), Rational(1, 2)};
  EXPECT_EQ(quantile(x, w, Rational(1, 2), QuantileTie::lower), 1u);
  EXPECT_EQ(quantile(x, w, Rational(1, 2), QuantileTie::upper), 0u);
  EXPECT_EQ(quantile(x, w, Rational(3, 5), QuantileTie::upper), 0u);
  EXPECT_EQ(quantile(x, w, Rational(1), QuantileTie::upper), 0u);
  // Unnormalised weights {1, 2, 1} on {0, 1, 2}: F(0) = 1/4, F(1) = 3/4.
  std::vector<Rational> y{0, 1, 2}, v{1, 2, 1};
  EXPECT_EQ(quantile(y, v, Rational(1, 4), QuantileTie::lower), 0u);
  EXPECT_EQ(quantile(y, v, Rational(1, 4), QuantileTie::upper), 1u);
  EXPECT_EQ(quantile(y, v, Rational(3, 4), QuantileTie::upper), 2u);
  EXPECT_EQ(quantile(y, v, Rational(1, 2), QuantileTie::upper), 1u);
}

// tests/solvers/instances/quantile_tie.json, gamma = 1/2, h = n = 1, kappa_b
// = 1/2, D plays each action with probability 1/2 at the start states X, Y:
// Y: c -> T pays 0, d -> T pays 1; X: a -> Y pays 0, b -> T pays 1/4.
//   Q(Y, c) = 0, Q(Y, d) = 1: F(0) = 1/2 = kappa_b, V(Y) = 0 (lower) or 1 (upper).
//   Q(X, a) = V(Y)/2 = 0 or 1/2, Q(X, b) = 1/4: again F = 1/2 at the smaller,
//   V(X) = min = 0 (lower) or max = 1/2 (upper).
// The argmax (N = inf): d at Y (true 1) both; at X b (true 1/4, lower) or a
// (true d at Y halved: 1/2, upper). At kappa_b = 3/5 no F reaches it at an
// atom below the top: V(Y) = 1, V(X) = max(1/2, 1/4) = 1/2, one reading.
TEST(AlgorithmReadings, QuantileTieByHand) {
  const auto instance = test_algorithms::test_instance("quantile_tie.json");
  const int X = 0, Y = 1;
  for (Algorithm algorithm : all_algorithms) {
    SCOPED_TRACE(algorithm_name(algorithm));
    auto p = test_algorithms::parameters(instance, 1, 1, Rational(1, 2));
    for (QuantileTie tie : {QuantileTie::lower, QuantileTie::upper}) {
      p.quantile_tie = tie;
      const auto r = run_algorithm(instance.mdp, instance.data, algorithm, p);
      const bool lower = tie == QuantileTie::lower;
      EXPECT_TRUE(r.fixed_point.quantile_tie);
      EXPECT_EQ(r.fixed_point.V[Y], lower ? Rational(0) : Rational(1));
      EXPECT_EQ(r.fixed_point.V[X], lower ? Rational(0) : Rational(1, 2));
      ASSERT_TRUE(r.executed.exact_at(X));
      EXPECT_EQ(r.executed.lo[X], lower ? Rational(1, 4) : Rational(1, 2));
      EXPECT_EQ(r.executed.lo[Y], Rational(1));
      // The other end, reported beside it.
      ASSERT_TRUE(r.other_quantile_tie);
      EXPECT_EQ(r.other_quantile_tie->fixed_point.V[X], lower ? Rational(1, 2) : Rational(0));
      EXPECT_EQ(r.other_quantile_tie->executed.lo[X], lower ? Rational(1, 2) : Rational(1, 4));
    }
    p.kappa_b = Rational(3, 5);
    for (QuantileTie tie : {QuantileTie::lower, QuantileTie::upper}) {
      p.quantile_tie = tie;
      const auto r = run_algorithm(instance.mdp, instance.data, algorithm, p);
      EXPECT_FALSE(r.fixed_point.quantile_tie);
      EXPECT_FALSE(r.other_quantile_tie);
      EXPECT_EQ(r.fixed_point.V[Y], Rational(1));
      EXPECT_EQ(r.fixed_point.V[X], Rational(1, 2));
    }
  }
}

// tests/solvers/instances/uncovered_completion.json, gamma = 1/2, h = n = 2,
// D starts at X only and plays a, then g at Y1 and b at Y2 (s_{t+2} = T).
// QC's critic: Q(X, (a, g)) = gamma 1 = 1/2 (Y1 given the chunk), Q(X, (a, b))
// = 0, so it plays (a, g) blind: from Y2, g reaches U (probability 1/2), where
// the data never starts. With W = V(U):  V(X) = 1/2 gamma 1 + 1/2 gamma^2 W
// = 1/4 + W/8.
//   chunk: any 2-chunk from U, blind: (a, e) pays gamma r(X, e) = 1/2, the most
//     ((a, a) ends at Y1, Y2 with at most (1/8)(1 + 1/4)); (b, .) pays 0, the
//     least. V(X) in [1/4, 1/4 + 1/16] = [1/4, 5/16].
//   action: at U one action, then QC's chunk at X: W = max(gamma V(X), 0), so
//     V(X) = 1/4 + V(X)/16 = 4/15 at most, 1/4 at least (b).
// V_ac: P°_D at X is (a, g), (a, b) at 1/2 each, (a, b) pays 0 and ends at T:
// V_ac(X) = 1/8 + W/16: chunk [1/8, 5/32]; action W = V_ac(X)/2, V_ac(X) =
// 1/8 + V_ac(X)/32 = 4/31 at most.
TEST(AlgorithmReadings, UncoveredCompletionByHand) {
  const auto instance = test_algorithms::test_instance("uncovered_completion.json");
  const int X = 0, Y1 = 1, Y2 = 2, U = 3;
  auto p = test_algorithms::parameters(instance, 1);
  for (Completion c : {Completion::chunk, Completion::action}) {
    SCOPED_TRACE(completion_name(c));
    p.uncovered = c;
    const bool chunk = c == Completion::chunk;
    const auto qc = run_algorithm(instance.mdp, instance.data, Algorithm::qc, p);
    EXPECT_EQ(qc.fixed_point.V[X], Rational(1, 2));
    EXPECT_EQ(qc.executed.lo[X], Rational(1, 4));
    EXPECT_EQ(qc.executed.hi[X], chunk ? Rational(5, 16) : Rational(4, 15));
    EXPECT_EQ(qc.executed.uncovered, chunk ? (std::vector<int>{Y1, Y2, U}) : (std::vector<int>{U}));
    ASSERT_TRUE(qc.other_uncovered);
    EXPECT_EQ(qc.other_uncovered_completion, other_completion(c));
    EXPECT_EQ(qc.other_uncovered->hi[X], chunk ? Rational(4, 15) : Rational(5, 16));
    // DQC with h_a = 1 executes one action: a single action either way.
    const auto dqc = run_algorithm(instance.mdp, instance.data, Algorithm::dqc, p);
    EXPECT_FALSE(dqc.other_uncovered);
    const auto v_ac = cloned_chunk_policy_value(instance.mdp, instance.data, 2, Limits{}.max_prefix_nodes(), "V_ac", c);
    EXPECT_EQ(v_ac.lo[X], Rational(1, 8));
    EXPECT_EQ(v_ac.hi[X], chunk ? Rational(5, 32) : Rational(4, 31));
    const auto v_plus = chunk_policy_value(instance.mdp, {{X, {{0, 1}}}}, 2, Limits{}.max_prefix_nodes(), c);
    EXPECT_EQ(v_plus.hi[X], qc.executed.hi[X]);
  }
  // The default is the whole chunk.
  EXPECT_EQ(AlgorithmParameters{}.uncovered, Completion::chunk);
  EXPECT_EQ(AlgorithmParameters{}.quantile_tie, QuantileTie::lower);
}
