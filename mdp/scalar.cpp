#include "mdp/scalar.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <new>
#include <sstream>

#include "mdp/out_of_memory.hpp"

namespace olc {
namespace {

using boost::multiprecision::mpz_int;

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// Base-10 digits to an integer; leading zeros stripped so GMP never reads octal.
mpz_int decimal_integer(const std::string& digits) {
  std::size_t first = digits.find_first_not_of('0');
  return first == std::string::npos ? mpz_int(0) : mpz_int(digits.substr(first));
}

// An optionally signed decimal: digits, optional fraction, optional exponent.
std::optional<Rational> parse_decimal(const std::string& text) {
  std::size_t i = 0;
  bool negative = false;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) negative = text[i++] == '-';
  std::string integer_part, fraction_part;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) integer_part += text[i++];
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) fraction_part += text[i++];
  }
  if (integer_part.empty() && fraction_part.empty()) return std::nullopt;
  long long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) exp_negative = text[i++] == '-';
    std::string digits;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) digits += text[i++];
    if (digits.empty()) return std::nullopt;
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));  // "1e0000001" is 1e1
    if (digits.size() > 6) return std::nullopt;
    exponent = std::stoll(digits) * (exp_negative ? -1 : 1);
  }
  if (i != text.size()) return std::nullopt;
  mpz_int mantissa = decimal_integer(integer_part + fraction_part);
  exponent -= static_cast<long long>(fraction_part.size());
  mpz_int scale = boost::multiprecision::pow(mpz_int(10), static_cast<unsigned>(exponent < 0 ? -exponent : exponent));
  Rational value = exponent < 0 ? Rational(mantissa, scale) : Rational(mantissa * scale);
  return negative ? Rational(-value) : value;
}

void* gmp_allocate(std::size_t size) {
  void* p = std::malloc(size);
  if (!p) throw std::bad_alloc();
  return p;
}
void* gmp_reallocate(void* old, std::size_t, std::size_t size) {
  void* p = std::realloc(old, size);
  if (!p) throw std::bad_alloc();
  return p;
}
void gmp_free(void* p, std::size_t) { std::free(p); }

}  // namespace

void throw_bad_alloc_from_gmp() { mp_set_memory_functions(gmp_allocate, gmp_reallocate, gmp_free); }

std::optional<Rational> parse_rational(const std::string& raw) {
  std::string text;
  for (char c : raw)
    if (!std::isspace(static_cast<unsigned char>(c))) text += c;
  auto slash = text.find('/');
  if (slash == std::string::npos) return parse_decimal(text);
  std::string num = text.substr(0, slash), den = text.substr(slash + 1);
  bool negative = !num.empty() && (num[0] == '-' || num[0] == '+') ? num[0] == '-' : false;
  if (!num.empty() && (num[0] == '-' || num[0] == '+')) num = num.substr(1);
  if (!all_digits(num) || !all_digits(den)) return std::nullopt;
  mpz_int d = decimal_integer(den);
  if (d == 0) return std::nullopt;
  Rational value(decimal_integer(num), d);
  return negative ? Rational(-value) : value;
}

std::string to_text(const Rational& x) { return x.str(); }

std::string to_text(const Mpfr& x) {
  return x.str(static_cast<std::streamsize>(Mpfr::default_precision()), std::ios_base::fmtflags(0));
}

std::string to_text(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

}  // namespace olc
