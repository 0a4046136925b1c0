// Shared pieces of the sweep definitions (reports/sweeps_*.cpp).
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "reports/hypotheses.hpp"
#include "reports/sweep.hpp"
#include "solvers/executed_value.hpp"

namespace olc::reports::detail {

inline int as_int(const Rational& x) { return static_cast<int>(boost::multiprecision::numerator(x)); }

inline std::string require(bool ok, const std::string& why) { return ok ? std::string() : why; }

inline std::string in_unit_interval(const Point& p, const std::string& name, bool open_low, bool open_high) {
  const Rational& x = p.at(name);
  if ((open_low ? x <= 0 : x < 0) || (open_high ? x >= 1 : x > 1))
    return name + " must lie in " + std::string(open_low ? "(" : "[") + "0, 1" + (open_high ? ")" : "]");
  return "";
}

// The columns every random-instance sweep starts with.
inline std::vector<ColumnSpec> instance_columns() {
  return {{"seed", ColumnType::integer, "seed of the random instance (mdp/random_instances.hpp)"},
          {"states", ColumnType::integer, "|S|"},
          {"actions", ColumnType::integer, "|A|"},
          {"h", ColumnType::integer, "critic chunk length"},
          {"gamma", ColumnType::rational, "discount"}};
}

inline void describe(const Instance<Rational>& instance, Cells& cells) {
  cells["states"] = static_cast<long long>(instance.mdp.num_states());
  cells["actions"] = static_cast<long long>(instance.mdp.num_actions());
  cells["h"] = static_cast<long long>(instance.h);
  cells["gamma"] = instance.mdp.gamma;
}

// s in supp(P_D(s_t)): where the results' claims live.
inline bool in_support(const DataDistribution<Rational>& data, int s) {
  auto states = support_states(data);
  return std::find(states.begin(), states.end(), s) != states.end();
}

inline std::string state_name(const Mdp<Rational>& mdp, int s) {
  return s < 0 ? std::string() : mdp.state_names[static_cast<std::size_t>(s)];
}

// The facts a sweep reads at a construction's state exist there.
inline void require_facts(const Analysis<Rational>& a, std::initializer_list<const char*> quantities) {
  if (auto missing = a.missing(quantities)) throw std::runtime_error("not evaluated: " + *missing);
}

// The row's main check; a row that a missing quantity left without checks is
// an error of the sweep's instance family.
inline const Check<Rational>& main_check(const ResultRow<Rational>& row) {
  if (row.checks.empty()) throw std::runtime_error(row.label + " not evaluated: " + row.not_evaluated.value_or("?"));
  return row.main();
}

// bound, actual and the state attaining actual, from a check of the result's
// row (properties/results/): the worst state of the result's scope, at the
// worst end of each interval (the end an upper bound must cover, or the one a
// lower bound must stay below, whatever the free choices are).
inline void put_check(const ResultRow<Rational>& row, const Mdp<Rational>& mdp, Cells& cells) {
  const auto& check = main_check(row);
  cells["bound"] = check.bound;
  cells["actual"] = check.lower_bound ? check.actual.lo : check.actual.hi;
  cells["state"] = state_name(mdp, check.witness);
}

inline std::string interval_note(const ExecutedValue<Rational>& executed, const std::vector<int>& states) {
  for (int s : states)
    if (!executed.exact_at(s))
      return "some executed values are intervals (uncovered states); actual uses the worst end";
  return "";
}

}  // namespace olc::reports::detail
