// One solver for every value in olc: a semi-MDP in which each state offers
// options, each a (reward, discount, next-state law) triple. A primitive
// action is an option with discount gamma; a chunk executed open-loop is one
// with discount gamma^h. Rational: policy iteration warm-started by value
// iteration in double, exact comparisons. MPFR: policy iteration from the
// first options. Both evaluate a policy component by component (strongly
// connected components of the chosen options, solved sinks first), each by
// sparse elimination. double: value iteration with a certified error bound.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mdp/limits.hpp"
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

// A solver that stopped before its target (value iteration near gamma = 1
// without span bounds, policy iteration cycling on rounding): a refusal, not
// a wrong value; solve_semi_mdp falls back to the other method.
struct NotConvergedError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class S>
struct SemiMdpSolution {
  std::vector<S> value;
  std::vector<int> choice;  // the option attaining value (first one on ties)
  S error_bound{0};         // sup-norm bound on |value - exact value| (0 in exact arithmetic)
  std::string method;       // how the values were computed, for a report to say
  int policy_rounds = 0;    // policy evaluations done (0: value iteration alone)
};

// The smallest difference counted as an improvement or a tie-breaker
// (ScalarTraits, mdp/scalar.hpp).
template <class S>
S improvement_tolerance() {
  return ScalarTraits<S>::improvement_tolerance();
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

namespace detail {
// sum p * value[s] in rationals with one canonicalisation at the end: the
// terms are added as integers over a running denominator, and only a term
// whose denominator neither equals nor divides it costs a gcd. (Each GMP mpq
// operation takes gcds; the values of one evaluation share denominators, and
// a chunk's probabilities share powers of the same few.)
inline Rational exact_dot(const std::vector<std::pair<int, Rational>>& next, const std::vector<Rational>& value) {
  mpz_t num, den, term_num, term_den, g;
  mpz_inits(num, den, term_num, term_den, g, nullptr);
  mpz_set_ui(den, 1);
  for (const auto& [s, p] : next) {
    const auto* pq = p.backend().data();
    const auto* vq = value[static_cast<std::size_t>(s)].backend().data();
    if (mpz_sgn(mpq_numref(pq)) == 0 || mpz_sgn(mpq_numref(vq)) == 0) continue;
    mpz_mul(term_num, mpq_numref(pq), mpq_numref(vq));
    mpz_mul(term_den, mpq_denref(pq), mpq_denref(vq));
    if (mpz_cmp(term_den, den) == 0) {
      mpz_add(num, num, term_num);
    } else if (mpz_divisible_p(den, term_den)) {
      mpz_divexact(g, den, term_den);
      mpz_addmul(num, term_num, g);
    } else {  // num/den + tn/td = (num td/g + tn den/g) / (den td/g), g = gcd(den, td)
      mpz_gcd(g, den, term_den);
      mpz_divexact(term_den, term_den, g);
      mpz_mul(num, num, term_den);
      mpz_divexact(g, den, g);
      mpz_addmul(num, term_num, g);
      mpz_mul(den, den, term_den);
    }
  }
  Rational out;
  auto* q = out.backend().data();
  mpz_swap(mpq_numref(q), num);
  mpz_swap(mpq_denref(q), den);
  mpq_canonicalize(q);
  mpz_clears(num, den, term_num, term_den, g, nullptr);
  return out;
}
}  // namespace detail

inline Rational option_value(const Option<Rational>& o, const std::vector<Rational>& value) {
  return o.reward + o.discount * detail::exact_dot(o.next, value);
}

// A linear solve stopped at its memory limit (linear_solve_memory,
// mdp/limits.hpp): the factor of a component of `states` states outgrew it
// after `rows` rows.
struct LinearSolveLimitError : std::runtime_error {
  LinearSolveLimitError(int states, int rows, std::uint64_t limit)
      : std::runtime_error("the linear solve over a strongly connected component of " + std::to_string(states) +
                           " states needs more than " + std::to_string(limit >> 20) +
                           " MiB (the limit, reached after " + std::to_string(rows) + " of its rows)") {}
};

// Value of a fixed choice of option per state: solves (I - d P) V = r by
// strongly connected components of the graph of the chosen options, sinks
// first; a single state in closed form, a larger component by sparse Gaussian
// elimination restricted to it (no pivoting: the system is diagonally
// dominant), which ticks run_control per row and throws LinearSolveLimitError
// past linear_solve_memory().
template <class S>
std::vector<S> evaluate_choice(const SemiMdp<S>& model, const std::vector<int>& choice);

namespace detail {

template <class S>
bool better(const S& candidate, const S& incumbent, bool maximize, const S& tolerance) {
  return maximize ? candidate > incumbent + tolerance : candidate < incumbent - tolerance;
}

// Strongly connected components of the graph with arcs arcs[s], sinks
// first: a component comes after every component it reaches (Tarjan's
// order). Iterative, so no input can overflow the call stack.
std::vector<std::vector<int>> components_sinks_first(const std::vector<std::vector<int>>& arcs);

// From `initial` (a choice per state) or the first option of every state,
// until no option is better by improvement_tolerance. Rational: the returned
// choice is then the first option attaining the value at each state.
template <class S>
SemiMdpSolution<S> policy_iteration(const SemiMdp<S>& model, bool maximize, const std::vector<int>* initial = nullptr);

// Value iteration on the model in flat (CSR) arrays, from `initial` (a
// previous solution, say) or 0, with the stopping rule |V_{k+1} - V_k|
// (d/(1-d)) <= target, d the largest discount: then |V_{k+1} - V| <= that
// bound (contraction). When every option has the same discount d and none
// leads to a state without options, the tighter span rule: MacQueen's bounds,
// d/(1-d) (max - min of V_{k+1} - V_k) / 2 <= target, about the midpoint.
// The target is relative to the value scale max|r| / (1 - d)
// (value_iteration_target, mdp/limits.hpp).
SemiMdpSolution<double> value_iteration(const SemiMdp<double>& model, bool maximize,
                                        double relative_target = value_iteration_target,
                                        const std::vector<double>* initial = nullptr);

// Compiled once per scalar in solvers/semi_mdp.cpp.
#define OLC_SEMI_MDP_DETAIL_INSTANTIATIONS(PREFIX, S)                                            \
  PREFIX template SemiMdpSolution<S> policy_iteration<S>(const SemiMdp<S>& model, bool maximize, \
                                                         const std::vector<int>* initial);
OLC_FOR_EACH_SCALAR(OLC_SEMI_MDP_DETAIL_INSTANTIATIONS, extern)

}  // namespace detail

// A posteriori error bound in the floating modes (docs/verdicts.md): B, the
// model's Bellman operator (max or min over options, or the fixed `choice`),
// is a d-contraction with d the largest discount times an option's total mass
// (a rounded law may sum to a little over 1), so |V - V_exact| <=
// |BV - V| / (1 - d), V_exact the fixed point of the model as stored. BV - V
// is evaluated in a wider format (long double for double, twice the bits for
// MPFR), its rounding bounded in the standard model. 0 in exact mode.
template <class S>
S certified_error(const SemiMdp<S>& model, const std::vector<S>& value, bool maximize,
                  const std::vector<int>* choice = nullptr);

template <class S>
SemiMdpSolution<S> solve_semi_mdp(const SemiMdp<S>& model, bool maximize);

// Compiled once per scalar in solvers/semi_mdp.cpp.
#define OLC_SEMI_MDP_INSTANTIATIONS(PREFIX, S)                                                                \
  PREFIX template std::vector<S> evaluate_choice<S>(const SemiMdp<S>& model, const std::vector<int>& choice); \
  PREFIX template S certified_error<S>(const SemiMdp<S>& model, const std::vector<S>& value, bool maximize,   \
                                       const std::vector<int>* choice);                                       \
  PREFIX template SemiMdpSolution<S> solve_semi_mdp<S>(const SemiMdp<S>& model, bool maximize);
OLC_FOR_EACH_SCALAR(OLC_SEMI_MDP_INSTANTIATIONS, extern)

}  // namespace olc
