// olc_check: the full analysis of one MDP and its data: open-loop
// consistency, every value of the theory, and the theorem panel.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/algorithms_report.hpp"
#include "cli/check_report.hpp"
#include "cli/progress.hpp"
#include "mdp/import_common.hpp"
#include "mdp/import_instance.hpp"
#include "mdp/json_io.hpp"
#include "mdp/out_of_memory.hpp"
#include "mdp/representable.hpp"
#include "mdp/run_control.hpp"
#include "mdp/text.hpp"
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
  std::uint64_t max_chunks = Limits{}.max_chunks;
  unsigned threads = 0;
  bool json_output = false;
  bool chunks = true;
  bool exact_recheck = true;
  bool all_states = false;
  // The readable report: significant digits of a value, p/q always, every tie, some states.
  int exact_digits = 8;
  bool full = false;
  bool all_ties = false;
  std::vector<std::string> states;
  std::string progress = "auto";   // auto (a terminal), always, never
  double timeout = 0;              // seconds; 0: none
  std::vector<std::string> files;  // the positional arguments: one instance, or --from's files
  ImportRequest import;            // --from FORMAT and the importers' options
  ReadOptions limits;              // the reader's limits (--max-input-bytes, ...)
  algorithms_cli::Options algorithms;
};

constexpr int exit_io = 1;

CheckSettings check_settings(const Options& o) {
  return {o.scalar, o.digits, o.chunks, o.max_chunks, o.exact_recheck, o.all_states};
}

// x rounded to `digits` significant decimal digits ("0.33333333", "1.25e-12");
// *exact says whether the text is x itself.
std::string decimal(const Rational& x, int digits, bool* exact) {
  // Without expression templates: an `auto` of an expression would dangle.
  using Integer = boost::multiprecision::number<boost::multiprecision::gmp_int, boost::multiprecision::et_off>;
  *exact = true;
  if (x == 0) return "0";
  const Integer p = abs(boost::multiprecision::numerator(x)), q = boost::multiprecision::denominator(x);
  auto ten_to = [](long k) -> Integer { return boost::multiprecision::pow(Integer(10), static_cast<unsigned>(k)); };
  // e = floor(log10(p / q)), from the digit counts and one comparison.
  long e = static_cast<long>(p.str().size()) - static_cast<long>(q.str().size());
  if (e >= 0 ? p < q * ten_to(e) : p * ten_to(-e) < q) --e;
  auto rounded = [&](long exponent) {
    const long k = digits - 1 - exponent;
    const Integer num = k >= 0 ? Integer(p * ten_to(k)) : p, den = k >= 0 ? q : Integer(q * ten_to(-k));
    *exact = num % den == 0;
    return Integer((2 * num + den) / (2 * den));  // to nearest, halves away from 0
  };
  Integer r = rounded(e);
  if (r == ten_to(digits)) r = rounded(++e);
  std::string d = r.str();
  while (d.size() > 1 && d.back() == '0') d.pop_back();
  std::string out = x < 0 ? "-" : "";
  if (e >= digits || e < -6) {  // scientific
    out += d.substr(0, 1);
    if (d.size() > 1) out += "." + d.substr(1);
    return out + "e" + (e < 0 ? "-" : "+") + std::to_string(e < 0 ? -e : e);
  }
  if (e < 0) return out + "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + d;
  const auto integer_digits = static_cast<std::size_t>(e + 1);
  if (d.size() <= integer_digits) return out + d + std::string(integer_digits - d.size(), '0');
  return out + d.substr(0, integer_digits) + "." + d.substr(integer_digits);
}

// Values in the readable report: --exact-digits significant digits; in exact
// mode the exact p/q beside the decimal when it is short (or with --full),
// and a decimal that is not the value itself marked "~".
struct Show {
  int digits = 8;
  bool full = false;
  static constexpr std::size_t short_fraction = 15;  // characters of a p/q shown anyway

  std::string operator()(const Rational& x) const {
    bool exact = false;
    std::string d = decimal(x, digits, &exact);
    if (exact) return d;
    const std::string fraction = to_text(x);
    if (full || fraction.size() <= short_fraction) return d + " (" + fraction + ")";
    return "~" + d;
  }
  std::string operator()(const Mpfr& x) const {
    return full ? to_text(x) : x.str(static_cast<std::streamsize>(digits), std::ios_base::fmtflags(0));
  }
  std::string operator()(double x) const {
    if (full) return to_text(x);
    std::ostringstream out;
    out << std::setprecision(digits) << x;
    return out.str();
  }
};

template <class S, class Name>
void panel_text(std::ostringstream& text, const ResultRow<S>& row, Name name, const Show& show) {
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
      if (h.error != S(0)) text << " (error <= " << show(h.error) << ")";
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
  auto range = [&](const ValueRange<S>& r) {
    return r.lo == r.hi ? show(r.lo) : "[" + show(r.lo) + ", " + show(r.hi) + "]";
  };
  for (const auto& c : row.checks) {
    text << "    " << c.claim << ": ";
    if (row.informational) {
      text << "attained " << range(c.actual);
      if (c.witness >= 0) text << " at " << name(c.witness);
      text << "   (a tightness result: nothing to violate)\n";
      continue;
    }
    text << (c.lower_bound ? "lower bound " : "bound ") << show(c.bound) << "   actual " << range(c.actual);
    if (c.witness >= 0) text << " at " << name(c.witness);
    text << "   " << verdict_text(c.verdict);
    if (c.bound_error + c.actual_error != S(0))
      text << " (margin " << show(c.margin) << ", error bound " << show(c.bound_error + c.actual_error) << ")";
    text << "\n";
  }
  if (!row.recheck.empty()) text << "    " << row.recheck << "\n";
  if (!row.note.empty()) text << "    note: " << row.note << "\n";
}

// The state indices --states names (all states when it is empty; else the
// data's start states on a large instance), in the whole instance; without
// --states, only states the analysis reached.
template <class S>
std::vector<int> shown_states(const Mdp<S>& mdp, const Options& options, const ReachedAnalysis<S>* reached) {
  std::vector<int> shown;
  if (!options.states.empty()) {
    for (const auto& wanted : options.states) {
      int found = -1;
      for (int s = 0; s < mdp.num_states(); ++s)
        if (mdp.state_names[static_cast<std::size_t>(s)] == wanted) found = s;
      if (found < 0) throw InputError("--states", "unknown state " + quoted_name(wanted));
      shown.push_back(found);
    }
    return shown;
  }
  for (int s = 0; s < mdp.num_states(); ++s) {
    const int analysed = reached->analysed(s);
    if (analysed >= 0 && (mdp.num_states() <= 40 || reached->analysis.olc.per_state.count(analysed)))
      shown.push_back(s);
  }
  return shown;
}

template <class S>
std::string report_text(const Instance<S>& instance, const ReachedAnalysis<S>& reached, const Options& options,
                        const std::vector<int>& shown) {
  // Everything speaks of the analysed instance's states but the MDP's size.
  const auto& a = reached.analysis;
  const auto& mdp = a.instance->mdp;
  const Show show{options.exact_digits, options.full};
  auto name = [&](int s) { return mdp.state_names[static_cast<std::size_t>(s)]; };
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
  auto show_interval = [&](const ExecutedValue<S>& e, int s) {
    if (e.lo.empty()) return std::string("not evaluated");
    if (e.exact_at(s)) return show(e.lo[static_cast<std::size_t>(s)]);
    return "[" + show(e.lo[static_cast<std::size_t>(s)]) + ", " + show(e.hi[static_cast<std::size_t>(s)]) + "]";
  };
  auto show_range = [&](const ValueRange<S>& r) {
    return r.lo == r.hi ? show(r.lo) : "[" + show(r.lo) + ", " + show(r.hi) + "]";
  };
  // Ties beyond these are counted, not listed (--all-ties lists them).
  const std::size_t ties_listed = options.all_ties ? SIZE_MAX : 3;
  std::size_t transitions = 0;
  for (const auto& row : instance.mdp.transitions) transitions += row.size();

  std::ostringstream text;
  text << options.file << ": " << summary_line(a.theorems) << "\n";
  text << "  scalar: " << options.scalar
       << (options.scalar == "mpfr" ? " (" + std::to_string(options.digits) + " digits)" : std::string())
       << "; values to " << options.exact_digits << " significant digits"
       << (is_exact<S>() ? std::string(options.full ? ", each with its exact p/q"
                                                    : ", with the exact p/q when short (~: rounded; --full)")
                         : std::string())
       << "\n";
  text << "  MDP: " << instance.mdp.num_states() << " states, " << mdp.num_actions() << " actions, " << transitions
       << " transitions, gamma = " << show(mdp.gamma) << "\n";
  if (const int unreached = reached.not_reached())
    text << "  " << unreached << " state(s) not reachable from the data's states under any action: not analysed "
         << "(--all-states analyses them)\n";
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
  if (!a.has("olc")) {
    text << "  not evaluated: " << a.not_evaluated.at("olc") << "\n";
  } else {
    text << "  weak   eps_h = " << show(a.olc.weak_eps) << "   attained at s_t = " << name(a.olc.weak_state)
         << ", h' = " << a.olc.per_state.at(a.olc.weak_state).weak_step << "\n";
    if (options.chunks) {
      const auto& w = a.olc.per_state.at(a.olc.strong_state);
      text << "  strong eps_h = " << show(a.olc.strong_eps) << "   attained at s_t = " << name(a.olc.strong_state)
           << ", h' = " << w.strong_step;
      if (!w.strong_chunk.empty()) text << ", chunk " << chunk_text(w.strong_chunk);
      text << "\n";
    } else {
      text << "  strong eps_h: not computed (--no-chunks)\n";
    }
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
  text << "\n  T is " << show(a.determinism.eps) << "-deterministic; free of theta_h-stochastic shortcuts (def:ss, "
       << "discounted) with theta_h = " << show(a.shortcuts.theta) << "\n";
  text << "  n-step sub-optimality (n = " << instance.n << "): delta_n = " << show(a.suboptimality.delta)
       << ", delta~_n = " << show(a.suboptimality.delta_tilde) << "\n";
  if (options.chunks) {
    text << "  optimality variability (def:opt-var): theta_L = " << show(a.local_variability.theta)
         << ", theta_G = " << (a.has("theta_G") ? show(a.global_variability.theta) : std::string("not evaluated"))
         << "\n";
    if (a.open_loop_mix.decomposable && !a.open_loop_mix.star.components.empty() &&
        !a.open_loop_mix.open_loop.components.empty())
      text << "  open-loop data mix: alpha = " << show(a.open_loop_mix.alpha) << "\n";
  }
  text << "\nValues per state";
  if (!options.states.empty())
    text << " (--states: " << shown.size() << " of " << instance.mdp.num_states() << ")";
  else if (static_cast<int>(shown.size()) < mdp.num_states())
    text << " (the " << shown.size() << " start states of the data; --states NAMES or --json for the others)";
  text << "\n";
  for (const int shown_state : shown) {
    const int s = reached.analysed(shown_state);
    if (s < 0) {
      text << "  " << instance.mdp.state_names[static_cast<std::size_t>(shown_state)]
           << ": not reachable from the data, not analysed (--all-states)\n";
      continue;
    }
    text << "  " << name(s) << ":\n    V* = " << show(a.optimal.V[static_cast<std::size_t>(s)]);
    if (auto it = a.vhat_ac.find(s); it != a.vhat_ac.end()) text << "   Vhat_ac = " << show(it->second);
    text << "   V_ac = " << show_interval(a.v_ac, s) << "\n";
    if (options.chunks) {
      if (auto it = a.fixed_point.V.find(s); it != a.fixed_point.V.end()) {
        text << "    Vhat+_ac = " << show(it->second) << "   pi+_ac = ";
        const auto& ties = a.fixed_point.best.at(s);
        if (ties.size() > ties_listed) text << ties.size() << " tied chunks, e.g. ";
        for (std::size_t i = 0; i < ties.size() && i < ties_listed; ++i)
          text << (i ? " | " : "") << chunk_text(ties[i]);
        if (ties.size() > ties_listed)
          text << " (--all-ties lists them)";
        else if (ties.size() > 1)
          text << " (tie)";
        text << "\n";
        if (auto by = a.v_plus_ac_by_tie.find(s); by != a.v_plus_ac_by_tie.end()) {
          std::size_t listed = 0;
          for (const auto& [chunk, range] : by->second)
            if (listed++ < ties_listed)
              text << "      V+_ac if " << name(s) << " plays " << chunk_text(chunk) << ": " << show_range(range)
                   << "\n";
          if (by->second.size() > ties_listed)
            text << "      (V+_ac for " << by->second.size() - ties_listed << " more tied chunks: --all-ties)\n";
        }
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
  for (const auto& row : a.theorems) panel_text(text, row, name, show);
  return text.str();
}

template <class S>
int report(const Instance<S>& instance, const Options& options, const Instance<Rational>* exact) {
  if (options.algorithms.enabled)
    return algorithms_cli::report(instance, options.algorithms, options.json_output, options.scalar,
                                  options.max_chunks);
  // Everything is computed before anything is printed: a bad input found
  // late still prints nothing but the error.
  if (!options.states.empty()) shown_states<S>(instance.mdp, options, nullptr);  // names checked first
  const auto reached = check_analysis(instance, check_settings(options), exact);
  const std::string out = options.json_output
                              ? report_json(instance, reached, check_settings(options)).dump(2) + "\n"
                              : report_text(instance, reached, options, shown_states(instance.mdp, options, &reached));
  run_control().finish();
  std::cout << out;
  return any_violated(reached.analysis.theorems) ? exit_violated : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "olc_check: exact analysis of a tabular MDP and its offline data against the theory of action-chunking "
      "Q-learning (\"Decoupled Q-Chunking\"): open-loop consistency, every value the theory speaks of, and each "
      "theorem's bound beside what the instance shows.\n"
      "Exit codes: 0 success; 1 a file could not be read or the report written; 2 bad input or a limit exceeded "
      "(--max-*, --timeout) "
      "(nothing else printed); 3 a result's computed "
      "hypotheses hold and its bound is certainly VIOLATED, beyond the certified error bound in the floating modes "
      "(a counterexample to the paper; never for a row undecided within rounding)."};
  app.set_version_flag("--version", std::string("olc_check ") + version_string());
  Options options;
  app.add_option("file", options.files,
                 "instance in the olc-mdp/1 JSON format (docs/input-format.md); - reads standard input. With "
                 "--from: the model's files (docs/importers.md)")
      ->required();
  // The importers' options, as olc_import takes them (docs/importers.md).
  auto* from = app.add_option("--from", options.import.format,
                              "read the model in another format instead: gymnasium (env.P as JSON), mdptoolbox "
                              "(JSON, or one CSV per action with --rewards) or prism (.tra and any of .sta, .lab, "
                              ".srew, .trew), converted exactly as olc_import does")
                   ->check(CLI::IsMember({"gymnasium", "mdptoolbox", "prism"}));
  std::vector<CLI::Option*> import_options{
      app.add_option("--gamma", options.import.gamma, "--from: the discount in [0, 1), read exactly (required)"),
      app.add_option("--h", options.import.h, "--from: the critic chunk length h (default 1)")
          ->check(CLI::Range(1, 1000000)),
      app.add_option("--n", options.import.n, "--from: the n-step length n (default: h)")
          ->check(CLI::Range(1, 1000000)),
      app.add_option("--behaviour", options.import.behaviour,
                     "--from: the behaviour policy table as JSON (default: the uniform policy)"),
      app.add_option("--episodes", options.import.episodes, "--from: recorded episodes as JSON"),
      app.add_option("--init", options.import.init, "--from: initial states, names or indices, comma-separated")
          ->delimiter(','),
      app.add_option("--rewards", options.import.rewards, "--from mdptoolbox with CSV: the reward file(s)"),
      app.add_option("--snap", options.import.snap,
                     "--from: largest change that may make a printed probability exact (default 1e-12; 0: off)")};
  for (auto* option : import_options) option->needs(from);
  import_options[3]->excludes(import_options[4]);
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
  app.add_option("--threads", options.threads,
                 "worker threads for the per-start-state stages (0: one per core; mpfr always runs on one)")
      ->check(CLI::Range(0u, 1024u))
      ->capture_default_str();
  app.add_flag(
      "--no-chunks,--no-strong", [&](std::int64_t) { options.chunks = false; },
      "skip everything that enumerates chunks (strong OLC, Qhat+_ac, V+_ac, V-bullet, V*_ac)");
  app.add_flag("--json", options.json_output,
               "print one JSON object (olc-report/2, docs/report-format.md: every value exact, every state) instead of "
               "the readable report");
  app.add_option("--exact-digits", options.exact_digits,
                 "readable report: significant decimal digits of each value (exact mode adds the exact p/q when it "
                 "is at most 15 characters, and marks a rounded decimal with ~)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_flag("--full", options.full,
               "readable report: every exact value also as p/q (MPFR and double: all their digits)");
  app.add_flag("--all-ties", options.all_ties,
               "readable report: list every tied chunk of pi+_ac (by default three, and how many there are)");
  app.add_option("--states", options.states,
                 "readable report: show the values of these states only (names, comma-separated; by default every "
                 "state, or the data's start states past 40 states)")
      ->delimiter(',');
  app.add_option("--progress", options.progress,
                 "progress of each long stage on standard error: auto (when it is a terminal), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
  app.add_flag(
      "-q,--quiet", [&](std::int64_t) { options.progress = "never"; },
      "no progress on standard error (--progress never)");
  app.add_option("--timeout", options.timeout,
                 "stop after SECONDS (exit 2, one line naming the stage that was running, nothing on standard output)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--all-states", options.all_states,
               "analyse every state, also those no state of the data reaches under any action (by default they are "
               "not analysed: their values in --json are null, with \"reached\": false)");
  app.add_flag(
      "--no-exact-recheck", [&](std::int64_t) { options.exact_recheck = false; },
      "in the floating modes, leave rows undecided within rounding as they are instead of re-deciding them in exact "
      "arithmetic (done by default on instances of at most 200 states and 20000 supported chunks)");
  algorithms_cli::register_options(app, options.algorithms);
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
    set_worker_threads(options.threads);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : exit_bad_input;
  }
  if (options.import.format.empty() && options.files.size() != 1) {
    std::cerr << "olc_check: give one instance file (several files only with --from)\n";
    return exit_bad_input;
  }
  options.file = options.files[0];
  for (std::size_t i = 1; i < options.files.size(); ++i) options.file += ", " + options.files[i];
  options.import.files = options.files;
  throw_bad_alloc_from_gmp();
  if (options.timeout > 0)
    run_control().set_deadline(RunControl::Clock::now() + std::chrono::duration_cast<RunControl::Clock::duration>(
                                                              std::chrono::duration<double>(options.timeout)));
  if (options.progress == "always" || (options.progress == "auto" && isatty(STDERR_FILENO)))
    run_control().set_sink(cli::terminal_progress("olc_check"));
  int status = 0;
  try {
    // The progress line is cleared before the report or an error is printed.
    struct ClearProgress {
      ~ClearProgress() { run_control().finish(); }
    } clear_progress;
    // "-" reads standard input (once: both readings below parse the same text).
    std::optional<std::string> text;
    if (!options.import.format.empty()) {
      run_control().begin("importing the model");
      text = write_instance_json(import_instance(options.import));  // then read as any instance
    } else if (options.file == "-") {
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
    status = with_instance_in_scalar(
        read, limits, check_settings(options),
        [&](const auto& instance, const Instance<Rational>* recheck) { return report(instance, options, recheck); });
  } catch (const TimeoutError& e) {
    std::cerr << "olc_check: " << options.file << ": " << e.what() << " (--timeout " << options.timeout << " s)\n";
    return exit_bad_input;
  } catch (const IoError& e) {
    std::cerr << "olc_check: " << e.file << ": " << e.what() << "\n";
    return exit_io;
  } catch (const InputError& e) {
    // An importer's message names its file and line (or the option) itself.
    bool named = !options.import.format.empty() && (e.path.rfind("--", 0) == 0 || e.path == options.import.format);
    for (const auto& file : options.files)
      named = named || (!options.import.format.empty() && e.path.rfind(display_name(file), 0) == 0);
    if (named)
      std::cerr << "olc_check: " << e.path << ": " << e.what() << "\n";
    else
      std::cerr << "olc_check: " << options.file << (options.import.format.empty() ? "" : " (imported)") << ": "
                << e.path << ": " << e.what() << "\n";
    return exit_bad_input;
  } catch (const ChunkLimitError& e) {
    std::cerr << "olc_check: " << options.file << ": " << e.what() << chunk_limit_advice(e, "--max-chunks") << "\n";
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
