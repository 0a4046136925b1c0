// What olc_check computes and reports for one instance, shared with the
// Python module (docs/python.md) so that both give the same analysis: how an
// instance is read and converted for each --scalar, the analysis with its
// exact re-check, and the olc-report/2 object of --json
// (docs/report-format.md).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mdp/json_io.hpp"
#include "mdp/limits.hpp"
#include "mdp/representable.hpp"
#include "properties/analysis.hpp"

namespace olc {

// The options of olc_check that change what is computed or reported.
struct CheckSettings {
  std::string scalar = "exact";  // exact, mpfr or double
  int digits = 50;               // decimal digits of precision for mpfr
  bool chunks = true;            // false: --no-chunks
  std::uint64_t max_chunks = Limits{}.max_chunks;
  bool exact_recheck = true;                 // false: --no-exact-recheck
  bool all_states = false;                   // --all-states: analyse the states the data never reaches too
  Completion uncovered = Completion::chunk;  // --uncovered: V_ac, V~_ac, V+_ac at uncovered states
};

// The analysis of `instance`: of the states the data reaches
// (mdp/reachable.hpp), or of every state with settings.all_states. In the
// floating modes the rows rounding leaves undecided are re-decided on `exact`
// (the strict exact reading; null: none), restricted to the same states.
template <class S>
ReachedAnalysis<S> check_analysis(const Instance<S>& instance, const CheckSettings& settings,
                                  const Instance<Rational>* exact);

// The olc-report/2 object of `olc_check --json`.
template <class S>
nlohmann::ordered_json report_json(const Instance<S>& instance, const ReachedAnalysis<S>& reached,
                                   const CheckSettings& settings);

// "N results checked: H hold, ..." (the report's summary line).
template <class S>
std::string summary_line(const std::vector<ResultRow<S>>& rows);

#define OLC_CHECK_REPORT_INSTANTIATIONS(PREFIX, S)                                                                 \
  PREFIX template ReachedAnalysis<S> check_analysis<S>(const Instance<S>& instance, const CheckSettings& settings, \
                                                       const Instance<Rational>* exact);                           \
  PREFIX template nlohmann::ordered_json report_json<S>(                                                           \
      const Instance<S>& instance, const ReachedAnalysis<S>& reached, const CheckSettings& settings);              \
  PREFIX template std::string summary_line<S>(const std::vector<ResultRow<S>>& rows);
OLC_FOR_EACH_SCALAR(OLC_CHECK_REPORT_INSTANTIATIONS, extern)

// Reads the instance as olc_check does for settings.scalar and returns
// visit(instance, exact): `read(options)` reads it with the given reader
// options; exact mode needs every sum to be exactly 1, the floating modes
// accept sums within 1e-9 (docs/input-format.md) and pass the strict exact
// reading for the re-check (null when the sums are not exactly 1).
template <class Read, class Visit>
auto with_instance_in_scalar(const Read& read, const ReadOptions& limits, const CheckSettings& settings,
                             const Visit& visit) {
  ReadOptions read_options = limits;
  if (settings.scalar != "exact") read_options.sum_tolerance = Rational(1, 1000000000);
  auto exact = read(read_options);
  if (settings.scalar == "exact") return visit(exact, static_cast<const Instance<Rational>*>(nullptr));
  // Past the re-check's size limit (or without it) the re-check would not
  // run: no second, strict reading.
  std::optional<Instance<Rational>> strict;
  if (settings.exact_recheck && exact.mdp.num_states() <= Limits{}.exact_recheck_max_states) {
    try {
      strict = read(limits);
    } catch (const InputError&) {
    }
  }
  const Instance<Rational>* recheck = strict ? &*strict : nullptr;
  if (settings.scalar == "mpfr") {
    Mpfr::default_precision(static_cast<unsigned>(settings.digits));
    return visit(convert_instance<Mpfr>(exact), recheck);
  }
  require_double(exact);
  return visit(convert_instance<double>(exact), recheck);
}

}  // namespace olc
