#include "mdp/import_common.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

namespace olc {

using boost::multiprecision::mpz_int;

std::optional<WrittenNumber> parse_written_number(const std::string& text) {
  auto q = parse_rational(text);
  if (!q) return std::nullopt;
  bool decimal = text.find_first_of(".eE") != std::string::npos;
  return WrittenNumber{*q, decimal};
}

namespace {

Rational floor_of(const Rational& x) {
  mpz_int n = boost::multiprecision::numerator(x), d = boost::multiprecision::denominator(x);
  mpz_int q = n / d;  // truncates toward zero
  if (n < 0 && q * d != n) q -= 1;
  return Rational(q);
}

// Simplest fraction in [lo, hi], 0 <= lo <= hi, by continued fractions.
Rational simplest_between(const Rational& lo, const Rational& hi) {
  Rational f = floor_of(lo);
  if (f == lo) return lo;
  if (f + 1 <= hi) return f + 1;
  // Both in (f, f + 1): x = f + 1 / y with y in [1 / (hi - f), 1 / (lo - f)].
  return f + Rational(1) / simplest_between(Rational(1) / (hi - f), Rational(1) / (lo - f));
}

std::string decimal(const Rational& x) {
  std::ostringstream out;
  out.precision(17);
  out << to_double(x);
  return out.str();
}

}  // namespace

Rational simplest_within(const Rational& x, const Rational& eps) {
  if (eps == 0) return x;
  if (x < 0) return -simplest_within(-x, eps);
  Rational lo = x - eps;
  if (lo <= 0) return Rational(0);
  return simplest_between(lo, x + eps);
}

std::vector<Rational> exact_distribution(const std::vector<WrittenNumber>& row, const NumberRules& rules,
                                         const std::string& where) {
  std::vector<Rational> as_written, snapped;
  Rational sum(0), snapped_sum(0);
  for (const auto& p : row) {
    if (p.value < 0) throw InputError(where, "probability " + to_text(p.value) + " is negative");
    as_written.push_back(p.value);
    sum += p.value;
    // Snapping never removes a transition: tiny probabilities stay as written.
    Rational s = p.decimal && p.value > rules.snap ? simplest_within(p.value, rules.snap) : p.value;
    snapped.push_back(s);
    snapped_sum += s;
  }
  if (snapped_sum == 1) return snapped;
  if (sum == 1) return as_written;
  if (sum == 0 || abs_value(sum - 1) > rules.sum_tolerance)
    throw InputError(where, "probabilities sum to " + to_text(sum) + " (" + decimal(sum) + "), not 1 (tolerance " +
                                decimal(rules.sum_tolerance) + ")");
  for (auto& p : as_written) p /= sum;
  return as_written;
}

std::string display_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::string read_text_file(const std::string& path) {
  if (path == "-") return std::string((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<TextLine> split_lines(const std::string& text, bool commas) {
  auto trim = [](const std::string& f) {
    auto b = f.find_first_not_of(" \t\r"), e = f.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
  };
  std::vector<TextLine> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    TextLine t;
    t.number = ++number;
    if (commas && line.find(',') != std::string::npos) {
      // Comma-separated: an empty field between two commas is kept (and rejected later).
      std::string field;
      std::istringstream cells(line);
      while (std::getline(cells, field, ',')) t.fields.push_back(trim(field));
      if (!line.empty() && trim(line).back() == ',') t.fields.push_back("");
    } else {
      std::istringstream words(line);
      std::string field;
      while (words >> field) t.fields.push_back(field);
    }
    out.push_back(std::move(t));
  }
  return out;
}

std::string at_line(const std::string& file, int line) { return display_name(file) + ": line " + std::to_string(line); }

std::string at_field(const std::string& file, int line, std::size_t field) {
  return at_line(file, line) + ", field " + std::to_string(field + 1);
}

bool is_absorbing(const Mdp<Rational>& mdp, int s) {
  for (int a = 0; a < mdp.num_actions(); ++a)
    if (mdp.available(s, a) && mdp.transition_probability(s, a, s) != 1) return false;
  return true;
}

namespace {
bool whole_number(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}
}  // namespace

std::vector<std::string> ordered_names(const std::set<std::string>& names) {
  std::vector<std::string> out(names.begin(), names.end());
  if (std::all_of(out.begin(), out.end(), whole_number))
    std::stable_sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
      auto strip = [](const std::string& s) { return s.substr(std::min(s.find_first_not_of('0'), s.size() - 1)); };
      std::string x = strip(a), y = strip(b);
      return x.size() != y.size() ? x.size() < y.size() : x < y;
    });
  return out;
}

int find_by_name_or_index(const std::vector<std::string>& names, const std::string& key) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == key) return static_cast<int>(i);
  if (!whole_number(key) || key.size() > 9) return -1;
  int i = std::stoi(key);
  return i < static_cast<int>(names.size()) ? i : -1;
}

std::string key_text(const nlohmann::json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

}  // namespace olc
