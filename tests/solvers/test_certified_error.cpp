// The solvers' certified error alone (docs/verdicts.md, "Solver values"): a
// floating model's V* is compared with the exact V* of the very same model
// (its double or MPFR numbers read as the rationals they are), so no input
// rounding enters and the a posteriori bound |BV - V| / (1 - d) plus the
// rounding of BV must contain the whole difference, at gammas where the
// factor 1 / (1 - d) is 10^3 to 10^7.
#include <gtest/gtest.h>

#include <random>

#include "mdp/random_instances.hpp"
#include "solvers/algorithms.hpp"
#include "solvers/optimal.hpp"
#include "solvers/semi_mdp.hpp"

using namespace olc;

namespace test_certified_error {
namespace {

template <class S>
void check_solver(const Mdp<Rational>& input, const char* scalar, int& compared, Rational& worst_ratio) {
  const Mdp<S> floating = convert_mdp<S>(input, [](const Rational& x) { return from_rational<S>(x); });
  const Mdp<Rational> same_model = convert_mdp<Rational>(floating, [](const S& x) { return exact_rational(x); });
  const auto f = optimal_values(floating);
  const auto e = optimal_values(same_model);
  const Rational bound = exact_rational(f.error_bound);
  for (std::size_t s = 0; s < e.V.size(); ++s) {
    const Rational observed = abs_value(exact_rational(f.V[s]) - e.V[s]);
    ++compared;
    EXPECT_LE(observed, bound) << scalar << " gamma " << input.gamma << " state " << s << ": floating "
                               << to_text(f.V[s]) << ", exact " << to_text(e.V[s]) << ", certified error "
                               << to_text(f.error_bound);
    if (observed > 0) worst_ratio = std::max(worst_ratio, observed / std::max(bound, Rational(1, 1000000000)));
  }
}

// The algorithms' a posteriori bound (solvers/algorithms.cpp) the same way:
// the floating fixed point against the exact fixed point of the very same
// stored model (the operator contracts, so that one is unique whatever pieces
// the two runs found).
template <class S>
void check_algorithm(const Instance<Rational>& input, Algorithm algorithm, int& compared) {
  const auto floating = convert_instance<S>(input);
  AlgorithmParameters p;
  p.h = input.h, p.h_a = 1, p.n = input.n;
  p.kappa_d = Rational(9, 10), p.kappa_b = Rational(7, 10), p.best_of = 3;
  const auto f = run_algorithm(floating.mdp, floating.data, algorithm, p);
  if (f.not_evaluated) return;
  const auto same_model =
      detail::convert_model<Rational>(f.fixed_point.model, [](const S& x) { return exact_rational(x); });
  const auto e = algorithm_fixed_point(same_model);
  const Rational bound = exact_rational(f.fixed_point.error_bound);
  for (std::size_t s = 0; s < e.V.size(); ++s) {
    ++compared;
    EXPECT_LE(abs_value(exact_rational(f.fixed_point.V[s]) - e.V[s]), bound)
        << algorithm_name(algorithm) << " gamma " << input.mdp.gamma << " state " << s << ": floating "
        << to_text(f.fixed_point.V[s]) << ", exact " << to_text(e.V[s]) << ", certified error "
        << to_text(f.fixed_point.error_bound);
  }
}

}  // namespace

TEST(CertifiedError, ContainsTheAlgorithmsWholeErrorNearGammaOne) {
  int compared = 0;
  // Not closer to 1: the algorithms' warm start iterates in double (about
  // 1 / (1 - gamma) sweeps, seconds an instance at 1 - 10^-5).
  for (const Rational& gamma : {Rational(99, 100), Rational(999, 1000)})
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      random::RandomInstanceOptions o;
      o.gamma = gamma;
      o.max_states = 4;
      const auto instance = random::random_instance(seed, o);
      for (Algorithm a : all_algorithms) {
        try {
          check_algorithm<double>(instance, a, compared);
        } catch (const std::runtime_error&) {
          // value iteration in double may give up near gamma = 1: no bound to check
        }
        Mpfr::default_precision(50);
        check_algorithm<Mpfr>(instance, a, compared);
      }
    }
  EXPECT_GE(compared, 300);
  std::cout << "[certified error] algorithms: " << compared << " values compared\n";
}

TEST(CertifiedError, ContainsTheSolversWholeErrorNearGammaOne) {
  int compared = 0;
  Rational worst_double(0), worst_mpfr(0);
  for (const Rational& gamma : {Rational(999, 1000), Rational(99999, 100000), Rational(1) - Rational(1, 10000000)})
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
      random::RandomInstanceOptions o;
      o.gamma = gamma;
      o.max_states = 6;
      const auto instance = random::random_instance(seed, o);
      try {
        check_solver<double>(instance.mdp, "double", compared, worst_double);
      } catch (const std::runtime_error&) {
        // value iteration in double may give up near gamma = 1: no bound to check
      }
      Mpfr::default_precision(50);
      check_solver<Mpfr>(instance.mdp, "mpfr", compared, worst_mpfr);
    }
  EXPECT_GE(compared, 300);
  std::cout << "[certified error] " << compared << " values; largest observed / certified error: double "
            << to_double(worst_double) << ", mpfr " << to_double(worst_mpfr) << "\n";
}

// Two discounts (no span bounds) at 1 - 10^-7: value iteration in double
// stops short of its target after 10^8 sweeps; solve_semi_mdp then solves by
// policy iteration in double, and the certified bound contains the exact
// value of the very same model.
TEST(CertifiedError, PolicyIterationWhereValueIterationStopsShort) {
  const double d = 1 - 1e-7;
  SemiMdp<double> model;
  model.options = {{{1.0, d, {{1, 1.0}}}, {0.5, d, {{0, 1.0}}}}, {{0.0, d * d, {{0, 1.0}}}}};
  EXPECT_THROW(detail::value_iteration(model, true), NotConvergedError);
  const auto solution = solve_semi_mdp(model, true);
  EXPECT_NE(solution.method.find("policy iteration"), std::string::npos) << solution.method;
  SemiMdp<Rational> exact;
  for (const auto& options : model.options) {
    exact.options.emplace_back();
    for (const auto& o : options) {
      Option<Rational> e{exact_rational(o.reward), exact_rational(o.discount), {}};
      for (const auto& [t, p] : o.next) e.next.push_back({t, exact_rational(p)});
      exact.options.back().push_back(e);
    }
  }
  const auto reference = solve_semi_mdp(exact, true);
  // Staying at 0 collects 1/2 a step, V(0) = (1/2) / (1 - d), more than the
  // cycle through 1 (1 every three discounts: 1 / (1 - d^3)); V(1) = d^2 V(0).
  const Rational dq = exact_rational(d);
  EXPECT_EQ(reference.value[0], Rational(1, 2) / (1 - dq));
  EXPECT_EQ(reference.value[1], exact_rational(d * d) * reference.value[0]);
  for (std::size_t s = 0; s < 2; ++s)
    EXPECT_LE(abs_value(exact_rational(solution.value[s]) - reference.value[s]), exact_rational(solution.error_bound))
        << "state " << s;
  EXPECT_LT(solution.error_bound, 1e-6 * solution.value[0]);
}

}  // namespace test_certified_error

// Many options over few states (a small MDP's chunked fixed point): the
// double solver starts with policy iteration, and its certified bound
// contains the exact value of the very same model, for both senses.
TEST(CertifiedError, PolicyIterationFirstWhereOptionsAreMany) {
  int compared = 0, by_policy_iteration = 0;
  for (const double gamma : {0.9, 0.999})
    for (unsigned seed = 0; seed < 24; ++seed) {
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const int states = 2 + static_cast<int>(seed % 4), options = 16 * states + static_cast<int>(seed % 7);
      SemiMdp<double> model;
      model.options.resize(static_cast<std::size_t>(states));
      for (auto& list : model.options)
        for (int o = 0; o < options; ++o) {
          Option<double> option{unit(rng), gamma * gamma, {}};
          double total = 0;
          for (int t = 0; t < states; ++t) {
            const double w = unit(rng);
            option.next.push_back({t, w});
            total += w;
          }
          for (auto& [t, p] : option.next) p /= total;  // a law that sums to 1 within rounding
          list.push_back(option);
        }
      SemiMdp<Rational> exact;
      for (const auto& list : model.options) {
        exact.options.emplace_back();
        for (const auto& o : list) {
          Option<Rational> e{exact_rational(o.reward), exact_rational(o.discount), {}};
          for (const auto& [t, p] : o.next) e.next.push_back({t, exact_rational(p)});
          exact.options.back().push_back(e);
        }
      }
      for (const bool maximize : {true, false}) {
        const auto solution = solve_semi_mdp(model, maximize);
        if (solution.method.find("policy iteration in double (many options") != std::string::npos)
          ++by_policy_iteration;
        const auto reference = solve_semi_mdp(exact, maximize);
        for (std::size_t s = 0; s < model.options.size(); ++s, ++compared)
          EXPECT_LE(abs_value(exact_rational(solution.value[s]) - reference.value[s]),
                    exact_rational(solution.error_bound))
              << "gamma " << gamma << " seed " << seed << " state " << s << " maximize " << maximize;
      }
    }
  EXPECT_EQ(by_policy_iteration, 96);  // every solve took the path under test
  EXPECT_GE(compared, 300);
}
