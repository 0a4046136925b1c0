// The bodies of solvers/semi_mdp.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "solvers/semi_mdp.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <queue>

#include "mdp/representable.hpp"

namespace olc {

namespace {

template <class S>
const Option<S>* chosen_option(const SemiMdp<S>& model, const std::vector<int>& choice, int s) {
  const auto& options = model.options[static_cast<std::size_t>(s)];
  return options.empty() ? nullptr : &options[static_cast<std::size_t>(choice[static_cast<std::size_t>(s)])];
}

template <class S>
struct Entry {
  int column;
  S value;
};

// Solves A x = b for A = I - d P restricted to one component, given by rows
// (sorted by column). With every discount below 1, A is strictly diagonally
// dominant by rows, and so is every Schur complement: Gaussian elimination
// needs no pivoting (every pivot is nonzero; in floating point the growth
// factor is at most 2). So the rows keep their sparsity (a cycle fills one
// column, not a dense matrix), and the elimination can count its rows for
// progress and the time limit, and stop at the memory limit, which a
// library's dense LU cannot. Row by row: row i is reduced by the finished
// rows of U in increasing column order, in a dense work row.
template <class S>
std::vector<S> solve_dominant_system(std::vector<std::vector<Entry<S>>> rows, std::vector<S> rhs) {
  const int k = static_cast<int>(rows.size());
  const std::uint64_t memory_limit = linear_solve_memory();
  std::uint64_t memory = 0;
  std::vector<std::vector<Entry<S>>> upper(static_cast<std::size_t>(k));
  std::vector<S> work(static_cast<std::size_t>(k), S(0));
  std::vector<char> present(static_cast<std::size_t>(k), 0);
  std::vector<int> pattern;
  std::priority_queue<int, std::vector<int>, std::greater<int>> to_eliminate;
  for (int i = 0; i < k; ++i) {
    auto touch = [&](int column) {
      if (present[static_cast<std::size_t>(column)]) return;
      present[static_cast<std::size_t>(column)] = 1;
      pattern.push_back(column);
      if (column < i) to_eliminate.push(column);
    };
    for (auto& e : rows[static_cast<std::size_t>(i)]) {
      touch(e.column);
      work[static_cast<std::size_t>(e.column)] = std::move(e.value);
    }
    rows[static_cast<std::size_t>(i)].clear(), rows[static_cast<std::size_t>(i)].shrink_to_fit();
    touch(i);  // the diagonal, even if it cancelled
    while (!to_eliminate.empty()) {
      const int c = to_eliminate.top();
      to_eliminate.pop();
      S& entry = work[static_cast<std::size_t>(c)];
      if (entry == S(0)) continue;
      const auto& pivot_row = upper[static_cast<std::size_t>(c)];
      const S factor = entry / pivot_row.front().value;
      for (std::size_t j = 1; j < pivot_row.size(); ++j) {
        touch(pivot_row[j].column);
        work[static_cast<std::size_t>(pivot_row[j].column)] -= factor * pivot_row[j].value;
      }
      rhs[static_cast<std::size_t>(i)] -= factor * rhs[static_cast<std::size_t>(c)];
      entry = S(0);
    }
    std::sort(pattern.begin(), pattern.end());
    auto& row = upper[static_cast<std::size_t>(i)];
    for (const int column : pattern) {
      S& value = work[static_cast<std::size_t>(column)];
      if (column >= i && (column == i || value != S(0))) {
        memory += sizeof(Entry<S>) + ScalarTraits<S>::heap_bytes(value);
        row.push_back({column, std::move(value)});
      }
      value = S(0);
      present[static_cast<std::size_t>(column)] = 0;
    }
    pattern.clear();
    if (row.front().value == S(0))
      throw std::runtime_error(
          "policy evaluation: a singular system (states that return to each other with "
          "probability 1 at discount 1)");
    if (memory > memory_limit) throw LinearSolveLimitError(k, i + 1, memory_limit);
    run_control().tick();  // progress and the time limit: one row eliminated
  }
  std::vector<S> x(static_cast<std::size_t>(k), S(0));
  for (int i = k - 1; i >= 0; --i) {
    const auto& row = upper[static_cast<std::size_t>(i)];
    S sum = std::move(rhs[static_cast<std::size_t>(i)]);
    for (std::size_t j = 1; j < row.size(); ++j) sum -= row[j].value * x[static_cast<std::size_t>(row[j].column)];
    x[static_cast<std::size_t>(i)] = sum / row.front().value;
  }
  return x;
}

// One component, every component it reaches already in `value`: their terms
// move to the right-hand side. `position` maps a state to its index in the
// component (-1 outside it) and is restored on return.
template <class S>
void solve_component(const SemiMdp<S>& model, const std::vector<int>& choice, std::vector<int> component,
                     std::vector<int>& position, std::vector<S>& value) {
  if (component.size() == 1) {
    // V_s = (r + d sum_{t != s} p_t V_t) / (1 - d p_ss)
    const int s = component.front();
    const Option<S>* o = chosen_option(model, choice, s);
    if (!o) {
      value[static_cast<std::size_t>(s)] = S(0);
      return;
    }
    S stay(0), onward(0);
    for (const auto& [t, p] : o->next)
      if (t == s)
        stay += p;
      else
        onward += p * value[static_cast<std::size_t>(t)];
    const S denominator = S(1) - o->discount * stay;
    if (denominator == S(0))
      throw std::runtime_error("policy evaluation: state " + std::to_string(s) +
                               " returns to itself with probability 1 at discount 1 (a singular system)");
    value[static_cast<std::size_t>(s)] = (o->reward + o->discount * onward) / denominator;
    return;
  }
  // The states in their own order: a chain or a cycle numbered along itself
  // then eliminates with no fill beyond one column.
  std::sort(component.begin(), component.end());
  const int k = static_cast<int>(component.size());
  for (int i = 0; i < k; ++i) position[static_cast<std::size_t>(component[static_cast<std::size_t>(i)])] = i;
  std::vector<std::vector<Entry<S>>> rows(static_cast<std::size_t>(k));
  std::vector<S> rhs(static_cast<std::size_t>(k), S(0));
  for (int i = 0; i < k; ++i) {
    auto& row = rows[static_cast<std::size_t>(i)];
    row.push_back({i, S(1)});
    const Option<S>* o = chosen_option(model, choice, component[static_cast<std::size_t>(i)]);
    if (!o) continue;  // never: a state without options has no arcs, a component of its own
    S onward(0);
    for (const auto& [t, p] : o->next) {
      const int j = position[static_cast<std::size_t>(t)];
      if (j >= 0)
        row.push_back({j, -(o->discount * p)});
      else
        onward += p * value[static_cast<std::size_t>(t)];
    }
    rhs[static_cast<std::size_t>(i)] = o->reward + o->discount * onward;
    // Sorted, one entry per column (a law lists each successor once, but the
    // diagonal may also be a successor).
    std::sort(row.begin(), row.end(), [](const Entry<S>& a, const Entry<S>& b) { return a.column < b.column; });
    std::size_t kept = 0;
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (kept > 0 && row[kept - 1].column == row[j].column)
        row[kept - 1].value += row[j].value;
      else if (kept != j)
        row[kept++] = std::move(row[j]);
      else
        ++kept;
    }
    row.resize(kept);
  }
  const std::vector<S> solution = solve_dominant_system(std::move(rows), std::move(rhs));
  for (int i = 0; i < k; ++i) {
    value[static_cast<std::size_t>(component[static_cast<std::size_t>(i)])] = solution[static_cast<std::size_t>(i)];
    position[static_cast<std::size_t>(component[static_cast<std::size_t>(i)])] = -1;
  }
}

template <class S>
std::vector<S> evaluate_choice_by_components(const SemiMdp<S>& model, const std::vector<int>& choice) {
  const int n = model.size();
  std::vector<std::vector<int>> arcs(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s)
    if (const Option<S>* o = chosen_option(model, choice, s))
      for (const auto& [t, p] : o->next)
        if (p != S(0)) arcs[static_cast<std::size_t>(s)].push_back(t);
  std::vector<S> value(static_cast<std::size_t>(n), S(0));
  std::vector<int> position(static_cast<std::size_t>(n), -1);
  for (auto& component : detail::components_sinks_first(arcs)) {
    solve_component(model, choice, std::move(component), position, value);
    run_control().tick();  // progress and the time limit: one component solved
  }
  return value;
}

}  // namespace

template <class S>
std::vector<S> evaluate_choice(const SemiMdp<S>& model, const std::vector<int>& choice) {
  return evaluate_choice_by_components(model, choice);
}

}  // namespace olc

namespace olc::detail {

std::vector<std::vector<int>> components_sinks_first(const std::vector<std::vector<int>>& arcs) {
  const int n = static_cast<int>(arcs.size());
  std::vector<int> index(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n), 0);
  std::vector<char> on_stack(static_cast<std::size_t>(n), 0);
  std::vector<int> stack;                         // Tarjan's stack of open states
  std::vector<std::pair<int, std::size_t>> path;  // the depth-first path: state, next arc to follow
  std::vector<std::vector<int>> components;
  int counter = 0;
  auto open = [&](int s) {
    index[static_cast<std::size_t>(s)] = low[static_cast<std::size_t>(s)] = counter++;
    stack.push_back(s), on_stack[static_cast<std::size_t>(s)] = 1;
    path.push_back({s, 0});
  };
  for (int root = 0; root < n; ++root) {
    if (index[static_cast<std::size_t>(root)] >= 0) continue;
    open(root);
    while (!path.empty()) {
      const int s = path.back().first;
      const auto& out = arcs[static_cast<std::size_t>(s)];
      if (path.back().second < out.size()) {
        const int t = out[path.back().second++];
        if (index[static_cast<std::size_t>(t)] < 0)
          open(t);
        else if (on_stack[static_cast<std::size_t>(t)])
          low[static_cast<std::size_t>(s)] =
              std::min(low[static_cast<std::size_t>(s)], index[static_cast<std::size_t>(t)]);
        continue;
      }
      path.pop_back();
      if (!path.empty()) {
        const int parent = path.back().first;
        low[static_cast<std::size_t>(parent)] =
            std::min(low[static_cast<std::size_t>(parent)], low[static_cast<std::size_t>(s)]);
      }
      if (low[static_cast<std::size_t>(s)] != index[static_cast<std::size_t>(s)]) continue;
      std::vector<int> component;
      int t;
      do {
        t = stack.back(), stack.pop_back();
        on_stack[static_cast<std::size_t>(t)] = 0;
        component.push_back(t);
      } while (t != s);
      components.push_back(std::move(component));
    }
  }
  return components;
}

template <class S>
SemiMdpSolution<S> policy_iteration(const SemiMdp<S>& model, bool maximize, const std::vector<int>* initial) {
  const int n = model.size();
  const S tolerance = improvement_tolerance<S>();
  SemiMdpSolution<S> solution;
  solution.choice.assign(static_cast<std::size_t>(n), 0);
  if (initial && initial->size() == solution.choice.size())
    for (int s = 0; s < n; ++s) {
      const int o = (*initial)[static_cast<std::size_t>(s)];
      if (o >= 0 && o < static_cast<int>(model.options[static_cast<std::size_t>(s)].size()))
        solution.choice[static_cast<std::size_t>(s)] = o;
    }
  for (int iteration = 0;; ++iteration) {
    run_control().tick();  // progress and the time limit: one policy-iteration round
    solution.value = evaluate_choice(model, solution.choice);
    ++solution.policy_rounds;
    bool changed = false;
    // Rational: the first option attaining the current value, per state; the
    // choice once no option improves.
    std::vector<int> first_attaining(is_exact<S>() ? static_cast<std::size_t>(n) : 0);
    for (int s = 0; s < n; ++s) {
      const auto& options = model.options[static_cast<std::size_t>(s)];
      if (options.empty()) continue;
      int current = solution.choice[static_cast<std::size_t>(s)];
      if constexpr (is_exact<S>()) {
        // The evaluation holds exactly: the current option's value is V(s),
        // so only the other options need a backup.
        const int chosen = current;
        const S& value = solution.value[static_cast<std::size_t>(s)];
        S best = value;
        int first = chosen;
        for (int o = 0; o < static_cast<int>(options.size()); ++o) {
          if (o == chosen) continue;
          S q = option_value(options[static_cast<std::size_t>(o)], solution.value);
          if (o < first && q == value) first = o;
          if (better(q, best, maximize, tolerance)) best = std::move(q), current = o, changed = true;
        }
        first_attaining[static_cast<std::size_t>(s)] = first;
      } else {
        S best = option_value(options[static_cast<std::size_t>(current)], solution.value);
        for (int o = 0; o < static_cast<int>(options.size()); ++o) {
          S q = option_value(options[static_cast<std::size_t>(o)], solution.value);
          if (better(q, best, maximize, tolerance)) best = q, current = o, changed = true;
        }
      }
      solution.choice[static_cast<std::size_t>(s)] = current;
    }
    if (!changed) {
      // No option improves: the value is the exact optimum whatever the
      // start, and the choice the first option attaining it (not the start's
      // tie-break).
      if constexpr (is_exact<S>())
        for (int s = 0; s < n; ++s)
          if (!model.options[static_cast<std::size_t>(s)].empty())
            solution.choice[static_cast<std::size_t>(s)] = first_attaining[static_cast<std::size_t>(s)];
      break;
    }
    if (iteration > 100000) throw NotConvergedError("policy iteration did not converge");
  }
  return solution;
}

namespace {

// The model in flat arrays (CSR): the options of state s are
// [first_option[s], first_option[s + 1]), the successors of option o are
// [first_next[o], first_next[o + 1]). About 12 bytes per successor, and
// one sweep reads memory in order.
struct FlatModel {
  std::vector<std::size_t> first_option{0}, first_next{0};
  std::vector<double> reward, discount, probability;
  std::vector<int> next;
  double largest_discount = 0, smallest_discount = 1, reward_scale = 0;
  // Every option's successors have options themselves: then B(V + c) = BV + d c
  // when every discount is d, which the span bounds below need.
  bool closed = true;

  explicit FlatModel(const SemiMdp<double>& model) {
    std::size_t options = 0, successors = 0;
    for (const auto& list : model.options) {
      options += list.size();
      for (const auto& o : list) successors += o.next.size();
    }
    first_option.reserve(model.options.size() + 1);
    first_next.reserve(options + 1), reward.reserve(options), discount.reserve(options);
    next.reserve(successors), probability.reserve(successors);
    for (const auto& list : model.options) {
      for (const auto& o : list) {
        reward.push_back(o.reward), discount.push_back(o.discount);
        largest_discount = std::max(largest_discount, o.discount);
        smallest_discount = std::min(smallest_discount, o.discount);
        reward_scale = std::max(reward_scale, std::fabs(o.reward));
        for (const auto& [t, p] : o.next) {
          next.push_back(t), probability.push_back(p);
          closed = closed && !model.options[static_cast<std::size_t>(t)].empty();
        }
        first_next.push_back(next.size());
      }
      first_option.push_back(reward.size());
    }
  }
  int size() const { return static_cast<int>(first_option.size()) - 1; }
  double option_value(std::size_t o, const std::vector<double>& value) const {
    double v = 0;
    for (std::size_t i = first_next[o]; i < first_next[o + 1]; ++i)
      v += probability[i] * value[static_cast<std::size_t>(next[i])];
    return reward[o] + discount[o] * v;
  }
};

}  // namespace

SemiMdpSolution<double> value_iteration(const SemiMdp<double>& model, bool maximize, double relative_target,
                                        const std::vector<double>* initial) {
  const FlatModel flat(model);
  const int n = flat.size();
  const double d = flat.largest_discount;
  const double target = relative_target * std::max(1.0, d < 1 ? flat.reward_scale / (1 - d) : flat.reward_scale);
  // One discount d for every option of a closed model: with V' = BV and
  // V' - V in [lo, hi], V' + d/(1-d) [lo, hi] contains the fixed point
  // (MacQueen's bounds), so the midpoint is within d/(1-d) (hi - lo)/2 of it,
  // which shrinks with the span of V' - V, in general much faster than d^k.
  const bool span_bounds = flat.closed && d < 1 && flat.smallest_discount == d;
  SemiMdpSolution<double> solution;
  solution.value.assign(static_cast<std::size_t>(n), 0.0);
  if (initial && initial->size() == solution.value.size())
    for (int s = 0; s < n; ++s)  // a state without options keeps the value 0
      if (flat.first_option[static_cast<std::size_t>(s)] != flat.first_option[static_cast<std::size_t>(s) + 1])
        solution.value[static_cast<std::size_t>(s)] = (*initial)[static_cast<std::size_t>(s)];
  solution.choice.assign(static_cast<std::size_t>(n), 0);
  std::vector<double> next(static_cast<std::size_t>(n), 0.0);
  for (long iteration = 0;; ++iteration) {
    if ((iteration & 255) == 0) run_control().tick(256);  // progress: value-iteration sweeps
    double change = 0, lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for (int s = 0; s < n; ++s) {
      const std::size_t begin = flat.first_option[static_cast<std::size_t>(s)],
                        end = flat.first_option[static_cast<std::size_t>(s) + 1];
      if (begin == end) continue;
      double best = flat.option_value(begin, solution.value);
      int arg = 0;
      for (std::size_t o = begin + 1; o < end; ++o) {
        double q = flat.option_value(o, solution.value);
        if (maximize ? q > best : q < best) best = q, arg = static_cast<int>(o - begin);
      }
      next[static_cast<std::size_t>(s)] = best;
      solution.choice[static_cast<std::size_t>(s)] = arg;
      const double difference = best - solution.value[static_cast<std::size_t>(s)];
      change = std::max(change, std::fabs(difference));
      lowest = std::min(lowest, difference), highest = std::max(highest, difference);
    }
    std::swap(next, solution.value);
    if (change == 0) return solution;
    if (span_bounds) {
      const double bound = d / (1 - d) * (highest - lowest) / 2;
      if (bound <= target) {
        const double shift = d / (1 - d) * (highest + lowest) / 2;
        for (int s = 0; s < n; ++s)
          if (flat.first_option[static_cast<std::size_t>(s)] != flat.first_option[static_cast<std::size_t>(s) + 1])
            solution.value[static_cast<std::size_t>(s)] += shift;
        solution.error_bound = bound;
        return solution;
      }
    } else {
      const double bound = d >= 1 ? change : change * d / (1 - d);
      if (bound <= target) {
        solution.error_bound = bound;
        return solution;
      }
    }
    if (iteration > 100000000) throw NotConvergedError("value iteration did not converge");
  }
}

OLC_FOR_EACH_SCALAR(OLC_SEMI_MDP_DETAIL_INSTANTIATIONS, )

}  // namespace olc::detail

namespace olc {

namespace {

// certified_error evaluates the residual in a wider format than the values,
// so that its own rounding is negligible beside the residual: double in the
// x87 extended format (a 64-bit significand where the platform has it), MPFR
// at twice the bits. `unit` is the wider format's unit roundoff.
template <class S>
struct WiderResidual;

template <>
struct WiderResidual<double> {
  using type = long double;
  static type widen(double x) { return x; }
  static type unit() { return std::ldexp(1.0L, -std::numeric_limits<long double>::digits); }
  static double up(type x) {
    double d = static_cast<double>(x);
    if (static_cast<type>(d) < x) d = std::nextafter(d, HUGE_VAL);
    return d;
  }
};

template <>
struct WiderResidual<Mpfr> {
  using type = Mpfr;
  static type widen(const Mpfr& x) {
    Mpfr w(0);  // made at the wider default precision, then set exactly
    mpfr_set(w.backend().data(), x.backend().data(), MPFR_RNDN);
    return w;
  }
  static type unit() { return ScalarTraits<Mpfr>::unit_roundoff(); }
};

template <class W>
W magnitude(const W& x) {
  return x < W(0) ? W(-x) : x;
}

// Doubles MPFR's default precision while it lives (values are made at the
// precision current when they are made); nothing for double.
template <class S>
struct WiderScope {};
template <>
struct WiderScope<Mpfr> {
  unsigned digits = Mpfr::default_precision();
  WiderScope() { Mpfr::default_precision(2 * digits + 2); }
  ~WiderScope() { Mpfr::default_precision(digits); }
  WiderScope(const WiderScope&) = delete;
  WiderScope& operator=(const WiderScope&) = delete;
};

}  // namespace

template <class S>
S certified_error(const SemiMdp<S>& model, const std::vector<S>& value, bool maximize, const std::vector<int>* choice) {
  if constexpr (is_exact<S>()) {
    return S(0);
  } else {
    using Wide = WiderResidual<S>;
    using W = typename Wide::type;
    std::optional<W> bound_wide;
    {
      [[maybe_unused]] WiderScope<S> scope;
      const W u = Wide::unit();
      // B contracts by the largest discount times an option's total mass:
      // rounded laws may sum to a little more than 1.
      W largest(0), residual(0), rounding(0), d(0);
      for (const auto& v : value) largest = std::max(largest, Wide::widen(abs_value(v)));
      for (int s = 0; s < model.size(); ++s) {
        const auto& options = model.options[static_cast<std::size_t>(s)];
        if (options.empty()) continue;
        std::optional<W> best;
        for (int o = 0; o < static_cast<int>(options.size()); ++o) {
          const auto& option = options[static_cast<std::size_t>(o)];
          const W discount = Wide::widen(option.discount);
          W mass(0);
          for (const auto& [t, p] : option.next) mass += Wide::widen(p);
          d = std::max(d, discount * mass * (W(1) + W(static_cast<double>(option.next.size() + 2)) * u));
          if (choice && (*choice)[static_cast<std::size_t>(s)] != o) continue;
          // r + d sum_t p_t V_t: m products, m + 1 sums and the product by d,
          // each within u of exact (the standard model, in the wider format).
          W sum(0);
          for (const auto& [t, p] : option.next)
            sum += Wide::widen(p) * Wide::widen(value[static_cast<std::size_t>(t)]);
          const W q = Wide::widen(option.reward) + discount * sum;
          const W terms = magnitude(Wide::widen(option.reward)) + discount * mass * largest;
          rounding = std::max(rounding, W(static_cast<double>(option.next.size() + 4)) * u * terms);
          if (!best || (maximize ? q > *best : q < *best)) best = q;
        }
        const W v = Wide::widen(value[static_cast<std::size_t>(s)]);
        residual = std::max(residual, magnitude(W(*best - v)));
      }
      if (d >= W(1)) throw std::runtime_error("a model with discount 1 has no certified error bound");
      // The residual's subtraction (u (|BV| + |V|)), then the sum, 1 - d and
      // the division each within u: a factor 1 + 4u covers them.
      const W numerator = residual + rounding + W(3) * u * largest;
      bound_wide = numerator / (W(1) - d) * (W(1) + W(4) * u);
    }
    if constexpr (std::is_same_v<S, Mpfr>) {
      Mpfr out(0);
      mpfr_set(out.backend().data(), bound_wide->backend().data(), MPFR_RNDU);
      return out * (Mpfr(1) + Mpfr(2) * unit_roundoff<Mpfr>());
    } else {
      return Wide::up(*bound_wide) * (1 + 2 * unit_roundoff<double>());
    }
  }
}

namespace {

// The model in double when every number of it fits one and every discount is
// below 1 (value iteration then converges); nullopt otherwise.
std::optional<SemiMdp<double>> double_copy(const SemiMdp<Rational>& model) {
  SemiMdp<double> copy;
  copy.options.resize(model.options.size());
  for (std::size_t s = 0; s < model.options.size(); ++s)
    for (const auto& o : model.options[s]) {
      if (!fits_double(o.reward) || !fits_double(o.discount) || o.discount >= 1) return std::nullopt;
      Option<double> d{to_double(o.reward), to_double(o.discount), {}};
      d.next.reserve(o.next.size());
      for (const auto& [t, p] : o.next) {
        if (!fits_double(p)) return std::nullopt;
        d.next.push_back({t, to_double(p)});
      }
      copy.options[s].push_back(std::move(d));
    }
  return copy;
}

}  // namespace

namespace {
// Many options over few states (the chunked fixed point of a small MDP: A^h
// chunks per state): a round of policy iteration is one pass over the options
// and one evaluation, at most a dense elimination over the states (n^3 / 3),
// and a few rounds do what value iteration needs many passes over the options
// for. Where that elimination costs more than a pass, value iteration.
template <class S>
bool prefer_policy_iteration(const SemiMdp<S>& model) {
  double states = 0, entries = 0, options = 0;
  for (const auto& list : model.options) {
    if (list.empty()) continue;
    ++states, options += static_cast<double>(list.size());
    for (const auto& o : list) entries += static_cast<double>(o.next.size());
  }
  return options >= 16 * states && states * states * states / 3 <= entries;
}
}  // namespace

template <class S>
SemiMdpSolution<S> solve_semi_mdp(const SemiMdp<S>& model, bool maximize) {
  SemiMdpSolution<S> solution;
  if constexpr (ScalarTraits<S>::iterative_solves) {
    try {
      if (prefer_policy_iteration(model)) {
        solution = detail::policy_iteration(model, maximize);
        solution.method = "policy iteration in double (many options per state), SCC-wise sparse elimination";
      } else {
        solution = detail::value_iteration(model, maximize);
        solution.method = "value iteration in double, certified error bound";
      }
    } catch (const NotConvergedError&) {
      // Near gamma = 1 without span bounds value iteration can stop short of
      // its target; policy iteration solves each policy directly (and the
      // certified bound below holds whatever the method).
      solution = detail::policy_iteration(model, maximize);
      solution.method = "policy iteration in double (value iteration did not converge), SCC-wise sparse elimination";
    }
  } else if constexpr (is_exact<S>()) {
    // Storm's exact mode: the float policy is a guess, exact policy iteration
    // from it ends at the exact optimum whatever the guess was.
    std::optional<SemiMdpSolution<double>> guess;
    if (const auto copy = double_copy(model)) {
      // Only a guess: where value iteration in double gives up (gamma near 1
      // without span bounds), exact policy iteration needs no guess.
      try {
        guess = prefer_policy_iteration(*copy) ? detail::policy_iteration(*copy, maximize)
                                               : detail::value_iteration(*copy, maximize);
      } catch (const NotConvergedError&) {
      }
    }
    if (guess) {
      solution = detail::policy_iteration(model, maximize, &guess->choice);
      solution.method =
          prefer_policy_iteration(model)
              ? "policy iteration, warm-started by policy iteration in double, SCC-wise sparse elimination"
              : "policy iteration, warm-started by value iteration in double, SCC-wise sparse elimination";
    } else {
      solution = detail::policy_iteration(model, maximize);
      solution.method = "policy iteration from the first options, SCC-wise sparse elimination";
    }
  } else {
    solution = detail::policy_iteration(model, maximize);
    solution.method = "policy iteration from the first options, SCC-wise sparse elimination in MPFR";
  }
  if constexpr (!is_exact<S>())
    solution.error_bound = std::max(solution.error_bound, certified_error(model, solution.value, maximize));
  return solution;
}

OLC_FOR_EACH_SCALAR(OLC_SEMI_MDP_INSTANTIATIONS, )

}  // namespace olc
