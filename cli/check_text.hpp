// olc_check's readable report (the JSON report is cli/check_report.hpp):
// the summary, the instance's constants, the values of the states shown and
// the theorem panel. Compiled apart from the tool's options so that the two
// compile in parallel.
#pragma once

#include <string>
#include <vector>

#include "properties/analysis.hpp"

namespace olc {

struct TextOptions {
  std::string file;                 // as the user named it
  std::string scalar;               // exact, mpfr or double
  int digits = 50;                  // mpfr's significant digits
  bool chunks = true;               // false: --no-chunks
  int exact_digits = 8;             // significant digits of a value shown
  bool full = false;                // every value in full (p/q always)
  bool all_ties = false;            // every tied chunk listed
  std::vector<std::string> states;  // --states: the states shown (empty: the default choice)
};

// The state indices --states names (all states when it is empty; else the
// data's start states on a large instance), in the whole instance; without
// --states, only states the analysis reached. `reached` may be null only
// with --states (the names are checked before the analysis).
template <class S>
std::vector<int> shown_states(const Mdp<S>& mdp, const TextOptions& options, const ReachedAnalysis<S>* reached);

template <class S>
std::string report_text(const Instance<S>& instance, const ReachedAnalysis<S>& reached, const TextOptions& options,
                        const std::vector<int>& shown);

#define OLC_CHECK_TEXT_INSTANTIATIONS(PREFIX, S)                                                             \
  PREFIX template std::vector<int> shown_states<S>(const Mdp<S>& mdp, const TextOptions& options,            \
                                                   const ReachedAnalysis<S>* reached);                       \
  PREFIX template std::string report_text<S>(const Instance<S>& instance, const ReachedAnalysis<S>& reached, \
                                             const TextOptions& options, const std::vector<int>& shown);
OLC_FOR_EACH_SCALAR(OLC_CHECK_TEXT_INSTANTIATIONS, extern)

}  // namespace olc
