#include "cli/check_report.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "olc/version.hpp"

namespace olc {

namespace {

using json = nlohmann::ordered_json;

// olc-report/2 (docs/report-format.md): a point is {"value": text, "decimal":
// number}; "value" is exact ("p/q" or an integer) in exact mode, the MPFR
// value to its --digits digits, or the double to 17 significant digits (it
// reads back to the same double); "decimal" is the nearest double (null when
// the value is beyond a double's range).
// The double nearest to x (to_double of a rational may truncate).
double nearest_double(const Rational& x) {
  const double d = to_double(x);
  if (!std::isfinite(d)) return d;
  double best = d;
  Rational best_error = abs(Rational(d) - x);
  for (double neighbour : {std::nextafter(d, -INFINITY), std::nextafter(d, INFINITY)}) {
    if (!std::isfinite(neighbour)) continue;
    const Rational error = abs(Rational(neighbour) - x);
    if (error < best_error) best = neighbour, best_error = error;
  }
  return best;
}
double nearest_double(const Mpfr& x) { return to_double(x); }  // MPFR rounds to nearest
double nearest_double(double x) { return x; }

template <class S>
json point(const S& x) {
  const double d = nearest_double(x);
  return {{"value", to_text(x)}, {"decimal", std::isfinite(d) ? json(d) : json(nullptr)}};
}

template <class S>
json optional_point(bool present, const S& x) {
  return present ? point(x) : json(nullptr);
}

// An interval is {"lo": point, "hi": point}, also when lo = hi.
template <class S>
json interval(const S& lo, const S& hi) {
  return {{"lo", point(lo)}, {"hi", point(hi)}};
}

template <class S>
json interval(const ExecutedValue<S>& e, int s) {
  if (e.lo.empty()) return nullptr;  // not evaluated (the report's not_evaluated says why)
  return interval(e.lo[static_cast<std::size_t>(s)], e.hi[static_cast<std::size_t>(s)]);
}

template <class S>
json interval(const ValueRange<S>& r) {
  return interval(r.lo, r.hi);
}

const char* truth_key(Truth t) { return t == Truth::yes ? "holds" : t == Truth::no ? "fails" : "undecided"; }

template <class S, class Name>
json row_json(const ResultRow<S>& row, Name name) {
  json t;
  t["label"] = row.label;
  t["statement"] = row.statement;
  t["checked"] = row.corrected ? "corrected (reports/errata.md)" : "as printed";
  t["informational"] = row.informational;
  t["evaluated"] = !row.not_evaluated.has_value();
  t["not_evaluated"] = row.not_evaluated ? json(*row.not_evaluated) : json(nullptr);
  t["hypotheses_hold"] = truth_key(row.hypotheses_hold);
  json hypotheses = json::array();
  for (const auto& h : row.hypotheses)
    hypotheses.push_back({{"name", h.name},
                          {"holds", truth_key(h.holds)},
                          {"constant", h.constant ? point(*h.constant) : json(nullptr)},
                          {"error", h.constant ? point(h.error) : json(nullptr)},
                          {"witness", h.witness.empty() ? json(nullptr) : json(h.witness)}});
  t["hypotheses"] = hypotheses;
  t["verdict"] = verdict_key(row.verdict);
  t["holds"] = row.verdict == Verdict::holds;
  // checks[0] is the result's main inequality; a result with a second
  // inequality (corollary:vb's first one, ...) has it as its own entry.
  json checks = json::array();
  for (const auto& c : row.checks)
    checks.push_back({{"claim", c.claim},
                      {"lower_bound", c.lower_bound},
                      {"bound", point(c.bound)},
                      {"bound_error", point(c.bound_error)},
                      {"actual", interval(c.actual)},
                      {"actual_error", point(c.actual_error)},
                      {"margin", point(c.margin)},
                      {"verdict", verdict_key(c.verdict)},
                      {"witness_state", c.witness >= 0 ? json(name(c.witness)) : json(nullptr)}});
  t["checks"] = checks;
  t["recheck"] = row.recheck.empty() ? json(nullptr) : json(row.recheck);
  t["note"] = row.note.empty() ? json(nullptr) : json(row.note);
  return t;
}

// Every verdict of a checked row, in the order of the summary line.
constexpr Verdict summary_verdicts[] = {Verdict::holds,
                                        Verdict::violated,
                                        Verdict::undecided,
                                        Verdict::out_of_scope,
                                        Verdict::holds_for_some_choices,
                                        Verdict::not_evaluated};

template <class S>
std::map<Verdict, int> verdict_counts(const std::vector<ResultRow<S>>& rows) {
  std::map<Verdict, int> counts;
  for (Verdict v : summary_verdicts) counts[v] = 0;
  for (const auto& row : rows)
    if (!row.informational) ++counts[row.verdict];
  return counts;
}

template <class S>
json summary_json(const std::vector<ResultRow<S>>& rows) {
  json counts = json::object();
  for (const auto& [verdict, count] : verdict_counts(rows)) counts[verdict_key(verdict)] = count;
  return {{"line", summary_line(rows)}, {"counts", counts}};
}

}  // namespace

template <class S>
std::string summary_line(const std::vector<ResultRow<S>>& rows) {
  auto counts = verdict_counts(rows);
  int checked = 0;
  for (const auto& [verdict, count] : counts) checked += count;
  std::ostringstream out;
  out << checked << " results checked: " << counts[Verdict::holds] << " hold, " << counts[Verdict::violated]
      << " VIOLATED, " << counts[Verdict::undecided] << " undecided within rounding, " << counts[Verdict::out_of_scope]
      << " out of scope (hypotheses fail)";
  if (int some = counts[Verdict::holds_for_some_choices])
    out << ", " << some << " hold only for some choices at uncovered states";
  if (int missing = counts[Verdict::not_evaluated]) out << ", " << missing << " not evaluated";
  return out.str();
}

template <class S>
ReachedAnalysis<S> check_analysis(const Instance<S>& instance, const CheckSettings& settings,
                                  const Instance<Rational>* exact) {
  AnalysisOptions analysis_options;
  analysis_options.chunks = settings.chunks;
  analysis_options.limits.max_chunks = settings.max_chunks;
  analysis_options.uncovered = settings.uncovered;
  // The exact reading's closure: a probability rounded to 0 drops a
  // transition, never adds one, so that closure is closed in both readings.
  std::optional<std::vector<int>> kept;
  if (!settings.all_states) kept = exact ? data_closure(*exact) : data_closure(instance);
  auto reached = analyse_reached(instance, kept, analysis_options);
  if (exact && settings.exact_recheck) {
    if (reached.every_state())
      recheck_exactly(reached.analysis, *exact, analysis_options);
    else
      recheck_exactly(reached.analysis, induced_instance(*exact, *kept), analysis_options);
  }
  return reached;
}

template <class S>
json report_json(const Instance<S>& instance, const ReachedAnalysis<S>& reached, const CheckSettings& settings) {
  // Everything but per_state speaks of the analysed instance's states, by name.
  const auto& a = reached.analysis;
  const auto& mdp = a.instance->mdp;
  auto name = [&](int s) { return mdp.state_names[static_cast<std::size_t>(s)]; };
  auto chunk_json = [&](const std::vector<int>& c) {
    json out = json::array();
    for (int x : c) out.push_back(mdp.action_names[static_cast<std::size_t>(x)]);
    return out;
  };
  auto list = [&](const std::vector<int>& states) {
    json l = json::array();
    for (int s : states) l.push_back(name(s));
    return l;
  };
  std::size_t transitions = 0;
  for (const auto& row : instance.mdp.transitions) transitions += row.size();
  const bool olc = a.has("olc"), chunks = settings.chunks;
  json out;
  out["format"] = "olc-report/2";
  out["tool"] = "olc_check";
  out["version"] = {{"olc", OLC_VERSION}, {"commit", git_commit()}};
  out["scalar"] = settings.scalar;
  out["digits"] = settings.scalar == "mpfr" ? json(settings.digits) : json(nullptr);
  out["chunks"] = chunks;
  out["all_states"] = settings.all_states;
  // Only with --uncovered action: the default report keeps its keys.
  if (settings.uncovered != Completion::chunk) out["uncovered_completion"] = completion_name(settings.uncovered);
  out["gamma"] = point(mdp.gamma);
  out["h"] = instance.h;
  out["n"] = instance.n;
  out["num_states"] = instance.mdp.num_states();
  out["num_actions"] = instance.mdp.num_actions();
  out["num_transitions"] = transitions;
  out["support"] = list(a.support);
  out["reward_scale"] = {
      {"rescaled", a.scale.rescaled}, {"offset", point(a.scale.offset)}, {"range", point(a.scale.range)}};
  out["supported_chunks"] = chunks ? json(a.supported_chunks) : json(nullptr);
  json not_evaluated = json::object();
  for (const auto& [quantity, reason] : a.not_evaluated) not_evaluated[quantity] = reason;
  out["not_evaluated"] = not_evaluated;
  out["weak_eps"] = optional_point(olc, a.olc.weak_eps);
  out["weak_witness"] =
      olc ? json{{"state", name(a.olc.weak_state)}, {"h_prime", a.olc.per_state.at(a.olc.weak_state).weak_step}}
          : json(nullptr);
  out["strong_eps"] = optional_point(olc && chunks, a.olc.strong_eps);
  if (olc && chunks) {
    const auto& w = a.olc.per_state.at(a.olc.strong_state);
    out["strong_witness"] = {{"state", name(a.olc.strong_state)},
                             {"h_prime", w.strong_step},
                             {"chunk", w.strong_chunk.empty() ? json(nullptr) : chunk_json(w.strong_chunk)}};
  } else {
    out["strong_witness"] = nullptr;
  }
  const bool star = a.has("olc_star");
  out["data_star"] = {
      {"source", a.data_star.source},
      {"optimal", truth_key(a.data_star_optimal.optimal)},
      {"optimality_witness", a.data_star_optimal.witness.empty() ? json(nullptr) : json(a.data_star_optimal.witness)},
      {"weak_eps", optional_point(star, a.olc_star.weak_eps)},
      {"strong_eps", optional_point(star && chunks, a.olc_star.strong_eps)}};
  out["data_obeys_dynamics"] = {{"empirical", a.dynamics.empirical}, {"tv", point(a.dynamics.tv)}};
  // The data's other properties (where they apply).
  out["eps_deterministic"] = point(a.determinism.eps);
  out["shortcut_theta"] = point(a.shortcuts.theta);
  // def:suboptdata-complete defines both for every n >= 1.
  out["delta_n"] = point(a.suboptimality.delta);
  out["delta_tilde_n"] = point(a.suboptimality.delta_tilde);
  out["theta_L"] = optional_point(chunks, a.local_variability.theta);
  out["theta_G"] = optional_point(chunks && a.has("theta_G"), a.global_variability.theta);
  out["alpha_mix"] =
      optional_point(chunks && a.has("open_loop_mix") && a.open_loop_mix.decomposable &&
                         !a.open_loop_mix.star.components.empty() && !a.open_loop_mix.open_loop.components.empty(),
                     a.open_loop_mix.alpha);
  // Floating modes: the certified error of each per-state quantity
  // (docs/verdicts.md), a sup-norm bound, so the same at every state; the
  // exact quantity lies within it of the printed value (of each end of an
  // interval). Rounded up to a double.
  json errors = nullptr;
  if constexpr (!is_exact<S>()) {
    auto up = [](const S& x) { return json(round_up<double>(exact_rational(x))); };
    auto value = [&](bool present, const S& solver, const char* name) {
      return present ? up(a.errors.value(solver, value_source(name))) : json(nullptr);
    };
    errors = {{"weak_eps", olc ? up(a.errors.probability) : json(nullptr)},
              {"strong_eps", olc && chunks ? up(a.errors.probability) : json(nullptr)},
              {"V_star", value(true, a.optimal.error_bound, "V*")},
              {"Vhat_ac", value(a.has("Vhat_ac"), a.vhat_ac_error, "Vhat_ac")},
              {"V_ac", value(a.has("V_ac"), a.v_ac.error_bound, "V_ac")},
              {"Vhat_plus_ac", value(chunks && a.has("Vhat+_ac"), a.fixed_point.error_bound, "Vhat+_ac")},
              {"V_plus_ac_by_tie", value(chunks && a.has("V+_ac"), a.v_plus_ac_by_tie_error, "V+_ac")},
              {"V_plus_ac", value(chunks && a.has("V+_ac"), a.v_plus_ac.error_bound, "V+_ac")},
              {"V_bullet", value(chunks && a.has("V-bullet"), a.v_bullet.error_bound, "V-bullet")},
              {"V_star_ac", value(chunks && a.has("V*_ac"), a.v_star_ac.error_bound, "V*_ac")},
              {"Vhat_plus_n", value(a.has("Vhat+_n"), a.nstep.error_bound, "Vhat+_n")},
              {"V_plus_n", value(a.has("V+_n"), a.v_plus_n.error_bound, "V+_n")}};
  }
  auto state_entry = [&](int s) {
    json entry;
    const auto olc_at = a.olc.per_state.find(s);
    const bool in_support = olc_at != a.olc.per_state.end();
    entry["weak_eps"] = in_support ? point(olc_at->second.weak_eps) : json(nullptr);
    entry["weak_h_prime"] = in_support ? json(olc_at->second.weak_step) : json(nullptr);
    entry["strong_eps"] = in_support && chunks ? point(olc_at->second.strong_eps) : json(nullptr);
    entry["strong_h_prime"] = in_support && chunks ? json(olc_at->second.strong_step) : json(nullptr);
    entry["strong_chunk"] = in_support && chunks && !olc_at->second.strong_chunk.empty()
                                ? chunk_json(olc_at->second.strong_chunk)
                                : json(nullptr);
    entry["V_star"] = point(a.optimal.V[static_cast<std::size_t>(s)]);
    const auto vhat_ac = a.vhat_ac.find(s);
    entry["Vhat_ac"] = vhat_ac != a.vhat_ac.end() ? point(vhat_ac->second) : json(nullptr);
    entry["V_ac"] = interval(a.v_ac, s);
    const auto fixed_point = a.fixed_point.V.find(s);
    const bool has_fixed_point = chunks && fixed_point != a.fixed_point.V.end();
    entry["Vhat_plus_ac"] = has_fixed_point ? point(fixed_point->second) : json(nullptr);
    entry["pi_plus_ac"] = nullptr;
    entry["V_plus_ac_by_tie"] = nullptr;
    if (has_fixed_point) {
      json ties = json::array();
      for (const auto& c : a.fixed_point.best.at(s)) ties.push_back(chunk_json(c));
      entry["pi_plus_ac"] = ties;
      json by_tie = json::array();
      if (auto by = a.v_plus_ac_by_tie.find(s); by != a.v_plus_ac_by_tie.end())
        for (const auto& [chunk, range] : by->second)
          by_tie.push_back({{"chunk", chunk_json(chunk)}, {"V_plus_ac", interval(range)}});
      entry["V_plus_ac_by_tie"] = by_tie;
    }
    entry["V_plus_ac"] = chunks ? interval(a.v_plus_ac, s) : json(nullptr);
    entry["V_bullet"] = chunks ? interval(a.v_bullet, s) : json(nullptr);
    entry["V_star_ac"] = optional_point(chunks && !a.v_star_ac.V.empty(),
                                        a.v_star_ac.V.empty() ? S(0) : a.v_star_ac.V[static_cast<std::size_t>(s)]);
    const auto nstep = a.nstep.V.find(s);
    entry["Vhat_plus_n"] = nstep != a.nstep.V.end() ? point(nstep->second) : json(nullptr);
    entry["V_plus_n"] = interval(a.v_plus_n, s);
    entry["reached"] = true;
    if (!errors.is_null()) entry["errors"] = errors;
    return entry;
  };
  // A state the data never reaches keeps every key, each null.
  json not_reached = nullptr;
  json per_state = json::object();
  // State names are distinct (the reader checks), so entries are appended
  // without ordered_json's linear search for the key, which made the report
  // quadratic in the number of states.
  auto& entries = per_state.get_ref<json::object_t&>();
  entries.reserve(static_cast<std::size_t>(instance.mdp.num_states()));
  for (int s = 0; s < instance.mdp.num_states(); ++s) {
    const auto& state_name = instance.mdp.state_names[static_cast<std::size_t>(s)];
    const int analysed = reached.analysed(s);
    if (analysed >= 0) {
      entries.emplace_back(state_name, state_entry(analysed));
      continue;
    }
    if (not_reached.is_null()) {
      not_reached = state_entry(0);
      for (auto& item : not_reached.items()) item.value() = nullptr;
      not_reached["reached"] = false;
    }
    entries.emplace_back(state_name, not_reached);
  }
  out["per_state"] = std::move(per_state);
  out["uncovered_states"] = {{"V_ac", list(a.v_ac.uncovered)},
                             {"V_plus_n", list(a.v_plus_n.uncovered)},
                             {"V_plus_ac", chunks ? list(a.v_plus_ac.uncovered) : json(nullptr)},
                             {"V_bullet", chunks ? list(a.v_bullet.uncovered) : json(nullptr)}};
  out["summary"] = summary_json(a.theorems);
  json theorems = json::object();
  for (const auto& row : a.theorems) theorems[row.label] = row_json(row, name);
  out["theorems"] = theorems;
  return out;
}

OLC_FOR_EACH_SCALAR(OLC_CHECK_REPORT_INSTANTIATIONS, )

}  // namespace olc
