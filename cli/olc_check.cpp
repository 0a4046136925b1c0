// olc_check: the full analysis of one MDP and its data: open-loop
// consistency, every value of the theory, and the theorem panel.
#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mdp/json_io.hpp"
#include "mdp/out_of_memory.hpp"
#include "mdp/representable.hpp"
#include "olc/version.hpp"
#include "properties/analysis.hpp"

namespace {

using namespace olc;
using json = nlohmann::ordered_json;

constexpr int exit_bad_input = 2, exit_violated = 3;

struct Options {
  std::string file;
  std::string scalar = "exact";
  int digits = 50;
  std::uint64_t max_chunks = 1000000;
  bool json_output = false;
  bool chunks = true;
  bool exact_recheck = true;
  ReadOptions limits;  // the reader's limits (--max-input-bytes, ...)
};

constexpr int exit_io = 1;

// Exact values as "p/q" strings, MPFR as digit strings, doubles as numbers.
json value(const Rational& x) { return to_text(x); }
json value(const Mpfr& x) { return to_text(x); }
json value(double x) { return x; }

template <class S>
json interval(const ExecutedValue<S>& e, int s) {
  if (e.lo.empty()) return nullptr;  // not evaluated (the report's not_evaluated says why)
  if (e.exact_at(s)) return value(e.lo[static_cast<std::size_t>(s)]);
  return json{{"lo", value(e.lo[static_cast<std::size_t>(s)])}, {"hi", value(e.hi[static_cast<std::size_t>(s)])}};
}

template <class S>
std::string show(const S& x) {
  if constexpr (is_exact<S>()) {
    std::string exact = to_text(x);
    if (exact.find('/') == std::string::npos) return exact;
    std::ostringstream approx;
    approx << std::setprecision(6) << to_double(x);
    return exact + " (" + approx.str() + ")";
  } else {
    return to_text(x);
  }
}

template <class S>
std::string show_interval(const ExecutedValue<S>& e, int s) {
  if (e.lo.empty()) return "not evaluated";
  if (e.exact_at(s)) return show(e.lo[static_cast<std::size_t>(s)]);
  return "[" + show(e.lo[static_cast<std::size_t>(s)]) + ", " + show(e.hi[static_cast<std::size_t>(s)]) + "]";
}

template <class S>
std::string show_range(const ValueRange<S>& r) {
  return r.lo == r.hi ? show(r.lo) : "[" + show(r.lo) + ", " + show(r.hi) + "]";
}

const char* truth_key(Truth t) { return t == Truth::yes ? "holds" : t == Truth::no ? "fails" : "undecided"; }

template <class S>
json range_json(const ValueRange<S>& r) {
  if (r.lo == r.hi) return value(r.lo);
  return json{{"lo", value(r.lo)}, {"hi", value(r.hi)}};
}

template <class S, class Name>
json row_json(const ResultRow<S>& row, Name name) {
  json t;
  t["statement"] = row.statement;
  t["checked"] = row.corrected ? "corrected (reports/errata.md)" : "as printed";
  t["informational"] = row.informational;
  t["evaluated"] = !row.not_evaluated.has_value();
  if (row.not_evaluated) t["not_evaluated"] = *row.not_evaluated;
  t["hypotheses_hold"] = truth_key(row.hypotheses_hold);
  json hypotheses = json::array();
  for (const auto& h : row.hypotheses) {
    json entry{{"name", h.name}, {"holds", truth_key(h.holds)}};
    if (h.constant) entry["constant"] = value(*h.constant), entry["error"] = value(h.error);
    if (!h.witness.empty()) entry["witness"] = h.witness;
    hypotheses.push_back(entry);
  }
  t["hypotheses"] = hypotheses;
  t["verdict"] = verdict_key(row.verdict);
  t["holds"] = row.verdict == Verdict::holds;
  json checks = json::array();
  for (const auto& c : row.checks) {
    json entry{{"claim", c.claim},
               {"lower_bound", c.lower_bound},
               {"bound", value(c.bound)},
               {"bound_error", value(c.bound_error)},
               {"actual", range_json(c.actual)},
               {"actual_error", value(c.actual_error)},
               {"margin", value(c.margin)},
               {"verdict", verdict_key(c.verdict)}};
    if (c.witness >= 0) entry["witness_state"] = name(c.witness);
    checks.push_back(entry);
  }
  t["checks"] = checks;
  if (!row.checks.empty()) {  // the main inequality, flat, for quick reading
    const auto& c = row.main();
    t["bound"] = value(c.bound);
    t["actual"] = range_json(c.actual);
    if (c.witness >= 0) t["witness_state"] = name(c.witness);
  }
  if (!row.recheck.empty()) t["recheck"] = row.recheck;
  if (!row.note.empty()) t["note"] = row.note;
  return t;
}

template <class S>
std::string summary_line(const std::vector<ResultRow<S>>& rows) {
  int checked = 0, holds = 0, some = 0, violated = 0, undecided = 0, out_of_scope = 0, not_evaluated = 0;
  for (const auto& row : rows) {
    if (row.informational) continue;
    ++checked;
    switch (row.verdict) {
      case Verdict::holds:
        ++holds;
        break;
      case Verdict::holds_for_some_choices:
        ++some;
        break;
      case Verdict::violated:
        ++violated;
        break;
      case Verdict::undecided:
        ++undecided;
        break;
      case Verdict::out_of_scope:
        ++out_of_scope;
        break;
      default:
        ++not_evaluated;
    }
  }
  std::ostringstream out;
  out << checked << " results checked: " << holds << " hold, " << violated << " VIOLATED, " << undecided
      << " undecided within rounding, " << out_of_scope << " out of scope (hypotheses fail)";
  if (some) out << ", " << some << " hold only for some choices at uncovered states";
  if (not_evaluated) out << ", " << not_evaluated << " not evaluated";
  return out.str();
}

template <class S>
json summary_json(const std::vector<ResultRow<S>>& rows) {
  json counts = json::object();
  for (const auto& row : rows)
    if (!row.informational) {
      const char* key = verdict_key(row.verdict);
      counts[key] = counts.value(key, 0) + 1;
    }
  return {{"line", summary_line(rows)}, {"counts", counts}};
}

template <class S, class Name>
void panel_text(std::ostringstream& text, const ResultRow<S>& row, Name name) {
  text << "  " << row.label << ": " << row.statement << "\n";
  const char* hypotheses = row.hypotheses_hold == Truth::yes  ? "hold"
                           : row.hypotheses_hold == Truth::no ? "do NOT hold"
                                                              : "are undecided within rounding";
  text << "    checked " << (row.corrected ? "as corrected in reports/errata.md" : "as printed") << "; hypotheses "
       << hypotheses << ":\n";
  for (const auto& h : row.hypotheses) {
    text << "      - " << h.name << ": ";
    if (h.constant) {
      text << show(*h.constant);
      if (h.error != S(0)) text << " (error <= " << to_text(h.error) << ")";
      if (h.holds != Truth::yes) text << ", " << truth_text(h.holds);
    } else {
      text << truth_text(h.holds);
    }
    if (!h.witness.empty()) text << " (" << h.witness << ")";
    text << "\n";
  }
  if (row.not_evaluated) {
    text << "    not evaluated: " << *row.not_evaluated << "\n";
    return;
  }
  for (const auto& c : row.checks) {
    text << "    " << c.claim << ": ";
    if (row.informational) {
      text << "attained " << show_range(c.actual);
      if (c.witness >= 0) text << " at " << name(c.witness);
      text << "   (a tightness result: nothing to violate)\n";
      continue;
    }
    text << (c.lower_bound ? "lower bound " : "bound ") << show(c.bound) << "   actual " << show_range(c.actual);
    if (c.witness >= 0) text << " at " << name(c.witness);
    text << "   " << verdict_text(c.verdict);
    if (c.bound_error + c.actual_error != S(0))
      text << " (margin " << to_text(c.margin) << ", error bound " << to_text(c.bound_error + c.actual_error) << ")";
    text << "\n";
  }
  if (!row.recheck.empty()) text << "    " << row.recheck << "\n";
  if (!row.note.empty()) text << "    note: " << row.note << "\n";
}

template <class S>
int report(const Instance<S>& instance, const Options& options, const Instance<Rational>* exact) {
  AnalysisOptions analysis_options;
  analysis_options.chunks = options.chunks;
  analysis_options.max_chunks = options.max_chunks;
  // Everything is computed before anything is printed: a bad input found
  // late still prints nothing but the error.
  auto a = analyse_instance(instance, analysis_options);
  if (exact && options.exact_recheck) recheck_exactly(a, *exact, analysis_options);
  const auto& mdp = instance.mdp;
  auto name = [&](int s) { return mdp.state_names[static_cast<std::size_t>(s)]; };
  auto chunk_json = [&](const std::vector<int>& c) {
    json out = json::array();
    for (int x : c) out.push_back(mdp.action_names[static_cast<std::size_t>(x)]);
    return out;
  };
  auto chunk_text = [&](const std::vector<int>& c) {
    std::string out = "(";
    for (std::size_t i = 0; i < c.size(); ++i)
      out += (i ? ", " : "") + mdp.action_names[static_cast<std::size_t>(c[i])];
    return out + ")";
  };
  auto names = [&](const std::vector<int>& states) {
    std::string out;
    for (int s : states) out += (out.empty() ? "" : ", ") + name(s);
    return out;
  };
  const bool violated = any_violated(a.theorems);
  std::size_t transitions = 0;
  for (const auto& row : mdp.transitions) transitions += row.size();

  if (options.json_output) {
    json out;
    out["format"] = "olc-report/1";
    out["version"] = {{"olc", OLC_VERSION}, {"commit", OLC_GIT_COMMIT}};
    out["scalar"] = options.scalar;
    out["gamma"] = value(mdp.gamma);
    out["h"] = instance.h;
    out["n"] = instance.n;
    out["num_states"] = mdp.num_states();
    out["num_actions"] = mdp.num_actions();
    out["num_transitions"] = transitions;
    json sup = json::array();
    for (int s : a.support) sup.push_back(name(s));
    out["support"] = sup;
    out["reward_scale"] = {
        {"rescaled", a.scale.rescaled}, {"offset", value(a.scale.offset)}, {"range", value(a.scale.range)}};
    if (options.chunks) out["supported_chunks"] = a.supported_chunks;
    json not_evaluated = json::object();
    for (const auto& [quantity, reason] : a.not_evaluated) not_evaluated[quantity] = reason;
    out["not_evaluated"] = not_evaluated;
    if (!a.has("olc")) {
      out["weak_eps"] = nullptr;
      out["strong_eps"] = nullptr;
    } else {
      out["weak_eps"] = value(a.olc.weak_eps);
      out["weak_witness"] = {{"state", name(a.olc.weak_state)},
                             {"h_prime", a.olc.per_state.at(a.olc.weak_state).weak_step}};
    }
    if (a.has("olc") && options.chunks) {
      const auto& w = a.olc.per_state.at(a.olc.strong_state);
      out["strong_eps"] = value(a.olc.strong_eps);
      out["strong_witness"] = {{"state", name(a.olc.strong_state)}, {"h_prime", w.strong_step}};
      if (!w.strong_chunk.empty()) out["strong_witness"]["chunk"] = chunk_json(w.strong_chunk);
    } else if (a.has("olc")) {
      out["strong_eps"] = nullptr;
    }
    out["data_star"] = {{"source", a.data_star.source},
                        {"optimal", truth_key(a.data_star_optimal.optimal)},
                        {"weak_eps", a.has("olc_star") ? value(a.olc_star.weak_eps) : json(nullptr)}};
    if (options.chunks)
      out["data_star"]["strong_eps"] = a.has("olc_star") ? value(a.olc_star.strong_eps) : json(nullptr);
    if (!a.data_star_optimal.witness.empty()) out["data_star"]["optimality_witness"] = a.data_star_optimal.witness;
    out["data_obeys_dynamics"] = {{"empirical", a.dynamics.empirical}, {"tv", value(a.dynamics.tv)}};
    // The data's other properties (where they apply).
    out["eps_deterministic"] = value(a.determinism.eps);
    out["shortcut_theta"] = value(a.shortcuts.theta);
    // def:suboptdata-complete defines both for every n >= 1.
    out["delta_n"] = value(a.suboptimality.delta);
    out["delta_tilde_n"] = value(a.suboptimality.delta_tilde);
    if (options.chunks) {
      out["theta_L"] = value(a.local_variability.theta);
      out["theta_G"] = value(a.global_variability.theta);
      if (a.open_loop_mix.decomposable && !a.open_loop_mix.star.components.empty() &&
          !a.open_loop_mix.open_loop.components.empty())
        out["alpha_mix"] = value(a.open_loop_mix.alpha);
    }
    json per_state = json::object();
    for (int s = 0; s < mdp.num_states(); ++s) {
      json entry;
      if (auto it = a.olc.per_state.find(s); it != a.olc.per_state.end()) {
        entry["weak_eps"] = value(it->second.weak_eps);
        entry["weak_h_prime"] = it->second.weak_step;
        if (options.chunks) {
          entry["strong_eps"] = value(it->second.strong_eps);
          entry["strong_h_prime"] = it->second.strong_step;
          if (!it->second.strong_chunk.empty()) entry["strong_chunk"] = chunk_json(it->second.strong_chunk);
        }
      }
      entry["V_star"] = value(a.optimal.V[static_cast<std::size_t>(s)]);
      if (auto it = a.vhat_ac.find(s); it != a.vhat_ac.end()) entry["Vhat_ac"] = value(it->second);
      entry["V_ac"] = interval(a.v_ac, s);
      if (options.chunks) {
        if (auto it = a.fixed_point.V.find(s); it != a.fixed_point.V.end()) {
          entry["Vhat_plus_ac"] = value(it->second);
          json ties = json::array();
          for (const auto& c : a.fixed_point.best.at(s)) ties.push_back(chunk_json(c));
          entry["pi_plus_ac"] = ties;
          if (auto by = a.v_plus_ac_by_tie.find(s); by != a.v_plus_ac_by_tie.end()) {
            json list = json::array();
            for (const auto& [chunk, range] : by->second)
              list.push_back(
                  {{"chunk", chunk_json(chunk)},
                   {"V_plus_ac",
                    range.lo == range.hi ? value(range.lo) : json{{"lo", value(range.lo)}, {"hi", value(range.hi)}}}});
            entry["V_plus_ac_by_tie"] = list;
          }
        }
        entry["V_plus_ac"] = interval(a.v_plus_ac, s);
        entry["V_bullet"] = interval(a.v_bullet, s);
        entry["V_star_ac"] = a.v_star_ac.V.empty() ? json(nullptr) : value(a.v_star_ac.V[static_cast<std::size_t>(s)]);
      }
      if (auto it = a.nstep.V.find(s); it != a.nstep.V.end()) entry["Vhat_plus_n"] = value(it->second);
      entry["V_plus_n"] = interval(a.v_plus_n, s);
      per_state[name(s)] = entry;
    }
    out["per_state"] = per_state;
    json uncovered = json::object();
    auto list = [&](const std::vector<int>& states) {
      json l = json::array();
      for (int s : states) l.push_back(name(s));
      return l;
    };
    uncovered["V_ac"] = list(a.v_ac.uncovered);
    uncovered["V_plus_n"] = list(a.v_plus_n.uncovered);
    if (options.chunks)
      uncovered["V_plus_ac"] = list(a.v_plus_ac.uncovered), uncovered["V_bullet"] = list(a.v_bullet.uncovered);
    out["uncovered_states"] = uncovered;
    json theorems = json::object();
    for (const auto& row : a.theorems) theorems[row.label] = row_json(row, name);
    out["summary"] = summary_json(a.theorems);
    out["theorems"] = theorems;
    std::cout << out.dump(2) << "\n";
    return violated ? exit_violated : 0;
  }

  std::ostringstream text;
  text << "olc_check " << options.file << "\n";
  text << "  verdict: " << summary_line(a.theorems) << "\n";
  text << "  scalar: " << options.scalar
       << (options.scalar == "mpfr" ? " (" + std::to_string(options.digits) + " digits)" : std::string()) << "\n";
  text << "  MDP: " << mdp.num_states() << " states, " << mdp.num_actions() << " actions, " << transitions
       << " transitions, gamma = " << show(mdp.gamma) << "\n";
  text << "  chunk length h = " << instance.h << ", n-step length n = " << instance.n << "\n";
  text << "  data: " << instance.data.components.size() << " component(s); supp(P_D(s_t)) = {" << names(a.support)
       << "}\n";
  if (options.chunks) text << "  supported (s_t, chunk) pairs: " << a.supported_chunks << "\n";
  if (a.scale.rescaled)
    text << "  rewards lie outside [0, 1]: each bound is applied to r' = (r - " << show(a.scale.offset) << ") / "
         << show(a.scale.range) << " and scaled back by " << show(a.scale.range) << "\n";
  if (!a.not_evaluated.empty()) {
    text << "  not evaluated (undefined on this instance; the rest is computed):\n";
    for (const auto& [quantity, reason] : a.not_evaluated) text << "    " << quantity << ": " << reason << "\n";
  }
  text << "\nOpen-loop consistency (def:olc)\n";
  if (!a.has("olc"))
    text << "  not evaluated: " << a.not_evaluated.at("olc") << "\n";
  else
    text << "  weak   eps_h = " << show(a.olc.weak_eps) << "   attained at s_t = " << name(a.olc.weak_state)
         << ", h' = " << a.olc.per_state.at(a.olc.weak_state).weak_step << "\n";
  if (!a.has("olc")) {
  } else if (options.chunks) {
    const auto& w = a.olc.per_state.at(a.olc.strong_state);
    text << "  strong eps_h = " << show(a.olc.strong_eps) << "   attained at s_t = " << name(a.olc.strong_state)
         << ", h' = " << w.strong_step;
    if (!w.strong_chunk.empty()) text << ", chunk " << chunk_text(w.strong_chunk);
    text << "\n";
  } else {
    text << "  strong eps_h: not computed (--no-chunks)\n";
  }
  if (a.dynamics.empirical)
    text << "  assumption:data (next states follow T given the history): the recorded data is " << show(a.dynamics.tv)
         << " in total variation from T at worst\n";
  text << "  D* (" << a.data_star.source << "): "
       << (a.data_star_optimal.optimal == Truth::yes
               ? std::string("collected by an optimal policy")
               : std::string(a.data_star_optimal.optimal == Truth::no ? "NOT collected by an optimal policy: "
                                                                      : "optimal within rounding only: ") +
                     a.data_star_optimal.witness)
       << "; weak eps_h = " << (a.has("olc_star") ? show(a.olc_star.weak_eps) : std::string("not evaluated"));
  if (options.chunks && a.has("olc_star")) text << ", strong eps_h = " << show(a.olc_star.strong_eps);
  // Every state when there are few; else the support (--json has them all).
  std::vector<int> shown;
  for (int s = 0; s < mdp.num_states(); ++s)
    if (mdp.num_states() <= 40 || a.olc.per_state.count(s)) shown.push_back(s);
  text << "\n  T is " << show(a.determinism.eps) << "-deterministic; free of theta_h-stochastic shortcuts (def:ss, "
       << "discounted) with theta_h = " << show(a.shortcuts.theta) << "\n";
  text << "  n-step sub-optimality (n = " << instance.n << "): delta_n = " << show(a.suboptimality.delta)
       << ", delta~_n = " << show(a.suboptimality.delta_tilde) << "\n";
  if (options.chunks) {
    text << "  optimality variability (def:opt-var): theta_L = " << show(a.local_variability.theta)
         << ", theta_G = " << show(a.global_variability.theta) << "\n";
    if (a.open_loop_mix.decomposable && !a.open_loop_mix.star.components.empty() &&
        !a.open_loop_mix.open_loop.components.empty())
      text << "  open-loop data mix: alpha = " << show(a.open_loop_mix.alpha) << "\n";
  }
  text << "\nValues per state";
  if (static_cast<int>(shown.size()) < mdp.num_states())
    text << " (the " << shown.size() << " start states of the data; --json lists all " << mdp.num_states() << ")";
  text << "\n";
  for (int s : shown) {
    text << "  " << name(s) << ":\n    V* = " << show(a.optimal.V[static_cast<std::size_t>(s)]);
    if (auto it = a.vhat_ac.find(s); it != a.vhat_ac.end()) text << "   Vhat_ac = " << show(it->second);
    text << "   V_ac = " << show_interval(a.v_ac, s) << "\n";
    if (options.chunks) {
      if (auto it = a.fixed_point.V.find(s); it != a.fixed_point.V.end()) {
        text << "    Vhat+_ac = " << show(it->second) << "   pi+_ac = ";
        const auto& ties = a.fixed_point.best.at(s);
        for (std::size_t i = 0; i < ties.size(); ++i) text << (i ? " | " : "") << chunk_text(ties[i]);
        if (ties.size() > 1) text << " (tie)";
        text << "\n";
        if (auto by = a.v_plus_ac_by_tie.find(s); by != a.v_plus_ac_by_tie.end())
          for (const auto& [chunk, range] : by->second)
            text << "      V+_ac if " << name(s) << " plays " << chunk_text(chunk) << ": " << show_range(range) << "\n";
      }
      text << "    V+_ac = " << show_interval(a.v_plus_ac, s) << "   V-bullet = " << show_interval(a.v_bullet, s)
           << "   V*_ac = "
           << (a.v_star_ac.V.empty() ? std::string("not evaluated") : show(a.v_star_ac.V[static_cast<std::size_t>(s)]))
           << "\n";
    }
    text << "    ";
    if (auto it = a.nstep.V.find(s); it != a.nstep.V.end()) text << "Vhat+_n = " << show(it->second) << "   ";
    text << "V+_n = " << show_interval(a.v_plus_n, s) << "\n";
  }
  auto uncovered_line = [&](const char* what, const ExecutedValue<S>& e) {
    if (!e.uncovered.empty())
      text << "  " << what << " reaches states the data never covers: " << names(e.uncovered)
           << " (the action there is free: values above are intervals over those choices)\n";
  };
  uncovered_line("V_ac", a.v_ac);
  if (options.chunks) uncovered_line("V+_ac", a.v_plus_ac), uncovered_line("V-bullet", a.v_bullet);
  uncovered_line("V+_n", a.v_plus_n);
  text << "\nTheorem panel (bound beside what this instance shows; in reward units)\n";
  text << "  " << summary_line(a.theorems) << "\n";
  for (const auto& row : a.theorems) panel_text(text, row, name);
  std::cout << text.str();
  return violated ? exit_violated : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "olc_check: exact analysis of a tabular MDP and its offline data against the theory of action-chunking "
      "Q-learning (\"Decoupled Q-Chunking\"): open-loop consistency, every value the theory speaks of, and each "
      "theorem's bound beside what the instance shows.\n"
      "Exit codes: 0 success; 1 a file could not be read or the report written; 2 bad input or a limit exceeded "
      "(nothing else printed); 3 a result's computed "
      "hypotheses hold and its bound is certainly VIOLATED, beyond the certified error bound in the floating modes "
      "(a counterexample to the paper; never for a row undecided within rounding)."};
  app.set_version_flag("--version", "olc_check " OLC_VERSION_STRING);
  Options options;
  app.add_option("file", options.file,
                 "instance in the olc-mdp/1 JSON format (docs/input-format.md); - reads standard input")
      ->required();
  app.add_option("--scalar", options.scalar,
                 "arithmetic: exact (rationals on GMP; decimals in the input are read exactly), mpfr (MPFR floats "
                 "of --digits decimal digits) or double (values to a certified error bound, inputs' sums checked "
                 "to 1e-9)")
      ->check(CLI::IsMember({"exact", "mpfr", "double"}))
      ->capture_default_str();
  app.add_option("--digits", options.digits, "decimal digits of precision for --scalar mpfr (at least 50)")
      ->check(CLI::Range(50, 100000))
      ->capture_default_str();
  app.add_option("--max-chunks", options.max_chunks,
                 "most supported (s_t, chunk) pairs to enumerate (strong OLC, Qhat+_ac, V+_ac, V-bullet, V*_ac); "
                 "past it olc_check stops and says how many it would need")
      ->check(CLI::Range(std::uint64_t{1}, max_chunks_flag))
      ->capture_default_str();
  app.add_flag(
      "--no-chunks,--no-strong", [&](std::int64_t) { options.chunks = false; },
      "skip everything that enumerates chunks (strong OLC, Qhat+_ac, V+_ac, V-bullet, V*_ac)");
  app.add_flag("--json", options.json_output, "print one JSON object (olc-report/1) instead of the readable report");
  app.add_flag(
      "--no-exact-recheck", [&](std::int64_t) { options.exact_recheck = false; },
      "in the floating modes, leave rows undecided within rounding as they are instead of re-deciding them in exact "
      "arithmetic (done by default on instances of at most 200 states and 20000 supported chunks)");
  // The reader's limits, each with its default (docs/input-format.md, "Limits").
  auto& limits = options.limits;
  auto limit = [&](const char* name, std::uint64_t& field, const char* what) {
    app.add_option(name, field, what)
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62))
        ->capture_default_str();
  };
  limit("--max-input-bytes", limits.max_input_bytes, "largest input accepted, in bytes");
  app.add_option("--max-depth", limits.max_depth, "deepest nesting of JSON arrays and objects accepted")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  limit("--max-number-digits", limits.max_number_digits, "most digits in one integer of a number in the input");
  limit("--max-exponent", limits.max_exponent, "largest decimal exponent magnitude of a number in the input");
  limit("--max-h", limits.max_h, "largest chunk length h accepted");
  limit("--max-n", limits.max_n, "largest n-step length n accepted");
  limit("--max-states", limits.max_states, "most states accepted");
  limit("--max-actions", limits.max_actions, "most actions accepted");
  limit("--max-state-actions", limits.max_state_actions, "largest states x actions accepted (T and r are dense in it)");
  limit("--max-transitions", limits.max_transitions, "most next-state entries in \"transitions\"");
  limit("--max-data-entries", limits.max_data_entries,
        "most policy-table and segment entries (episodes after their windows)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : exit_bad_input;
  }
  throw_bad_alloc_from_gmp();
  int status = 0;
  try {
    // "-" reads standard input (once: both readings below parse the same text).
    std::optional<std::string> text;
    if (options.file == "-") {
      std::string all;
      char buffer[1 << 16];
      while (std::cin.read(buffer, sizeof buffer) || std::cin.gcount() > 0) {
        all.append(buffer, static_cast<std::size_t>(std::cin.gcount()));
        if (all.size() > limits.max_input_bytes)
          throw InputError("$", "the input is larger than " + std::to_string(limits.max_input_bytes) +
                                    " bytes (raise --max-input-bytes)");
      }
      text = std::move(all);
    }
    auto read = [&](const ReadOptions& read_options) {
      return text ? read_instance_string(*text, read_options) : read_instance_file(options.file, read_options);
    };
    ReadOptions read_options = limits;
    if (options.scalar != "exact") read_options.sum_tolerance = Rational(1, 1000000000);
    auto exact = read(read_options);
    if (options.scalar == "exact") {
      status = report(exact, options, nullptr);
    } else {
      // The exact re-check of undecided rows needs the input's sums to be
      // exactly 1 (the floating modes accept them within 1e-9).
      std::optional<Instance<Rational>> strict;
      try {
        strict = read(limits);
      } catch (const InputError&) {
      }
      const Instance<Rational>* recheck = strict ? &*strict : nullptr;
      if (options.scalar == "mpfr") {
        Mpfr::default_precision(static_cast<unsigned>(options.digits));
        status = report(convert_instance<Mpfr>(exact), options, recheck);
      } else {
        require_double(exact);
        status = report(convert_instance<double>(exact), options, recheck);
      }
    }
  } catch (const IoError& e) {
    std::cerr << "olc_check: " << e.file << ": " << e.what() << "\n";
    return exit_io;
  } catch (const InputError& e) {
    std::cerr << "olc_check: " << options.file << ": " << e.path << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const ChunkLimitError& e) {
    std::cerr << "olc_check: " << options.file << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << "olc_check: " << options.file << ": out of memory; try a smaller --max-chunks, --no-chunks or "
              << "--scalar double\n";
    return exit_bad_input;
  } catch (const std::exception& e) {  // a limit or a non-convergence: one line, never a crash
    std::cerr << "olc_check: " << options.file << ": " << e.what() << "\n";
    return exit_bad_input;
  }
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "olc_check: cannot write the report to standard output\n";
    return exit_io;
  }
  return status;
}
