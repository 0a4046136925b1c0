// What the result modules share: the hypotheses that several results state
// (assumption:data, D* optimal, OLC constants, support inclusions), each built
// from the facts of properties/facts.hpp in one place, and the evaluation of a
// closed form with its certified error.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "properties/facts.hpp"
#include "properties/verdict.hpp"

namespace olc::results {

template <class S>
std::string state_name(const Analysis<S>& a, int s);

// A constant in the paper's reward scale [0, 1] (value-type constants are
// computed in the user's units).
template <class S>
S in_units(const Analysis<S>& a, const S& x);

// assumption:data for D (or D*): the data's next states follow T given the
// history (properties/data_dynamics.hpp). The standing assumption of the
// paper's theory section, so a hypothesis of every result.
template <class S>
Hypothesis<S> obeys_dynamics(const Analysis<S>& a, bool star);

template <class S>
Hypothesis<S> star_optimal(const Analysis<S>& a);

template <class S>
Hypothesis<S> flagged_star_optimal(const Analysis<S>& a);

// The correction of corollary:vb and thm:suboptact (reports/errata.md):
// supp(P_D*(s_t)) contains the s_{t+h} of D*'s own segments.
template <class S>
Hypothesis<S> star_closed(const Analysis<S>& a);

// A hypothesis whose quantity was not evaluated is undecided, never a
// default read as holding (the rows needing it are not evaluated anyway).
template <class S>
void unless_evaluated(Hypothesis<S>& h, const Analysis<S>& a, const char* quantity);

template <class S>
Hypothesis<S> olc_constant(const std::string& who, bool strong, const OlcResult<S>& olc, const Analysis<S>& a);

template <class S>
Hypothesis<S> chunk_support(const Analysis<S>& a);

// A property that holds for a superset of pi+_ac's ties holds for the exact
// ties; one that fails only through near-ties of the floating modes is
// undecided (ChunkedFixedPoint::ties_certain).
template <class S>
Truth through_ties(const Analysis<S>& a, bool fails);

// The error of a value computed by a solver with certified error `solver`.
template <class S>
S value_error(const Analysis<S>& a, const S& solver, ValueSource source);

// An interval's end has no constraint beyond its constants' own.
template <class S>
S unbounded();

// The reward range as an enclosure: its computed value, and how far the
// input's range can be from it (the rounding of the rewards and of the
// subtraction); exactly 1 when the rewards lie in [0, 1].
template <class S>
Enclosed<S> reward_range(const Analysis<S>& a);

// bound = range * f(gamma, constants), enclosed from the constants' errors at
// the input's exact gamma (properties/verdict.hpp, enclose_closed_form);
// `low`/`high` keep the constants in their domains. f is generic over the
// scalar: [&](const auto& gamma, const auto& x) { return bounds::...(gamma, h, x[0]); }.
template <class S, class F>
void set_bound(Check<S>& check, const Analysis<S>& a, F f, const std::vector<S>& constants,
               const std::vector<S>& errors, const std::vector<S>& low, const std::vector<S>& high,
               bool in_reward_units = true) {
  const auto enclosed =
      enclose_closed_form<S>(f, a.instance->mdp.exact_gamma(),
                             in_reward_units ? reward_range(a) : Enclosed<S>{S(1), S(0)}, constants, errors, low, high);
  check.bound = enclosed.value;
  check.bound_error = enclosed.error;
}

// V*(s) - e(s) over an executed value's interval, and its error.
template <class S>
auto gap_to_optimal(const Analysis<S>& a, const ExecutedValue<S>& e) {
  return [&a, &e](int s) {
    const auto i = static_cast<std::size_t>(s);
    return ValueRange<S>{a.optimal.V[i] - e.hi[i], a.optimal.V[i] - e.lo[i]};
  };
}

template <class S>
S gap_error(const Analysis<S>& a, const ExecutedValue<S>& e, ValueSource source);

// A row whose result needs a quantity that does not exist on this instance:
// not evaluated, with the reason. Returns true when that is the case.
template <class S>
bool needs_missing(ResultRow<S>& row, const Analysis<S>& a, std::initializer_list<const char*> quantities);

// Compiled once per scalar in properties/results/common.cpp.
#define OLC_COMMON_INSTANTIATIONS(PREFIX, S)                                                                  \
  PREFIX template std::string state_name<S>(const Analysis<S>& a, int s);                                     \
  PREFIX template S in_units<S>(const Analysis<S>& a, const S& x);                                            \
  PREFIX template Hypothesis<S> obeys_dynamics<S>(const Analysis<S>& a, bool star);                           \
  PREFIX template Hypothesis<S> star_optimal<S>(const Analysis<S>& a);                                        \
  PREFIX template Hypothesis<S> flagged_star_optimal<S>(const Analysis<S>& a);                                \
  PREFIX template Hypothesis<S> star_closed<S>(const Analysis<S>& a);                                         \
  PREFIX template void unless_evaluated<S>(Hypothesis<S> & h, const Analysis<S>& a, const char* quantity);    \
  PREFIX template Hypothesis<S> olc_constant<S>(const std::string& who, bool strong, const OlcResult<S>& olc, \
                                                const Analysis<S>& a);                                        \
  PREFIX template Hypothesis<S> chunk_support<S>(const Analysis<S>& a);                                       \
  PREFIX template Truth through_ties<S>(const Analysis<S>& a, bool fails);                                    \
  PREFIX template S value_error<S>(const Analysis<S>& a, const S& solver, ValueSource source);                \
  PREFIX template S unbounded<S>();                                                                           \
  PREFIX template Enclosed<S> reward_range<S>(const Analysis<S>& a);                                          \
  PREFIX template S gap_error<S>(const Analysis<S>& a, const ExecutedValue<S>& e, ValueSource source);        \
  PREFIX template bool needs_missing<S>(ResultRow<S> & row, const Analysis<S>& a,                             \
                                        std::initializer_list<const char*> quantities);
OLC_FOR_EACH_SCALAR(OLC_COMMON_INSTANTIATIONS, extern)

}  // namespace olc::results
