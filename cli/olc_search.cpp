// olc_search: the instance that pushes a result's bound hardest (docs/search.md).
// A search in double over instances that meet the result's hypotheses, then
// the best instances re-evaluated exactly; the best is written as an
// olc-mdp/1 instance that olc_check reproduces.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mdp/json_io.hpp"
#include "mdp/out_of_memory.hpp"
#include "mdp/text.hpp"
#include "olc/version.hpp"
#include "reports/search.hpp"

namespace {

using namespace olc;
using namespace olc::reports;
using json = nlohmann::ordered_json;

constexpr int exit_io = 1, exit_bad_usage = 2, exit_violated = 3, exit_none_in_scope = 4, exit_interrupted = 130;

std::atomic<bool> interrupted{false};

extern "C" void on_sigint(int) {
  if (interrupted.exchange(true)) _exit(exit_interrupted);  // a second Ctrl-C: stop at once
}

std::string decimal(const Rational& x) {
  std::ostringstream out;
  out << std::setprecision(10) << to_double(x);
  return out.str();
}

std::string representation_key(DataRepresentation r) {
  switch (r) {
    case DataRepresentation::stationary:
      return "stationary";
    case DataRepresentation::time_indexed:
      return "time-indexed";
    case DataRepresentation::open_loop:
      return "open-loop";
    default:
      return "mixed";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "olc_search: searches for the instance that pushes a result's bound hardest: maximises actual/bound (or "
      "actual - bound; for a lower bound bound/actual or bound - actual) over instances whose hypotheses, computed "
      "by the result's module, hold. The search runs in double over instances whose probabilities, weights and "
      "rewards are multiples of 1/resolution; the best candidates are then re-evaluated exactly and the best exact "
      "one is written as an olc-mdp/1 instance (olc_check reproduces its numbers). See docs/search.md.\n"
      "Exit codes: 0 an instance written; 1 the output or trace could not be written; 2 bad options; 3 the "
      "written instance is a counterexample (hypotheses hold exactly, bound violated); 4 no instance in scope "
      "was found within the budget (nothing written); 130 interrupted twice."};
  app.set_version_flag("--version", std::string("olc_search ") + version_string());
  SearchOptions o;
  std::string gamma_text, representation = "mixed", objective = "ratio", output, trace;
  bool json_output = false, quiet = false;
  std::string labels;
  for (const auto& l : searchable_labels()) labels += (labels.empty() ? "" : ", ") + l;
  // CLI11 reads "-1" into an unsigned option as 2^64 - 1: a count or seed
  // must not start with a sign.
  const auto whole_number = [](const std::string& text) {
    return !text.empty() && (text[0] == '-' || text[0] == '+') ? std::string("must be a whole number >= 0, got ") + text
                                                               : std::string();
  };
  app.add_option("label", o.label, "the paper's label of the result to push: " + labels)->required();
  app.add_option("--states", o.states, "number of states |S| (1 to 8)")->capture_default_str();
  app.add_option("--actions", o.actions, "number of actions |A| (1 to 6)")->capture_default_str();
  app.add_option("--h", o.h, "critic chunk length h, and n = h (1 to 6)")->capture_default_str();
  app.add_option("--gamma", gamma_text,
                 "discount, an exact number in [0, 1) such as 9/10 or 0.9; default: searched over k/20, k = 1..19");
  app.add_option("--resolution", o.resolution,
                 "probabilities, mixture weights and rewards are multiples of 1/resolution (2 to 1000)")
      ->capture_default_str();
  app.add_option("--components", o.components, "most behaviour components of the searched data (1 to 6)")
      ->capture_default_str();
  app.add_option("--representation", representation,
                 "behaviour of the searched components: stationary (Markov), time-indexed (a policy per step of "
                 "the segment), open-loop (chunks executed blind) or mixed (each component any of the three); "
                 "D* is always a Markov optimal policy, D° of thm:ssf-bound always open-loop")
      ->capture_default_str();
  app.add_option("--budget", o.budget_seconds, "seconds of double search (the exact re-evaluation comes after)")
      ->capture_default_str();
  app.add_option("--max-evaluations", o.max_evaluations,
                 "stop the double search after this many evaluations in all (split across restarts, at least one "
                 "each), or at the "
                 "budget if that comes first; 0: no cap. Under the cap alone a seed always follows the same path")
      ->check(whole_number)
      ->capture_default_str();
  app.add_option("--seed", o.seed,
                 "seed of the search's random choices (bounded by time, a rerun with the same seed follows the same "
                 "path only as far as its budget lets it; bounded by --max-evaluations, always)")
      ->check(whole_number)
      ->capture_default_str();
  app.add_option("--restarts", o.restarts, "random restarts; each gets an equal share of the budget")
      ->capture_default_str();
  app.add_option("--objective", objective,
                 "ratio (actual/bound; bound/actual for a lower bound) or difference (actual - bound; bound - "
                 "actual for a lower bound)")
      ->capture_default_str();
  app.add_option("--exact-candidates", o.exact_candidates,
                 "best distinct instances of the double search re-evaluated exactly (1 to 1000)")
      ->capture_default_str();
  app.add_option("-o,--output", output, "where to write the best instance (olc-mdp/1 JSON)")->required();
  app.add_option("--trace", trace,
                 "write a CSV trace of the best double objective over time (seconds, evaluations, in_scope, "
                 "restart, best) to this file");
  app.add_flag("--star-everywhere", o.star_everywhere,
               "D* (and D° of thm:ssf-bound) start from every state, as in the sweeps; by default their start "
               "distribution is searched (supp(P_D*(s_t)) may then not be closed under D*'s own segments)");
  app.add_flag("--json", json_output, "print the summary as one JSON object (olc-search/1) on standard output");
  app.add_flag("--quiet", quiet, "no progress line on standard error (it is shown only on a terminal anyway)");
  try {
    app.parse(argc, argv);
    if (!gamma_text.empty()) {
      o.gamma = parse_rational(gamma_text);
      if (!o.gamma) throw CLI::ValidationError("--gamma", "'" + gamma_text + "' is not an exact number");
    }
    if (representation == "stationary")
      o.representation = DataRepresentation::stationary;
    else if (representation == "time-indexed")
      o.representation = DataRepresentation::time_indexed;
    else if (representation == "open-loop")
      o.representation = DataRepresentation::open_loop;
    else if (representation != "mixed")
      throw CLI::ValidationError("--representation",
                                 "'" + representation + "' is not one of stationary, time-indexed, open-loop, mixed");
    if (objective == "difference")
      o.objective = SearchObjective::difference;
    else if (objective != "ratio")
      throw CLI::ValidationError("--objective", "'" + objective + "' is not one of ratio, difference");
    if (auto error = search_options_error(o)) throw CLI::ValidationError(*error);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "olc_search: " << shortened(e.what(), 2000) << " (see --help)\n";
    return exit_bad_usage;
  }
  throw_bad_alloc_from_gmp();
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);

  std::ofstream trace_file;
  if (!trace.empty()) {
    trace_file.open(trace);
    if (!trace_file) {
      std::cerr << "olc_search: " << trace << ": cannot write the trace: " << std::strerror(errno) << "\n";
      return exit_io;
    }
    trace_file << "seconds,evaluations,in_scope,restart,best\n" << std::flush;
  }
  const bool show_progress = !quiet && isatty(STDERR_FILENO);
  auto line = [&](const SearchProgress& p) {
    std::ostringstream out;
    out << "\rolc_search " << o.label << ": " << std::fixed << std::setprecision(1) << p.seconds << " s, "
        << p.evaluations << " instances (" << p.in_scope << " in scope), restart " << p.restart << "/" << o.restarts
        << ", best " << std::setprecision(6) << (p.best ? *p.best : 0.0) << "   ";
    return out.str();
  };
  auto progress = [&](const SearchProgress& p) {
    if (show_progress) std::cerr << line(p) << std::flush;
  };
  auto improved = [&](const SearchProgress& p) {
    if (trace_file.is_open())
      trace_file << std::setprecision(6) << p.seconds << "," << p.evaluations << "," << p.in_scope << "," << p.restart
                 << "," << std::setprecision(17) << *p.best << "\n"
                 << std::flush;
    progress(p);
  };
  SearchResult result;
  try {
    result = run_search(o, &interrupted, progress, improved);
  } catch (const std::bad_alloc&) {
    std::cerr << "\nolc_search: out of memory; try fewer --states, --actions or a smaller --h\n";
    return exit_bad_usage;
  }
  if (show_progress) std::cerr << "\n";
  if (trace_file.is_open() && !trace_file) {
    std::cerr << "olc_search: " << trace << ": cannot write the trace\n";
    return exit_io;
  }
  if (!result.found) {
    std::cerr << "olc_search: " << o.label << ": no instance in scope (hypotheses holding exactly) among "
              << result.evaluations << " instances searched"
              << (result.rejection.empty() ? std::string()
                                           : " (last exact rejection: " + shortened(result.rejection, 500) + ")")
              << (o.max_evaluations ? "; try a larger --budget or --max-evaluations, or other sizes\n"
                                    : "; try a larger --budget or other sizes\n");
    return exit_none_in_scope;
  }
  // The instance, with what the search found in its description.
  json written = json::parse(write_instance_json(result.instance));
  std::ostringstream description;
  description << "olc_search " << o.label << " (seed " << o.seed << "): "
              << (result.ratio ? "ratio " + to_text(*result.ratio) : "difference " + to_text(result.difference));
  json instance_json;
  instance_json["format"] = written["format"];
  instance_json["name"] = "olc_search " + o.label;
  instance_json["description"] = description.str();
  for (auto it = written.begin(); it != written.end(); ++it)
    if (it.key() != "format") instance_json[it.key()] = it.value();
  {
    std::ofstream out(output);
    out << instance_json.dump(2) << "\n";
    out.flush();
    if (!out) {
      std::cerr << "olc_search: " << output << ": cannot write the instance: " << std::strerror(errno) << "\n";
      return exit_io;
    }
  }
  const auto& mdp = result.instance.mdp;
  if (json_output) {
    json out;
    out["format"] = "olc-search/1";
    out["label"] = o.label;
    out["objective"] = objective;
    out["states"] = mdp.num_states();
    out["actions"] = mdp.num_actions();
    out["h"] = result.instance.h;
    out["gamma"] = to_text(mdp.gamma);
    out["gamma_searched"] = !o.gamma.has_value();
    out["resolution"] = o.resolution;
    out["representation"] = representation_key(o.representation);
    out["seed"] = o.seed;
    out["star_everywhere"] = o.star_everywhere;
    out["budget_seconds"] = o.budget_seconds;
    out["max_evaluations"] = o.max_evaluations;
    out["seconds"] = result.seconds;
    out["evaluations"] = result.evaluations;
    out["in_scope"] = result.in_scope;
    out["exact_evaluations"] = result.exact_evaluations;
    out["exact_rechecks"] = result.exact_rechecks;
    out["interrupted"] = result.interrupted;
    out["lower_bound"] = result.lower_bound;
    out["bound"] = to_text(result.bound);
    out["actual_lo"] = to_text(result.actual_lo);
    out["actual_hi"] = to_text(result.actual_hi);
    out["ratio"] = result.ratio ? json(to_text(*result.ratio)) : json(nullptr);
    out["ratio_decimal"] = result.ratio ? json(to_double(*result.ratio)) : json(nullptr);
    out["difference"] = to_text(result.difference);
    out["double_objective"] = result.double_objective;
    out["verdict"] = verdict_key(result.verdict);
    out["output"] = output;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "olc_search " << o.label << (result.interrupted ? " (interrupted)" : "") << "\n"
              << "  searched: " << result.evaluations << " instances (" << result.in_scope << " in scope) in "
              << std::fixed << std::setprecision(1) << result.seconds << " s; " << result.exact_evaluations
              << " re-evaluated exactly\n"
              << "  best: |S| = " << mdp.num_states() << ", |A| = " << mdp.num_actions()
              << ", h = " << result.instance.h << ", gamma = " << to_text(mdp.gamma) << "\n"
              << "  bound " << to_text(result.bound) << " (" << decimal(result.bound) << "), actual "
              << (result.actual_lo == result.actual_hi
                      ? to_text(result.actual_hi) + " (" + decimal(result.actual_hi) + ")"
                      : "[" + to_text(result.actual_lo) + ", " + to_text(result.actual_hi) + "]")
              << (result.lower_bound ? " (a lower bound)" : "") << "\n"
              << "  exact ratio: "
              << (result.ratio ? to_text(*result.ratio) + " (" + decimal(*result.ratio) + ")"
                               : std::string("undefined (bound not positive)"))
              << ", difference " << to_text(result.difference) << "\n"
              << "  verdict: " << verdict_text(result.verdict) << "\n"
              << "  written to " << output << "\n";
  }
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "olc_search: cannot write standard output\n";
    return exit_io;
  }
  return result.verdict == Verdict::violated ? exit_violated : 0;
}
