// The paper's algorithms (algo:dqc and the baselines of "Experimental Setup":
// QC, DQC, DQC-naive, NS, OS, QC-NS) at their tabular population fixed
// points (docs/algorithms.md). Each is one instance of a common shape:
//
//   critic   Q(s, k)  = E_D[R_{t:t+m} + gamma^m V(s_{t+m}) | s, a_{t:t+|k|} = k]
//   partial  Q^P(s, p) = kappa_d-expectile of Q(s, k) over k extending p,
//                        under P_D(k | s, p)            (eq:dqc-max)
//   value    V(s)     = kappa_b-quantile of Q^P(s, p) under P_D(p | s)
//                                                       (eq:imp-backup)
//   policy   best-of-N over p ~ P_D(p | s) by Q^P       (eq:dqc-final)
//   executed the first E actions of p blind, then re-plan.
//
// kappa = 1 is the hard maximum over the support. Expectile and quantile are
// monotone and translation-equivariant, so the value operator is a
// gamma^m-contraction in the sup norm: one fixed point.
//
// Exact mode: the active pieces (the expectile's split, the quantile's atom)
// are found by value iteration in double, the linear system of those pieces is
// solved exactly, and the result is accepted only if it satisfies the
// defining equations exactly; otherwise the pieces are re-read from the exact
// candidate and the system re-solved. Floating modes: the same, then the
// residual is computed in exact arithmetic on the model as stored, which
// certifies |V - V_exact| <= residual / (1 - gamma^m).
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mdp/chunk_limit.hpp"
#include "mdp/chunk_tree.hpp"
#include "mdp/limits.hpp"
#include "solvers/chunk_values.hpp"
#include "solvers/executed_value.hpp"
#include "solvers/optimal.hpp"

namespace olc {

enum class Algorithm { qc, dqc, dqc_naive, ns, os, qc_ns };
inline constexpr Algorithm all_algorithms[] = {Algorithm::qc, Algorithm::dqc, Algorithm::dqc_naive,
                                               Algorithm::ns, Algorithm::os,  Algorithm::qc_ns};

inline const char* algorithm_name(Algorithm a) {
  switch (a) {
    case Algorithm::qc:
      return "QC";
    case Algorithm::dqc:
      return "DQC";
    case Algorithm::dqc_naive:
      return "DQC-naive";
    case Algorithm::ns:
      return "NS";
    case Algorithm::os:
      return "OS";
    case Algorithm::qc_ns:
      return "QC-NS";
  }
  return "?";
}

// Where F(v) = kappa_b exactly, eq:imp-backup's quantile loss is minimised by
// the whole interval between v and the next atom; the paper does not say
// which end (docs/algorithms.md). lower: v; upper: the next atom.
enum class QuantileTie { lower, upper };
inline const char* quantile_tie_name(QuantileTie t) { return t == QuantileTie::lower ? "lower" : "upper"; }
inline std::optional<QuantileTie> parse_quantile_tie(const std::string& text) {
  if (text == "lower") return QuantileTie::lower;
  if (text == "upper") return QuantileTie::upper;
  return std::nullopt;
}

struct AlgorithmParameters {
  int h = 1;                        // critic chunk length
  int h_a = 1;                      // policy (partial) chunk length, 1 <= h_a <= h
  int n = 1;                        // n-step return length (NS, QC-NS)
  Rational kappa_d{1}, kappa_b{1};  // in (0, 1]; 1: the hard in-support maximum
  std::uint64_t best_of = 0;        // N of best-of-N; 0: N = infinity (the argmax)
  std::uint64_t max_chunks = Limits{}.max_chunks;
  QuantileTie quantile_tie = QuantileTie::lower;
  Completion uncovered = Completion::chunk;  // where execution leaves the data's start states
};

// N of best-of-N as written: 1 to 100000, or "inf" (0 in best_of).
inline std::optional<std::uint64_t> parse_best_of(const std::string& text) {
  if (text == "inf" || text == "infinity") return 0;
  if (text.empty() || text.size() > 6 || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const auto n = std::stoull(text);
  if (n < 1 || n > 100000) return std::nullopt;
  return n;
}

// Lengths: the critic conditions on a_{t:t+critic}, its target is the
// backup-step return; the policy picks a_{t:t+policy} and executes the
// first `executed` actions of it.
struct AlgorithmShape {
  int critic = 1, backup = 1, policy = 1, executed = 1;
};

// Throws std::invalid_argument for parameters outside their ranges and
// UndefinedQuantity where an algorithm does not exist for them (QC-NS with n < h_a).
inline AlgorithmShape algorithm_shape(Algorithm a, const AlgorithmParameters& p) {
  if (p.h < 1 || p.h_a < 1 || p.h_a > p.h || p.n < 1)
    throw std::invalid_argument("the algorithms need 1 <= h_a <= h and n >= 1");
  for (const Rational* k : {&p.kappa_d, &p.kappa_b})
    if (*k <= 0 || *k > 1) throw std::invalid_argument("kappa must lie in (0, 1]");
  switch (a) {
    case Algorithm::qc:
      return {p.h, p.h, p.h, p.h};
    case Algorithm::dqc:
      return {p.h, p.h, p.h_a, p.h_a};
    case Algorithm::dqc_naive:
      return {p.h, p.h, p.h, p.h_a};
    case Algorithm::ns:
      return {1, p.n, 1, 1};
    case Algorithm::os:
      return {1, 1, 1, 1};
    case Algorithm::qc_ns:
      if (p.n < p.h_a) throw UndefinedQuantity("QC-NS needs n >= h_a: its critic on h_a-chunks takes n-step targets");
      return {p.h_a, p.n, p.h_a, p.h_a};
  }
  return {};
}

template <class S>
struct CriticKey {
  std::vector<int> actions;  // a_{t:t+critic}
  S probability;             // P_D(k | s_t)
  Option<S> nominal;         // E_D[R_{t:t+m} | s, k], gamma^m, P_D(s_{t+m} | s, k)
};

template <class S>
struct PolicyKey {
  std::vector<int> actions;      // a_{t:t+policy}
  S probability;                 // P_D(p | s_t)
  std::vector<int> completions;  // indices of the critic keys extending p
};

template <class S>
struct AlgorithmStateModel {
  int state = 0;
  std::vector<CriticKey<S>> critic;
  std::vector<PolicyKey<S>> policy;
};

template <class S>
struct AlgorithmModel {
  AlgorithmShape shape;
  S discount{1}, kappa_d{1}, kappa_b{1};
  QuantileTie quantile_tie = QuantileTie::lower;
  int num_states = 0;
  std::vector<AlgorithmStateModel<S>> states;  // the support, ascending
};

namespace detail {

template <class S>
void add_scaled(std::vector<std::pair<int, S>>& into, const std::vector<std::pair<int, S>>& law, const S& weight) {
  for (const auto& [x, p] : law) {
    // The state by value: clang 14 cannot capture a structured binding.
    auto it = std::find_if(into.begin(), into.end(), [state = x](const auto& e) { return e.first == state; });
    if (it == into.end())
      into.push_back({x, p * weight});
    else
      it->second += p * weight;
  }
}

// Explicit segments and open-loop chunks have the data's segment length L:
// a chunk longer than that is not in the data.
template <class S>
void require_segment_length(const DataDistribution<S>& data, int length) {
  for (const auto& c : data.components) {
    std::size_t have = 0;
    if (const auto* o = std::get_if<OpenLoopBehaviour<S>>(&c.behaviour)) {
      for (const auto& chunks : o->chunks_at)
        if (!chunks.empty()) have = chunks.front().actions.size();
    } else if (const auto* e = std::get_if<EmpiricalBehaviour<S>>(&c.behaviour)) {
      if (!e->segments.empty()) have = e->segments.front().actions.size();
    } else {
      continue;
    }
    if (have < static_cast<std::size_t>(length))
      throw UndefinedQuantity("component '" + c.name + "' holds segments of " + std::to_string(have) +
                              " actions, fewer than the " + std::to_string(length) + " the algorithm's target needs");
  }
}

}  // namespace detail

// The tabular model of one algorithm: per start state of D its critic keys
// (with their nominal options) and policy keys. Throws UndefinedQuantity
// where s_{t+m} leaves the data (as Qhat+_ac does), ChunkLimitError past
// `max_chunks` supported backup-length chunks.
template <class S>
AlgorithmModel<S> algorithm_model(const Mdp<S>& mdp, const DataDistribution<S>& data, const AlgorithmShape& shape,
                                  const S& kappa_d, const S& kappa_b, std::uint64_t max_chunks,
                                  const char* what = "the algorithm's critic");

// How a kappa-expectile sits in its distribution: side[i] = 1 for values at
// or above it, 0 below, 2 for the single maximiser when kappa = 1. The
// expectile is then the weighted mean with weights kappa w_i (above) and
// (1 - kappa) w_i (below): linear in the values, piece by piece.
template <class S>
struct ImplicitMax {
  S value;
  std::vector<char> side;
};

// The kappa-expectile of the law sum_i w_i delta_{x_i} (w_i > 0): the root of
// kappa E[(X - t)_+] = (1 - kappa) E[(t - X)_+] (eq:imp-backup's expectile
// loss at its minimum). g(t) is strictly decreasing and linear between
// consecutive distinct values, so the root is in the first gap [y_j, y_{j+1}]
// whose split's linear root does not pass y_{j+1}.
template <class S>
ImplicitMax<S> expectile(const std::vector<S>& x, const std::vector<S>& w, const S& kappa);

// The kappa-quantile of sum_i w_i delta_{x_i} as the index of an atom
// attaining it: lower inf{v : F(v) >= kappa} (the smallest minimiser of
// eq:imp-backup's quantile loss), upper inf{v : F(v) > kappa} (the largest);
// they differ only where F(v) = kappa exactly. kappa = 1: the maximum.
// Weights are normalised by their sum.
template <class S>
std::size_t quantile(const std::vector<S>& x, const std::vector<S>& w, const S& kappa, QuantileTie tie);

template <class S>
std::size_t lower_quantile(const std::vector<S>& x, const std::vector<S>& w, const S& kappa) {
  return quantile(x, w, kappa, QuantileTie::lower);
}

// The operator's active pieces: per start state, per policy key, the
// expectile's sides over its completions, and the quantile's atom.
struct AlgorithmPieces {
  std::vector<std::vector<std::vector<char>>> side;
  std::vector<int> atom;
  bool operator==(const AlgorithmPieces&) const = default;
};

// One application of the operator at V (over all states; 0 off the support):
// Q over critic keys, Q^P over policy keys, the new V per start state and
// the pieces that produced it.
template <class S>
struct AlgorithmStep {
  std::vector<std::vector<S>> Q, QP;
  std::vector<S> V;  // per entry of model.states
  AlgorithmPieces pieces;
  // Per entry of model.states: F(V) = kappa_b exactly, so the two ends of the
  // quantile's minimisers differ there (QuantileTie).
  std::vector<char> quantile_tie;
};

template <class S>
AlgorithmStep<S> apply_algorithm_operator(const AlgorithmModel<S>& model, const std::vector<S>& value) {
  AlgorithmStep<S> out;
  const std::size_t n = model.states.size();
  out.Q.resize(n), out.QP.resize(n), out.V.resize(n);
  out.pieces.side.resize(n), out.pieces.atom.resize(n), out.quantile_tie.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& st = model.states[i];
    for (const auto& k : st.critic) out.Q[i].push_back(option_value(k.nominal, value));
    std::vector<S> weights;
    for (const auto& p : st.policy) {
      std::vector<S> x, w;
      for (int c : p.completions) {
        x.push_back(out.Q[i][static_cast<std::size_t>(c)]);
        w.push_back(st.critic[static_cast<std::size_t>(c)].probability);
      }
      auto e = expectile(x, w, model.kappa_d);
      out.QP[i].push_back(e.value);
      out.pieces.side[i].push_back(std::move(e.side));
      weights.push_back(p.probability);
    }
    const std::size_t atom = quantile(out.QP[i], weights, model.kappa_b, model.quantile_tie);
    const std::size_t other =
        quantile(out.QP[i], weights, model.kappa_b,
                 model.quantile_tie == QuantileTie::lower ? QuantileTie::upper : QuantileTie::lower);
    out.pieces.atom[i] = static_cast<int>(atom);
    out.quantile_tie[i] = out.QP[i][other] != out.QP[i][atom];
    out.V[i] = out.QP[i][atom];
  }
  return out;
}

// For fixed pieces V(s) is one mixture of the critic keys' options: the
// linear system of a fixed choice in the semi-MDP of those mixtures.
template <class S>
SemiMdp<S> piece_model(const AlgorithmModel<S>& model, const AlgorithmPieces& pieces);

template <class S>
std::vector<S> solve_pieces(const AlgorithmModel<S>& model, const AlgorithmPieces& pieces);

template <class S>
std::vector<S> spread(const AlgorithmModel<S>& model, const std::vector<S>& per_start);

namespace detail {

// Value iteration of the contraction in double: its pieces seed the solve.
inline std::vector<double> iterate_in_double(const AlgorithmModel<double>& model) {
  std::vector<double> value(static_cast<std::size_t>(model.num_states), 0.0);
  if (model.discount >= 1) throw std::runtime_error("the algorithms' fixed points need gamma < 1");
  for (long iteration = 0; iteration < 1000000; ++iteration) {
    auto step = apply_algorithm_operator(model, value);
    double change = 0, scale = 1;
    auto next = spread(model, step.V);
    for (std::size_t s = 0; s < next.size(); ++s)
      change = std::max(change, std::fabs(next[s] - value[s])), scale = std::max(scale, std::fabs(next[s]));
    value = std::move(next);
    if (change * model.discount / (1 - model.discount) <= 1e-13 * scale) break;
  }
  return value;
}

template <class To, class From, class Convert>
AlgorithmModel<To> convert_model(const AlgorithmModel<From>& in, Convert convert) {
  AlgorithmModel<To> out;
  out.shape = in.shape;
  out.discount = convert(in.discount), out.kappa_d = convert(in.kappa_d), out.kappa_b = convert(in.kappa_b);
  out.quantile_tie = in.quantile_tie;
  out.num_states = in.num_states;
  for (const auto& st : in.states) {
    AlgorithmStateModel<To> t;
    t.state = st.state;
    for (const auto& k : st.critic) {
      Option<To> o{convert(k.nominal.reward), convert(k.nominal.discount), {}};
      for (const auto& [x, p] : k.nominal.next) o.next.push_back({x, convert(p)});
      t.critic.push_back({k.actions, convert(k.probability), std::move(o)});
    }
    for (const auto& p : st.policy) t.policy.push_back({p.actions, convert(p.probability), p.completions});
    out.states.push_back(std::move(t));
  }
  return out;
}

}  // namespace detail

template <class S>
struct AlgorithmFixedPoint {
  AlgorithmModel<S> model;
  std::vector<S> V;       // over all states: V(s) at start states of D, 0 elsewhere
  AlgorithmStep<S> step;  // the operator at V: Q, Q^P and the pieces
  // Floating modes: the certified sup-norm distance to the exact fixed point
  // of the model as stored. 0 in exact mode, where V satisfies its
  // defining equations exactly.
  S error_bound{0};
  int piece_rounds = 0;  // linear solves until the pieces were consistent
  // Some start state has F(V) = kappa_b exactly (in the floating modes: on the
  // instance as rounded, at the computed V): the other QuantileTie reading
  // has another fixed point. Otherwise V is the fixed point of both.
  bool quantile_tie = false;
};

// The fixed point of the algorithm's operator on `model`. Exact mode throws
// std::runtime_error if 50 rounds of re-reading the pieces from the exact
// candidate do not reach a consistent set (never observed; docs/algorithms.md).
template <class S>
AlgorithmFixedPoint<S> algorithm_fixed_point(AlgorithmModel<S> model);

// The policy each algorithm extracts at a start state, over its policy keys.
template <class S>
struct ExtractedPolicy {
  std::vector<S> probability;  // finite N: P(pick p); N = infinity: 1/|argmax| on the argmax set
  std::vector<int> argmax;     // N = infinity: the tied maximisers (free choices)
  // Floating modes: false if two Q^P values that the policy's law tells apart
  // lie within their certified errors (the law may then be another).
  bool order_certain = true;
};

namespace detail {

template <class S>
S integer_power(S base, std::uint64_t exponent) {
  S result(1);
  while (exponent) {
    if (exponent & 1) result *= base;
    exponent >>= 1;
    if (exponent) base *= base;
  }
  return result;
}

}  // namespace detail

// Best-of-N from the behaviour's partial-chunk law P_D(p | s) by Q^P: with F
// the law's CDF over the Q^P values, the largest of N draws has value v with
// probability F(v)^N - F(v-)^N; a uniformly random choice among the draws
// attaining it picks each key at v in proportion to its P_D(p | s) (how ties
// are split). N = infinity: the argmax set over the supported keys.
template <class S>
ExtractedPolicy<S> best_of_n(const std::vector<S>& qp, const std::vector<S>& weights, std::uint64_t best_of,
                             const S& qp_error);

template <class S>
struct AlgorithmResult {
  Algorithm algorithm;
  AlgorithmShape shape;
  AlgorithmFixedPoint<S> fixed_point;
  std::map<int, ExtractedPolicy<S>> policy;  // per start state of D
  ExecutedValue<S> executed;                 // the true value of executing the policy
  bool order_certain = true;                 // every state's ExtractedPolicy::order_certain
  // Where it does not exist on this instance (executed values then empty).
  std::optional<std::string> not_evaluated;
  // The other readings where the paper is silent, kept only where they give
  // other values at a start state (docs/algorithms.md): the other end of the
  // quantile's minimisers (its whole result), and the true value with the
  // other completion of uncovered states.
  std::shared_ptr<const AlgorithmResult> other_quantile_tie;
  std::optional<ExecutedValue<S>> other_uncovered;
  Completion other_uncovered_completion = Completion::action;
  const AlgorithmStateModel<S>& at(int state) const {
    for (const auto& st : fixed_point.model.states)
      if (st.state == state) return st;
    throw std::out_of_range("not a start state of the data");
  }
};

// The policy's options: per start state the blind rollouts of the first E
// actions of its keys (a mixture for finite N, the tied keys for N = infinity).
template <class S>
std::vector<std::vector<Option<S>>> policy_options(const Mdp<S>& mdp, const AlgorithmResult<S>& r,
                                                   std::uint64_t best_of);

// One algorithm on one instance: fixed point, policy, true value.
template <class S>
AlgorithmResult<S> run_algorithm(const Mdp<S>& mdp, const DataDistribution<S>& data, Algorithm algorithm,
                                 const AlgorithmParameters& parameters, std::uint64_t max_nodes = 50000000);

// Every algorithm; one that does not exist here (UndefinedQuantity) is
// listed with the reason.
template <class S>
std::vector<AlgorithmResult<S>> run_algorithms(const Mdp<S>& mdp, const DataDistribution<S>& data,
                                               const AlgorithmParameters& parameters,
                                               std::uint64_t max_nodes = 50000000);

// Compiled once per scalar in solvers/algorithms.cpp.
#define OLC_ALGORITHMS_INSTANTIATIONS(PREFIX, S)                                                                      \
  PREFIX template AlgorithmModel<S> algorithm_model<S>(const Mdp<S>& mdp, const DataDistribution<S>& data,            \
                                                       const AlgorithmShape& shape, const S& kappa_d,                 \
                                                       const S& kappa_b, std::uint64_t max_chunks, const char* what); \
  PREFIX template ImplicitMax<S> expectile<S>(const std::vector<S>& x, const std::vector<S>& w, const S& kappa);      \
  PREFIX template std::size_t quantile<S>(const std::vector<S>& x, const std::vector<S>& w, const S& kappa,           \
                                          QuantileTie tie);                                                           \
  PREFIX template SemiMdp<S> piece_model<S>(const AlgorithmModel<S>& model, const AlgorithmPieces& pieces);           \
  PREFIX template std::vector<S> solve_pieces<S>(const AlgorithmModel<S>& model, const AlgorithmPieces& pieces);      \
  PREFIX template std::vector<S> spread<S>(const AlgorithmModel<S>& model, const std::vector<S>& per_start);          \
  PREFIX template AlgorithmFixedPoint<S> algorithm_fixed_point<S>(AlgorithmModel<S> model);                           \
  PREFIX template ExtractedPolicy<S> best_of_n<S>(const std::vector<S>& qp, const std::vector<S>& weights,            \
                                                  std::uint64_t best_of, const S& qp_error);                          \
  PREFIX template std::vector<std::vector<Option<S>>> policy_options<S>(                                              \
      const Mdp<S>& mdp, const AlgorithmResult<S>& r, std::uint64_t best_of);                                         \
  PREFIX template AlgorithmResult<S> run_algorithm<S>(const Mdp<S>& mdp, const DataDistribution<S>& data,             \
                                                      Algorithm algorithm, const AlgorithmParameters& parameters,     \
                                                      std::uint64_t max_nodes);                                       \
  PREFIX template std::vector<AlgorithmResult<S>> run_algorithms<S>(                                                  \
      const Mdp<S>& mdp, const DataDistribution<S>& data, const AlgorithmParameters& parameters,                      \
      std::uint64_t max_nodes);
OLC_FOR_EACH_SCALAR(OLC_ALGORITHMS_INSTANTIATIONS, extern)

}  // namespace olc
