// The bodies of properties/analysis.hpp's entry points, compiled once per scalar (explicit
// instantiations at the end; the header declares them extern).
#include "properties/analysis.hpp"

#include <iomanip>
#include <sstream>

namespace olc {

template <class S>
std::vector<ResultRow<S>> theorem_panel(const Analysis<S>& a) {
  std::vector<ResultRow<S>> rows{results::thm_bcvbias(a), results::corollary_vb(a), results::thm_ddyn_con(a)};
  if (a.have_chunks)
    for (auto row :
         {results::thm_suboptact(a), results::thm_suboptdqc(a), results::thm_compare(a), results::thm_optvar(a),
          results::thm_ssf_bound(a), results::thm_lottery(a), results::prop_comparetight(a)})
      rows.push_back(std::move(row));
  return rows;
}

namespace detail {

// The panel again with the other reading of uncovered states (V_ac, V~_ac,
// V+_ac where it differs); each row it changes gets a note with the other
// verdict and actual (docs/values.md: both readings, never a silent choice).
template <class S>
void note_other_uncovered_reading(Analysis<S>& a) {
  if (a.other_uncovered.empty()) return;
  Analysis<S> other = a;
  for (const auto& [quantity, value] : a.other_uncovered) {
    if (quantity == "V_ac") other.v_ac = value;
    if (quantity == "V~_ac") other.v_tilde_ac = value;
    if (quantity == "V+_ac") other.v_plus_ac = value;
  }
  const auto rows = theorem_panel(other);
  auto shown = [](const S& x) {
    std::ostringstream out;
    out << to_text(x);
    if constexpr (is_exact<S>())
      if (out.str().find('/') != std::string::npos) out << " (" << std::setprecision(4) << to_double(x) << ")";
    return out.str();
  };
  for (auto& row : a.theorems)
    for (const auto& o : rows) {
      if (o.label != row.label || o.checks.empty() || row.checks.empty()) continue;
      const auto &mine = row.main().actual, &theirs = o.main().actual;
      // Floating modes: a change within the two actuals' certified errors is
      // rounding, not another reading.
      const S within = row.main().actual_error + o.main().actual_error;
      if (o.verdict == row.verdict && abs_value(mine.lo - theirs.lo) <= within &&
          abs_value(mine.hi - theirs.hi) <= within)
        continue;
      std::string changed;
      for (const auto& [quantity, value] : a.other_uncovered) changed += (changed.empty() ? "" : ", ") + quantity;
      row.note += std::string(row.note.empty() ? "" : "; ") + "with --uncovered " +
                  completion_name(other_completion(a.uncovered)) + " (a " +
                  (a.uncovered == Completion::chunk ? "single action" : "whole chunk") +
                  " where the data never starts, which changes " + changed + "): " + verdict_text(o.verdict) +
                  ", actual " +
                  (theirs.lo == theirs.hi ? shown(theirs.lo) : "[" + shown(theirs.lo) + ", " + shown(theirs.hi) + "]");
    }
}

}  // namespace detail

template <class S>
Analysis<S> analyse_instance(const Instance<S>& instance, const AnalysisOptions& options) {
  auto a = compute_facts(instance, options);
  evaluate_tie_breaks(a, options);  // before the panel: a tie-break that does not exist removes V+_ac
  a.theorems = theorem_panel(a);
  detail::note_other_uncovered_reading(a);
  return a;
}

template <class S>
ReachedAnalysis<S> analyse_reached(const Instance<S>& instance, const std::optional<std::vector<int>>& kept,
                                   const AnalysisOptions& options) {
  ReachedAnalysis<S> out;
  if (!kept || static_cast<int>(kept->size()) == instance.mdp.num_states()) {
    out.analysis = analyse_instance(instance, options);
    return out;
  }
  out.reached_instance = std::make_unique<const Instance<S>>(induced_instance(instance, *kept));
  out.analysed_index.assign(static_cast<std::size_t>(instance.mdp.num_states()), -1);
  for (std::size_t i = 0; i < kept->size(); ++i)
    out.analysed_index[static_cast<std::size_t>((*kept)[i])] = static_cast<int>(i);
  out.analysis = analyse_instance(*out.reached_instance, options);
  return out;
}

template <class S>
const ResultRow<S>* find_row(const Analysis<S>& a, const std::string& label) {
  for (const auto& row : a.theorems)
    if (row.label == label) return &row;
  return nullptr;
}

template <class S>
bool needs_exact_recheck(const ResultRow<S>& row) {
  // A floating "violated" is a claim against the paper (exit 3): confirmed
  // exactly wherever that is affordable, like every undecided row.
  if (row.verdict == Verdict::undecided || row.verdict == Verdict::violated) return true;
  for (const auto& h : row.hypotheses)
    if (h.holds == Truth::undecided) return true;
  return false;
}

template <class S>
int recheck_exactly(Analysis<S>& a, const Instance<Rational>& exact, const AnalysisOptions& options) {
  if constexpr (is_exact<S>()) {
    return 0;
  } else {
    bool needed = false;
    for (const auto& row : a.theorems) needed = needed || needs_exact_recheck(row);
    if (!needed || exact.mdp.num_states() > options.limits.exact_recheck_max_states ||
        a.supported_chunks > options.limits.exact_recheck_max_chunks)
      return 0;
    const auto e = analyse_instance(exact, options);
    int changed = 0;
    for (auto& row : a.theorems) {
      if (!needs_exact_recheck(row)) continue;
      const auto* exact_row = find_row(e, row.label);
      if (!exact_row || exact_row->hypotheses.size() != row.hypotheses.size()) continue;
      for (std::size_t i = 0; i < row.hypotheses.size(); ++i) row.hypotheses[i].holds = exact_row->hypotheses[i].holds;
      row.hypotheses_hold = exact_row->hypotheses_hold;
      for (std::size_t i = 0; i < row.checks.size() && i < exact_row->checks.size(); ++i)
        row.checks[i].verdict = exact_row->checks[i].verdict;
      row.recheck =
          std::string(row.verdict == Verdict::violated ? "violated within rounding" : "undecided within rounding") +
          "; re-checked in exact arithmetic: " + verdict_text(exact_row->verdict);
      row.verdict = exact_row->verdict;
      ++changed;
    }
    return changed;
  }
}

template <class S>
bool any_violated(const std::vector<ResultRow<S>>& rows) {
  for (const auto& row : rows)
    if (row.verdict == Verdict::violated) return true;
  return false;
}

OLC_FOR_EACH_SCALAR(OLC_ANALYSIS_INSTANTIATIONS, )

}  // namespace olc
