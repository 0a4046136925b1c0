// One solver for every value in olc: a semi-MDP in which each state offers
// options, each a (reward, discount, next-state law) triple. A primitive
// action is an option with discount gamma; a chunk executed open-loop is one
// with discount gamma^h. Exact scalars: policy iteration with dense LU
// (Eigen over Boost.Multiprecision), exact comparisons. double: value
// iteration with a certified error bound.
#pragma once

#include <Eigen/Dense>
#include <boost/multiprecision/eigen.hpp>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "mdp/run_control.hpp"
#include "mdp/scalar.hpp"

namespace olc {

template <class S>
struct Option {
  S reward;                             // expected discounted reward collected while the option runs
  S discount;                           // gamma^(length of the option)
  std::vector<std::pair<int, S>> next;  // law of the state where it ends
};

template <class S>
struct SemiMdp {
  std::vector<std::vector<Option<S>>> options;  // per state; none = not part of the model
  int size() const { return static_cast<int>(options.size()); }
};

template <class S>
struct SemiMdpSolution {
  std::vector<S> value;
  std::vector<int> choice;  // the option attaining value (first one on ties)
  S error_bound{0};         // sup-norm bound on |value - exact value| (0 in exact arithmetic)
};

// The smallest difference counted as an improvement or a tie-breaker: 0 in
// exact arithmetic; in floating modes a few hundred ulps of the precision.
template <class S>
S improvement_tolerance() {
  if constexpr (std::is_same_v<S, double>)
    return 1e-12;
  else if constexpr (std::is_same_v<S, Mpfr>)
    return boost::multiprecision::pow(Mpfr(10), -static_cast<int>(Mpfr::default_precision()) + 10);
  else
    return S(0);
}

// Options with the same reward, discount and law have the same value in
// exact arithmetic, whatever the rounding (a tie that is certainly a tie).
template <class S>
bool same_option(const Option<S>& a, const Option<S>& b) {
  return a.reward == b.reward && a.discount == b.discount && a.next == b.next;
}

template <class S>
S option_value(const Option<S>& o, const std::vector<S>& value) {
  S v(0);
  for (const auto& [s, p] : o.next) v += p * value[static_cast<std::size_t>(s)];
  return o.reward + o.discount * v;
}

// Value of a fixed choice of option per state: solves (I - d P) V = r.
template <class S>
std::vector<S> evaluate_choice(const SemiMdp<S>& model, const std::vector<int>& choice) {
  const int n = model.size();
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  Matrix system = Matrix::Identity(n, n);
  Vector rhs = Vector::Zero(n);
  for (int s = 0; s < n; ++s) {
    if (model.options[static_cast<std::size_t>(s)].empty()) continue;
    const auto& o =
        model.options[static_cast<std::size_t>(s)][static_cast<std::size_t>(choice[static_cast<std::size_t>(s)])];
    rhs(s) = o.reward;
    for (const auto& [t, p] : o.next) system(s, t) -= o.discount * p;
  }
  Vector solution = system.partialPivLu().solve(rhs);
  std::vector<S> value(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s) value[static_cast<std::size_t>(s)] = solution(s);
  return value;
}

namespace detail {

template <class S>
bool better(const S& candidate, const S& incumbent, bool maximize, const S& tolerance) {
  return maximize ? candidate > incumbent + tolerance : candidate < incumbent - tolerance;
}

template <class S>
SemiMdpSolution<S> policy_iteration(const SemiMdp<S>& model, bool maximize) {
  const int n = model.size();
  const S tolerance = improvement_tolerance<S>();
  SemiMdpSolution<S> solution;
  solution.choice.assign(static_cast<std::size_t>(n), 0);
  for (int iteration = 0;; ++iteration) {
    run_control().tick();  // progress: one policy-iteration sweep
    solution.value = evaluate_choice(model, solution.choice);
    bool changed = false;
    for (int s = 0; s < n; ++s) {
      const auto& options = model.options[static_cast<std::size_t>(s)];
      if (options.empty()) continue;
      int current = solution.choice[static_cast<std::size_t>(s)];
      S best = option_value(options[static_cast<std::size_t>(current)], solution.value);
      for (int o = 0; o < static_cast<int>(options.size()); ++o) {
        S q = option_value(options[static_cast<std::size_t>(o)], solution.value);
        if (better(q, best, maximize, tolerance)) best = q, current = o, changed = true;
      }
      solution.choice[static_cast<std::size_t>(s)] = current;
    }
    if (!changed) return solution;
    if (iteration > 100000) throw std::runtime_error("policy iteration did not converge");
  }
}

// Value iteration with the stopping rule |V_{k+1} - V_k| (d/(1-d)) <= target,
// d the largest discount: then |V_{k+1} - V| <= that bound (contraction).
// The target is relative to the value scale max|r| / (1 - d).
inline SemiMdpSolution<double> value_iteration(const SemiMdp<double>& model, bool maximize,
                                               double relative_target = 1e-11) {
  const int n = model.size();
  double d = 0, reward_scale = 0;
  for (const auto& options : model.options)
    for (const auto& o : options)
      d = std::max(d, o.discount), reward_scale = std::max(reward_scale, std::fabs(o.reward));
  const double target = relative_target * std::max(1.0, d < 1 ? reward_scale / (1 - d) : reward_scale);
  SemiMdpSolution<double> solution;
  solution.value.assign(static_cast<std::size_t>(n), 0.0);
  solution.choice.assign(static_cast<std::size_t>(n), 0);
  std::vector<double> next(static_cast<std::size_t>(n), 0.0);
  for (long iteration = 0;; ++iteration) {
    if ((iteration & 255) == 0) run_control().tick(256);  // progress: value-iteration sweeps
    double change = 0;
    for (int s = 0; s < n; ++s) {
      const auto& options = model.options[static_cast<std::size_t>(s)];
      if (options.empty()) continue;
      double best = option_value(options[0], solution.value);
      int arg = 0;
      for (int o = 1; o < static_cast<int>(options.size()); ++o) {
        double q = option_value(options[static_cast<std::size_t>(o)], solution.value);
        if (maximize ? q > best : q < best) best = q, arg = o;
      }
      next[static_cast<std::size_t>(s)] = best;
      solution.choice[static_cast<std::size_t>(s)] = arg;
      change = std::max(change, std::fabs(best - solution.value[static_cast<std::size_t>(s)]));
    }
    std::swap(next, solution.value);
    double bound = d >= 1 ? change : change * d / (1 - d);
    if (bound <= target || change == 0) {
      solution.error_bound = bound;
      return solution;
    }
    if (iteration > 100000000) throw std::runtime_error("value iteration did not converge");
  }
}

}  // namespace detail

// A posteriori error bound in the floating modes (docs/verdicts.md): B, the
// model's Bellman operator (max or min over options, or the fixed `choice`),
// is a d-contraction with d the largest discount, so |V - V_exact| <=
// |BV - V| / (1 - d), V_exact the fixed point of the model as stored. The
// rounding of computing BV itself is bounded in the standard model: an option
// value sums m + 2 terms, each within (m + 3) u of exact. 0 in exact mode.
template <class S>
S certified_error(const SemiMdp<S>& model, const std::vector<S>& value, bool maximize,
                  const std::vector<int>* choice = nullptr) {
  if constexpr (is_exact<S>()) {
    return S(0);
  } else {
    const S u = unit_roundoff<S>();
    S d(0), largest(0), residual(0), rounding(0);
    for (const auto& v : value) largest = std::max(largest, abs_value(v));
    for (int s = 0; s < model.size(); ++s) {
      const auto& options = model.options[static_cast<std::size_t>(s)];
      if (options.empty()) continue;
      std::optional<S> best;
      for (int o = 0; o < static_cast<int>(options.size()); ++o) {
        const auto& option = options[static_cast<std::size_t>(o)];
        d = std::max(d, option.discount);
        rounding = std::max(rounding, S(static_cast<double>(option.next.size() + 3)) * u *
                                          (abs_value(option.reward) + option.discount * largest));
        if (choice && (*choice)[static_cast<std::size_t>(s)] != o) continue;
        S q = option_value(option, value);
        if (!best || (maximize ? q > *best : q < *best)) best = q;
      }
      residual = std::max(residual, abs_value(*best - value[static_cast<std::size_t>(s)]));
    }
    if (d >= S(1)) throw std::runtime_error("a model with discount 1 has no certified error bound");
    return (residual + S(2) * rounding + u * largest) / (S(1) - d);
  }
}

template <class S>
SemiMdpSolution<S> solve_semi_mdp(const SemiMdp<S>& model, bool maximize) {
  SemiMdpSolution<S> solution;
  if constexpr (std::is_same_v<S, double>)
    solution = detail::value_iteration(model, maximize);
  else
    solution = detail::policy_iteration(model, maximize);
  if constexpr (!is_exact<S>())
    solution.error_bound = std::max(solution.error_bound, certified_error(model, solution.value, maximize));
  return solution;
}

}  // namespace olc
