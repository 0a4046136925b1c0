// The floating error bounds are enclosures (docs/verdicts.md): on random
// instances of every data representation, at gammas up to 1 - 10^-7, the exact
// value of every bound, actual quantity, hypothesis constant and per-state
// value lies within its certified error of the double and the MPFR value,
// compared in exact arithmetic. The same comparison shows the bounds are
// useful: the stated error of each kind of quantity stays within a stated
// factor of the largest error observed. OLC_ENCLOSURE_SEEDS sets the number of
// instances per representation and gamma (the default suite runs a few;
// `ctest -L enclosures_full` runs 300).
#include <gtest/gtest.h>

#include <cstdlib>
#include <iomanip>
#include <map>
#include <sstream>

#include "properties/analysis.hpp"
#include "support/representations.hpp"

using namespace olc;

namespace test_enclosures {
namespace {

// The gammas of the test: each rounds in double and MPFR, and the last ones
// make the closed forms grow like 1 / (1 - gamma)^3.
std::vector<Rational> gammas() {
  return {Rational(9, 10), Rational(999, 1000), Rational(99999, 100000), Rational(1) - Rational(1, 10000000)};
}

int seeds_per_case(int fallback) {
  if (const char* env = std::getenv("OLC_ENCLOSURE_SEEDS")) return std::max(1, std::atoi(env));
  return fallback;
}

// Per kind of quantity: how many were compared, the largest observed error
// relative to the value's size, and the largest stated error relative to the
// same size (so that the two can be compared across instances).
struct Tally {
  int compared = 0, outside = 0;
  Rational observed{0}, stated{0};
};

class Enclosures {
 public:
  explicit Enclosures(std::string where) : where_(std::move(where)) {}
  void set_case(std::string c) { case_ = std::move(c); }

  // |floating - exact| <= error, decided exactly.
  template <class S>
  void point(const std::string& kind, const S& floating, const S& error, const Rational& exact, const Rational& size) {
    const Rational observed = abs_value(exact_rational(floating) - exact);
    record(kind, observed, observed > exact_rational(error), exact_rational(error), size);
    EXPECT_LE(observed, exact_rational(error))
        << where_ << " " << case_ << " " << kind << ": floating " << to_text(floating) << ", exact " << to_text(exact)
        << ", error bound " << to_text(error);
  }

  // [lo, hi] within error of a floating interval contains the exact one (an
  // interval over free choices: floating ties are a superset of the exact ones).
  template <class S>
  void interval(const std::string& kind, const S& lo, const S& hi, const S& error, const Rational& exact_lo,
                const Rational& exact_hi, const Rational& size) {
    const Rational e = exact_rational(error);
    const Rational below = exact_rational(lo) - exact_lo, above = exact_hi - exact_rational(hi);
    const Rational ends = std::max(abs_value(exact_rational(lo) - exact_lo), abs_value(exact_rational(hi) - exact_hi));
    record(kind, ends, below > e || above > e, e, size);
    EXPECT_LE(below, e) << where_ << " " << case_ << " " << kind << ": floating lo " << to_text(lo) << ", exact lo "
                        << to_text(exact_lo) << ", error bound " << to_text(error);
    EXPECT_LE(above, e) << where_ << " " << case_ << " " << kind << ": floating hi " << to_text(hi) << ", exact hi "
                        << to_text(exact_hi) << ", error bound " << to_text(error);
  }

  const std::map<std::string, Tally>& tallies() const { return tallies_; }
  void count_data_star(bool same) { ++(same ? same_star_ : other_star_); }
  void refused(const std::string& why) { ++refusals_[why]; }
  const std::map<std::string, int>& refusals() const { return refusals_; }
  int same_star() const { return same_star_; }
  int other_star() const { return other_star_; }

 private:
  void record(const std::string& kind, const Rational& observed, bool outside, const Rational& stated,
              const Rational& size) {
    auto& t = tallies_[kind];
    ++t.compared;
    if (outside) ++t.outside;
    const Rational scale = std::max(size, Rational(1));
    t.observed = std::max(t.observed, observed / scale);
    t.stated = std::max(t.stated, stated / scale);
  }
  std::string where_, case_;
  std::map<std::string, Tally> tallies_;
  int same_star_ = 0, other_star_ = 0;
  std::map<std::string, int> refusals_;
};

// The default D* is a greedy optimal policy (properties/data_star.hpp): the
// floating modes pick its action among those within rounding of the maximum,
// so near 1 - gamma = 0 it can be another policy than the exact one (its
// optimality is then undecided, and so is every row through D*). Its
// quantities are then of another D*, not roundings of the exact ones.
template <class S>
bool same_data_star(const Analysis<S>& f, const Analysis<Rational>& e) {
  if (e.data_star.source != "default") return true;
  const auto& x = std::get<MarkovBehaviour<S>>(f.data_star.data.components.at(0).behaviour).steps.at(0).at_state;
  const auto& y = std::get<MarkovBehaviour<Rational>>(e.data_star.data.components.at(0).behaviour).steps.at(0).at_state;
  for (std::size_t s = 0; s < y.size(); ++s)
    if (x[s].at(0).first != y[s].at(0).first) return false;
  return true;
}

template <class S>
bool through_data_star(const ResultRow<S>& row) {
  for (const auto& h : row.hypotheses)
    if (h.name.find("D*") != std::string::npos) return true;
  for (const auto& c : row.checks)
    if (c.claim.find("D*") != std::string::npos) return true;
  return false;
}

// Every quantity of the floating analysis f against the exact analysis e of
// the same instance (those through D* only where D* is the same policy).
template <class S>
void compare_analyses(Enclosures& out, const Analysis<S>& f, const Analysis<Rational>& e) {
  const bool star = same_data_star(f, e);
  out.count_data_star(star);
  Rational v_scale(1);
  for (const auto& v : e.optimal.V) v_scale = std::max(v_scale, abs_value(v));
  const int states = e.instance->mdp.num_states();
  for (int s = 0; s < states; ++s) {
    const auto i = static_cast<std::size_t>(s);
    out.point("V*", f.optimal.V[i], f.errors.value(f.optimal.error_bound, value_source("V*")), e.optimal.V[i], v_scale);
    if (auto it = e.vhat_ac.find(s); it != e.vhat_ac.end() && f.vhat_ac.count(s))
      out.point("Vhat_ac", f.vhat_ac.at(s), f.errors.value(f.vhat_ac_error, value_source("Vhat_ac")), it->second,
                v_scale);
    if (auto it = e.fixed_point.V.find(s); it != e.fixed_point.V.end() && f.fixed_point.V.count(s))
      out.point("Vhat+_ac", f.fixed_point.V.at(s), f.errors.value(f.fixed_point.error_bound, value_source("Vhat+_ac")),
                it->second, v_scale);
    if (auto it = e.nstep.V.find(s); it != e.nstep.V.end() && f.nstep.V.count(s))
      out.point("Vhat+_n", f.nstep.V.at(s), f.errors.value(f.nstep.error_bound, value_source("Vhat+_n")), it->second,
                v_scale);
    if (!e.v_star_ac.V.empty() && !f.v_star_ac.V.empty())
      out.point("V*_ac", f.v_star_ac.V[i], f.errors.value(f.v_star_ac.error_bound, value_source("V*_ac")),
                e.v_star_ac.V[i], v_scale);
    auto executed = [&](const char* kind, const ExecutedValue<S>& x, const ExecutedValue<Rational>& y) {
      if (x.lo.empty() || y.lo.empty()) return;
      out.interval(kind, x.lo[i], x.hi[i], f.errors.value(x.error_bound, value_source(kind)), y.lo[i], y.hi[i],
                   v_scale);
    };
    executed("V_ac", f.v_ac, e.v_ac);
    if (star) executed("V~_ac", f.v_tilde_ac, e.v_tilde_ac);
    executed("V+_ac", f.v_plus_ac, e.v_plus_ac);
    executed("V-bullet", f.v_bullet, e.v_bullet);
    executed("V+_n", f.v_plus_n, e.v_plus_n);
  }
  for (const auto& [s, at] : e.olc.per_state) {
    if (!f.olc.per_state.count(s)) continue;
    out.point("weak eps_h(s)", f.olc.per_state.at(s).weak_eps, f.errors.probability, at.weak_eps, Rational(1));
    out.point("strong eps_h(s)", f.olc.per_state.at(s).strong_eps, f.errors.probability, at.strong_eps, Rational(1));
  }
  ASSERT_EQ(f.theorems.size(), e.theorems.size());
  for (std::size_t r = 0; r < e.theorems.size(); ++r) {
    const auto& x = f.theorems[r];
    const auto& y = e.theorems[r];
    ASSERT_EQ(x.label, y.label);
    if (x.not_evaluated || y.not_evaluated || (!star && through_data_star(y))) continue;
    ASSERT_EQ(x.hypotheses.size(), y.hypotheses.size()) << x.label;
    for (std::size_t k = 0; k < y.hypotheses.size(); ++k)
      if (y.hypotheses[k].constant && x.hypotheses[k].constant)
        out.point(x.label + " constant " + std::to_string(k), *x.hypotheses[k].constant, x.hypotheses[k].error,
                  *y.hypotheses[k].constant, v_scale);
    ASSERT_EQ(x.checks.size(), y.checks.size()) << x.label;
    for (std::size_t c = 0; c < y.checks.size(); ++c) {
      const auto& xc = x.checks[c];
      const auto& yc = y.checks[c];
      if (xc.witness < 0 || yc.witness < 0) continue;  // no state in scope
      const Rational size = std::max(abs_value(yc.bound), v_scale);
      // thm:lottery's "bound" is what the instance attains: actual.hi, an
      // interval end (compared as such below), not a closed form.
      if (x.label != "thm:lottery") out.point(x.label + " bound", xc.bound, xc.bound_error, yc.bound, size);
      out.interval(x.label + " actual", xc.actual.lo, xc.actual.hi, xc.actual_error, yc.actual.lo, yc.actual.hi, size);
    }
  }
}

// Runs the comparison on `seeds` instances per representation and gamma;
// returns the tallies per scalar.
std::map<std::string, Enclosures> run(int seeds, std::map<std::string, int>& in_scope) {
  std::map<std::string, Enclosures> by_scalar{{"double", Enclosures("double")}, {"mpfr", Enclosures("mpfr")}};
  for (auto kind : test::all_representations())
    for (const Rational& gamma : gammas())
      for (int seed = 0; seed < seeds; ++seed) {
        random::RandomInstanceOptions o;
        o.gamma = gamma;
        Instance<Rational> exact;
        Analysis<Rational> e;
        try {
          exact = test::random_instance_of(kind, static_cast<std::uint64_t>(seed), o);
          e = analyse_instance(exact);
        } catch (const InputError&) {
          continue;  // e.g. episodes whose windows are not closed: rejected in every scalar
        }
        const std::string name = test::representation_name(kind);
        ++in_scope[name];
        std::ostringstream c;
        c << name << " seed " << seed << " gamma " << gamma;
        for (auto& [scalar, enclosures] : by_scalar) enclosures.set_case(c.str());
        // A floating analysis may refuse (value iteration in double gives up
        // near gamma = 1): an answer, not an error bound to check; counted.
        try {
          compare_analyses(by_scalar.at("double"), analyse_instance(convert_instance<double>(exact)), e);
        } catch (const std::runtime_error& error) {
          by_scalar.at("double").refused(error.what());
        }
        Mpfr::default_precision(50);
        try {
          compare_analyses(by_scalar.at("mpfr"), analyse_instance(convert_instance<Mpfr>(exact)), e);
        } catch (const std::runtime_error& error) {
          by_scalar.at("mpfr").refused(error.what());
        }
      }
  return by_scalar;
}

// The per-state values solved on the model's own options (value_source).
bool is_model_value(const std::string& kind) {
  return (kind == "V*" || kind == "V-bullet" || kind == "V+_n") && value_source(kind) == ValueSource::model;
}

}  // namespace

TEST(Enclosures, ExactValuesLieWithinTheFloatingErrorBounds) {
  const int seeds = seeds_per_case(3);
  std::map<std::string, int> in_scope;
  const auto by_scalar = run(seeds, in_scope);
  for (auto kind : test::all_representations()) {
    const std::string name = test::representation_name(kind);
    EXPECT_GE(in_scope[name], static_cast<int>(gammas().size()) * seeds / 2) << name << ": too few instances";
    std::cout << "[enclosures] " << name << ": " << in_scope[name] << " instances\n";
  }
  for (const auto& [scalar, enclosures] : by_scalar) {
    std::cout << "[enclosures] " << scalar << ": D* the exact policy on " << enclosures.same_star() << " instances, "
              << enclosures.other_star() << " others (their rows through D* not compared)\n";
    EXPECT_GE(enclosures.same_star(), 3 * enclosures.other_star()) << scalar;
    int refused = 0;
    for (const auto& [why, count] : enclosures.refusals()) {
      std::cout << "[enclosures] " << scalar << " refused " << count << " instances: " << why << "\n";
      refused += count;
    }
    EXPECT_LE(10 * refused, enclosures.same_star() + enclosures.other_star()) << scalar << ": too many refusals";
  }
  for (const auto& [scalar, enclosures] : by_scalar)
    for (const auto& [kind, t] : enclosures.tallies()) {
      EXPECT_EQ(t.outside, 0) << scalar << " " << kind;
      // Useful, not only sound: where the error comes from the model alone
      // (value_source: the model's own options) the stated error is within
      // 100 times the largest one observed (docs/verdicts.md, "How wide").
      if (is_model_value(kind) && t.observed > 0)
        EXPECT_LE(t.stated, 100 * t.observed) << scalar << " " << kind << ": the enclosure is needlessly wide";
      std::cout << "[enclosures] " << scalar << " " << std::left << std::setw(28) << kind << " " << std::setw(6)
                << t.compared << " outside " << t.outside << " observed " << std::setw(12) << to_double(t.observed)
                << " stated " << to_double(t.stated) << " ratio "
                << (t.observed > 0 ? to_double(t.stated / t.observed) : -1.0) << "\n";
    }
}

}  // namespace test_enclosures
