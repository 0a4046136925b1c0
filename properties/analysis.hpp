// The full analysis of one instance: the facts (properties/facts.hpp) and the
// theorem panel, one row per result of the paper, each from its module in
// properties/results/ (hypotheses computed once, bound, actual, verdict).
// olc_check, the sweeps and the tests all read the panel from here.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mdp/reachable.hpp"
#include "properties/facts.hpp"
#include "properties/results/corollary_vb.hpp"
#include "properties/results/prop_comparetight.hpp"
#include "properties/results/thm_bcvbias.hpp"
#include "properties/results/thm_compare.hpp"
#include "properties/results/thm_ddyn_con.hpp"
#include "properties/results/thm_lottery.hpp"
#include "properties/results/thm_optvar.hpp"
#include "properties/results/thm_ssf_bound.hpp"
#include "properties/results/thm_suboptact.hpp"
#include "properties/results/thm_suboptdqc.hpp"

namespace olc {

template <class S>
std::vector<ResultRow<S>> theorem_panel(const Analysis<S>& a);

template <class S>
Analysis<S> analyse_instance(const Instance<S>& instance, const AnalysisOptions& options = {});

// The analysis of the states the data reaches (mdp/reachable.hpp): the
// analysis of the instance they induce, whose values at those states are the
// whole instance's. MDP-wide constants (eps of an eps-deterministic T,
// theta_h of def:ss, the reward scale) are those of the induced MDP: D is
// collected from it, so the paper's results hold with them (docs/report-format.md).
template <class S>
struct ReachedAnalysis {
  // The instance analysed: null when it is the whole instance.
  std::unique_ptr<const Instance<S>> reached_instance;
  // Per state of the whole instance, its number in the analysed instance
  // (-1: not reached from the data); empty when every state is analysed.
  std::vector<int> analysed_index;
  Analysis<S> analysis;  // analysis.instance is the analysed instance
  bool every_state() const { return analysed_index.empty(); }
  int analysed(int state) const { return every_state() ? state : analysed_index[static_cast<std::size_t>(state)]; }
  int not_reached() const {
    int count = 0;
    for (int index : analysed_index) count += index < 0;
    return count;
  }
};

// Analyses the instance induced by `kept` (ascending, closed under T: e.g.
// data_closure(instance)); nullopt or every state: the whole instance.
template <class S>
ReachedAnalysis<S> analyse_reached(const Instance<S>& instance, const std::optional<std::vector<int>>& kept,
                                   const AnalysisOptions& options = {});

template <class S>
const ResultRow<S>* find_row(const Analysis<S>& a, const std::string& label);

// A row that rounding leaves undecided (its verdict or one of its
// hypotheses): the floating modes re-decide it in exact arithmetic when the
// instance is small enough (docs/verdicts.md).
template <class S>
bool needs_exact_recheck(const ResultRow<S>& row);

// Replaces the verdict and hypothesis answers of every row that needs it by
// those of the exact analysis of `exact` (the same instance read exactly),
// saying so in the row. Returns how many rows were re-decided; 0 when none
// needed it or the instance is too large (the rows then stay undecided).
template <class S>
int recheck_exactly(Analysis<S>& a, const Instance<Rational>& exact, const AnalysisOptions& options);

// Exit status 3 of the tools: some row is a certain counterexample.
template <class S>
bool any_violated(const std::vector<ResultRow<S>>& rows);

// Compiled once per scalar in properties/analysis.cpp.
#define OLC_ANALYSIS_INSTANTIATIONS(PREFIX, S)                                                                   \
  PREFIX template std::vector<ResultRow<S>> theorem_panel<S>(const Analysis<S>& a);                              \
  PREFIX template Analysis<S> analyse_instance<S>(const Instance<S>& instance, const AnalysisOptions& options);  \
  PREFIX template ReachedAnalysis<S> analyse_reached<S>(                                                         \
      const Instance<S>& instance, const std::optional<std::vector<int>>& kept, const AnalysisOptions& options); \
  PREFIX template const ResultRow<S>* find_row<S>(const Analysis<S>& a, const std::string& label);               \
  PREFIX template bool needs_exact_recheck<S>(const ResultRow<S>& row);                                          \
  PREFIX template int recheck_exactly<S>(Analysis<S> & a, const Instance<Rational>& exact,                       \
                                         const AnalysisOptions& options);                                        \
  PREFIX template bool any_violated<S>(const std::vector<ResultRow<S>>& rows);
OLC_FOR_EACH_SCALAR(OLC_ANALYSIS_INSTANTIATIONS, extern)

}  // namespace olc
