// Scalar types and exact number parsing. Every quantity is computed in one
// scalar chosen at run time: exact rationals on GMP,
// MPFR floats of run-time precision, or double.
#pragma once

// GCC 12 warns falsely (-Wrestrict, GCC bug 105329) in Boost's
// format_float_string, which mpfr's str() instantiates; the code is Boost's.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include <boost/multiprecision/gmp.hpp>
#include <boost/multiprecision/mpfr.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace olc {

// Expression templates off: generic code may then use `auto`.
using Rational = boost::multiprecision::number<boost::multiprecision::gmp_rational, boost::multiprecision::et_off>;
using Mpfr = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<0>, boost::multiprecision::et_off>;

enum class ScalarKind { exact, mpfr, floating };

// The scalars the kernel is compiled for, once each: every kernel .cpp ends
// with M(, S) for each of them (explicit instantiations) and its header
// declares M(extern, S) (docs/architecture.md).
#define OLC_FOR_EACH_SCALAR(M, PREFIX) M(PREFIX, ::olc::Rational) M(PREFIX, ::olc::Mpfr) M(PREFIX, double)

// Parses "3", "-2/7", "0.1", "1.5e-3" exactly; nullopt for anything else
// (including inf, nan and a zero denominator).
std::optional<Rational> parse_rational(const std::string& text);

template <class S>
S from_rational(const Rational& q);
template <>
inline Rational from_rational<Rational>(const Rational& q) {
  return q;
}
template <>
inline double from_rational<double>(const Rational& q) {
  return q.convert_to<double>();
}
template <>
inline Mpfr from_rational<Mpfr>(const Rational& q) {
  return Mpfr(boost::multiprecision::numerator(q)) / Mpfr(boost::multiprecision::denominator(q));
}

// What the kernel needs to know of a scalar, in one place: the solvers,
// the parallel maps and the error bounds ask these, never the type itself.
template <class S>
struct ScalarTraits;

template <>
struct ScalarTraits<Rational> {
  static constexpr ScalarKind kind = ScalarKind::exact;
  static constexpr bool exact = true;              // comparisons decide; every error bound is 0
  static constexpr bool thread_safe = true;        // the parallel maps may split work across threads
  static constexpr bool iterative_solves = false;  // values by policy iteration with exact linear solves
  static Rational unit_roundoff() { return Rational(0); }
  // The smallest difference the solvers count as an improvement or a tie-breaker.
  static Rational improvement_tolerance() { return Rational(0); }
  // Bytes a value holds on the heap beyond sizeof (a linear solve's memory limit).
  static std::size_t heap_bytes(const Rational& x) {
    const auto* q = x.backend().data();
    return (mpz_size(mpq_numref(q)) + mpz_size(mpq_denref(q))) * sizeof(mp_limb_t);
  }
};

template <>
struct ScalarTraits<Mpfr> {
  static constexpr ScalarKind kind = ScalarKind::mpfr;
  static constexpr bool exact = false;
  static constexpr bool thread_safe = false;  // MPFR's default precision is per-thread state
  static constexpr bool iterative_solves = false;
  // The unit roundoff u of docs/verdicts.md: every operation x op y returns
  // (x op y)(1 + d) with |d| <= u; the error bounds are multiples of it.
  // MPFR rounds correctly to nearest, so u = 2^-p at the default precision's
  // p bits (Boost sets p from the decimal digits, above 3.32 bits a digit).
  static Mpfr unit_roundoff() {
    Mpfr u(1);
    mpfr_mul_2si(u.backend().data(), u.backend().data(), -static_cast<long>(default_bits()), MPFR_RNDN);
    return u;
  }
  // The precision p in bits of a value made now.
  static long default_bits() { return static_cast<long>(mpfr_get_prec(Mpfr(0).backend().data())); }
  static Mpfr improvement_tolerance() {  // a few hundred ulps of the precision
    return boost::multiprecision::pow(Mpfr(10), -static_cast<int>(Mpfr::default_precision()) + 10);
  }
  static std::size_t heap_bytes(const Mpfr& x) { return mpfr_custom_get_size(mpfr_get_prec(x.backend().data())); }
};

template <>
struct ScalarTraits<double> {
  static constexpr ScalarKind kind = ScalarKind::floating;
  static constexpr bool exact = false;
  static constexpr bool thread_safe = true;
  static constexpr bool iterative_solves = true;  // value iteration: a dense solve would not scale
  static double unit_roundoff() { return std::ldexp(1.0, -53); }
  static double improvement_tolerance() { return 1e-12; }
  static std::size_t heap_bytes(double) { return 0; }
};

template <class S>
constexpr bool is_exact() {
  return ScalarTraits<S>::exact;
}

// The unit roundoff of the scalar (0 for exact rationals).
template <class S>
S unit_roundoff() {
  return ScalarTraits<S>::unit_roundoff();
}

// Exact text: "p/q" for rationals, all significant digits for floats.
std::string to_text(const Rational& x);
std::string to_text(const Mpfr& x);
std::string to_text(double x);

inline double to_double(const Rational& x) { return x.convert_to<double>(); }
inline double to_double(const Mpfr& x) { return x.convert_to<double>(); }
inline double to_double(double x) { return x; }

// The exact value of a scalar (every double and MPFR float is a dyadic
// rational): what the enclosures of docs/verdicts.md compute with.
inline Rational exact_rational(const Rational& x) { return x; }
inline Rational exact_rational(double x) { return Rational(x); }
inline Rational exact_rational(const Mpfr& x) {
  Rational q;
  mpfr_get_q(q.backend().data(), x.backend().data());
  return q;
}

// The least scalar not below q (outward rounding of an enclosure's end or of
// an error bound; exact for rationals).
template <class S>
S round_up(const Rational& q);
template <>
inline Rational round_up<Rational>(const Rational& q) {
  return q;
}
template <>
inline double round_up<double>(const Rational& q) {
  double d = q.convert_to<double>();
  if (Rational(d) < q) d = std::nextafter(d, HUGE_VAL);
  return d;
}
template <>
inline Mpfr round_up<Mpfr>(const Rational& q) {
  Mpfr x;
  mpfr_set_q(x.backend().data(), q.backend().data(), MPFR_RNDU);
  return x;
}

inline Rational abs_value(const Rational& x) { return boost::multiprecision::abs(x); }
inline Mpfr abs_value(const Mpfr& x) { return boost::multiprecision::abs(x); }
inline double abs_value(double x) { return std::fabs(x); }

// gamma^k by repeated multiplication (exact for rationals).
template <class S>
S power(const S& base, int k) {
  S result(1);
  for (int i = 0; i < k; ++i) result *= base;
  return result;
}

}  // namespace olc
