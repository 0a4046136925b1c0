// The bodies of solvers/semi_mdp.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "solvers/semi_mdp.hpp"

#include <Eigen/Dense>
#include <boost/multiprecision/eigen.hpp>

namespace olc {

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

}  // namespace olc

namespace olc::detail {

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

SemiMdpSolution<double> value_iteration(const SemiMdp<double>& model, bool maximize, double relative_target) {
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

OLC_FOR_EACH_SCALAR(OLC_SEMI_MDP_DETAIL_INSTANTIATIONS, )

}  // namespace olc::detail

namespace olc {

template <class S>
S certified_error(const SemiMdp<S>& model, const std::vector<S>& value, bool maximize, const std::vector<int>* choice) {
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

OLC_FOR_EACH_SCALAR(OLC_SEMI_MDP_INSTANTIATIONS, )

}  // namespace olc
