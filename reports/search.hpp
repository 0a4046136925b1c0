// Worst-case search (olc_search, docs/search.md): the instance that pushes a
// result's bound hardest. Instances are built from integer counts (every
// probability, weight and reward a multiple of 1/resolution), so the instance
// scored in double is exactly the Rational instance re-evaluated at the end;
// constraints a result needs (D* optimal, rewards in [0, 1], the mixture's
// shape) are kept by construction, every hypothesis is computed by the
// result's module through the theorem panel (properties/analysis.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mdp/data.hpp"
#include "properties/analysis.hpp"

namespace olc::reports {

// ratio: actual / bound (bound / actual for a lower bound); difference:
// actual - bound (bound - actual for a lower bound). Either way larger is
// harder, and a ratio > 1 or a difference > 0 breaks the bound.
enum class SearchObjective { ratio, difference };

// The behaviour of the searched data components (D's, not D*'s).
enum class DataRepresentation { mixed, stationary, time_indexed, open_loop };

struct SearchOptions {
  std::string label;
  int states = 3, actions = 2, h = 2;
  std::optional<Rational> gamma;  // empty: searched over k/20, k = 1..19
  int resolution = 12;            // probabilities, weights and rewards are multiples of 1/resolution
  int components = 2;             // most random components of D
  DataRepresentation representation = DataRepresentation::mixed;
  double budget_seconds = 30;
  // At most this many double evaluations in all (0: no cap; at least one per
  // restart), split across the restarts like the budget; the search stops at whichever comes first, and
  // under the cap alone its path depends on the seed only, not on the
  // machine's speed.
  std::uint64_t max_evaluations = 0;
  std::uint64_t seed = 1;
  int restarts = 8;
  SearchObjective objective = SearchObjective::ratio;
  int exact_candidates = 8;      // best distinct instances of the double search re-evaluated exactly
  bool star_everywhere = false;  // D* (and D°) start from every state, as in the sweeps; else searched
};

// The results olc_search has an instance family for, in the paper's order.
const std::vector<std::string>& searchable_labels();

// Why the options cannot be searched (one line), or nothing.
std::optional<std::string> search_options_error(const SearchOptions& options);

struct SearchProgress {
  double seconds = 0;
  std::uint64_t evaluations = 0, in_scope = 0;
  int restart = 0;
  std::optional<double> best;  // best double objective so far
};

struct SearchResult {
  bool found = false;  // some instance was in scope exactly
  Instance<Rational> instance;
  bool lower_bound = false;
  Rational bound{0}, actual_lo{0}, actual_hi{0};
  std::optional<Rational> ratio;  // undefined where the bound (or, for a lower bound, actual) is not positive
  Rational difference{0};
  Verdict verdict = Verdict::not_evaluated;
  double double_objective = 0;  // the objective the double search gave this instance
  std::uint64_t evaluations = 0, in_scope = 0;
  int exact_evaluations = 0;
  std::uint64_t exact_rechecks = 0;  // undecided rows of the double search re-decided exactly
  bool interrupted = false;
  double seconds = 0;
  std::string rejection;  // why the last exactly re-evaluated candidate was rejected, if one was
};

// The objective of a panel row's main check, or nothing where it is
// undefined (not evaluated; ratio with a bound, or a lower bound's actual,
// that is not positive beyond its error). The same function scores double
// and exact rows.
template <class S>
std::optional<S> search_objective(const ResultRow<S>& row, SearchObjective objective) {
  if (row.not_evaluated || row.checks.empty()) return std::nullopt;
  const auto& c = row.main();
  if (c.verdict == Verdict::not_evaluated) return std::nullopt;
  // Where free choices (uncovered states, ties) leave an interval, the end
  // that every choice attains: a ratio > 1 is then a certain violation.
  const S& actual = c.lower_bound ? c.actual.hi : c.actual.lo;
  if (objective == SearchObjective::difference) return c.lower_bound ? c.bound - actual : actual - c.bound;
  // A denominator within its certified error of 0 (floating modes) gives a
  // ratio of rounding noise: undefined, as a 0 denominator is exactly.
  if (c.lower_bound) {
    if (actual > c.actual_error) return c.bound / actual;
    return std::nullopt;
  }
  if (c.bound > c.bound_error) return actual / c.bound;
  return std::nullopt;
}

// Runs the search: `progress` about twice a second, `improved` at each new
// best of the double search; stops early when *cancel becomes true (the
// best so far is still re-evaluated exactly and returned).
SearchResult run_search(const SearchOptions& options, const std::atomic<bool>* cancel = nullptr,
                        const std::function<void(const SearchProgress&)>& progress = {},
                        const std::function<void(const SearchProgress&)>& improved = {});

}  // namespace olc::reports
