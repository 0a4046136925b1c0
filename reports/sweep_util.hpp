// Shared pieces of the sweep definitions (reports/sweeps_*.cpp).
#pragma once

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

// max over `states` of V*(s) - value, with value at its worst (lo) end: the
// gap an upper bound must cover whatever the free choices are.
struct Gap {
  Rational value{0};
  int state = -1;
  bool exact = true;  // every interval was a point
};

inline Gap worst_gap(const std::vector<Rational>& reference, const ExecutedValue<Rational>& executed,
                     const std::vector<int>& states) {
  Gap g;
  for (int s : states) {
    Rational d = reference[static_cast<std::size_t>(s)] - executed.lo[static_cast<std::size_t>(s)];
    if (g.state < 0 || d > g.value) g.value = d, g.state = s;
    g.exact = g.exact && executed.exact_at(s);
  }
  return g;
}

inline std::string interval_note(const Gap& g) {
  return g.exact ? std::string() : "some executed values are intervals (uncovered states); actual uses the worst end";
}

}  // namespace olc::reports::detail
