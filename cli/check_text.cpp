#include "cli/check_text.hpp"

#include <cstdint>
#include <iomanip>
#include <sstream>

#include "cli/check_report.hpp"
#include "mdp/text.hpp"

namespace olc {

namespace {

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

}  // namespace

// The state indices --states names (all states when it is empty; else the
// data's start states on a large instance), in the whole instance; without
// --states, only states the analysis reached.
template <class S>
std::vector<int> shown_states(const Mdp<S>& mdp, const TextOptions& options, const ReachedAnalysis<S>* reached) {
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
std::string report_text(const Instance<S>& instance, const ReachedAnalysis<S>& reached, const TextOptions& options,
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
  if (options.chunks) {
    text << "  supported (s_t, chunk) pairs: " << a.supported_chunks << "\n";
    text << "  chunk index: " << a.index_nodes << " prefix nodes, " << a.index_entries << " distribution entries\n";
  }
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

OLC_FOR_EACH_SCALAR(OLC_CHECK_TEXT_INSTANTIATIONS, )

}  // namespace olc
