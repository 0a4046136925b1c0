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
#include "cli/check_text.hpp"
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
#include "solvers/semi_mdp.hpp"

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
  std::uint64_t max_solve_mib = default_linear_solve_memory >> 20;
  std::uint64_t max_memory_mib = default_process_memory >> 20;
  bool json_output = false;
  bool chunks = true;
  bool exact_recheck = true;
  bool all_states = false;
  std::string uncovered = "chunk";  // --uncovered: how chunk policies go on where the data never starts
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
  return {o.scalar, o.digits, o.chunks, o.max_chunks, o.exact_recheck, o.all_states, *parse_completion(o.uncovered)};
}
TextOptions text_options(const Options& o) {
  return {o.file, o.scalar, o.digits, o.chunks, o.exact_digits, o.full, o.all_ties, o.states};
}

template <class S>
int report(const Instance<S>& instance, const Options& options, const Instance<Rational>* exact) {
  if (options.algorithms.enabled)
    return algorithms_cli::report(instance, options.algorithms, options.json_output, options.scalar, options.max_chunks,
                                  *parse_completion(options.uncovered));
  // Everything is computed before anything is printed: a bad input found
  // late still prints nothing but the error.
  if (!options.states.empty()) shown_states<S>(instance.mdp, text_options(options), nullptr);  // names checked first
  const auto reached = check_analysis(instance, check_settings(options), exact);
  const std::string out = options.json_output
                              ? report_json(instance, reached, check_settings(options)).dump(2) + "\n"
                              : report_text(instance, reached, text_options(options),
                                            shown_states(instance.mdp, text_options(options), &reached));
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
  app.add_option("--max-solve-memory", options.max_solve_mib,
                 "most memory, in MiB, one exact or MPFR linear solve may hold (the elimination of one strongly "
                 "connected component of a policy's states); past it olc_check stops (exit 2)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40))
      ->capture_default_str();
  app.add_option("--max-memory", options.max_memory_mib,
                 "most resident memory, in MiB, the process may use (checked every 10 ms of work); past it "
                 "olc_check stops (exit 2, one line naming the stage); 0: no limit")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1} << 40))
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
  app.add_option("--uncovered", options.uncovered,
                 "how a chunk policy goes on at a state its data never starts from, where the paper is silent "
                 "(docs/values.md): chunk (any whole chunk of the executed length, blind) or action (any single "
                 "action, then the policy again); for V_ac, V~_ac, V+_ac and, with --algorithms, the true values. "
                 "Where the other reading gives other values the report notes them")
      ->check(CLI::IsMember({"chunk", "action"}))
      ->capture_default_str();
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
    set_linear_solve_memory(options.max_solve_mib << 20);
    run_control().set_memory_limit(options.max_memory_mib << 20);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);                                // --help, --version
    std::cerr << "olc_check: " << shortened(e.what(), 2000) << " (see --help)\n";  // one line, like every error
    return exit_bad_input;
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
  } catch (const LinearSolveLimitError& e) {
    std::cerr << "olc_check: " << options.file << ": " << e.what()
              << "; raise --max-solve-memory, or use --scalar double (value iteration, no linear solve)\n";
    return exit_bad_input;
  } catch (const MemoryLimitError& e) {
    std::cerr << "olc_check: " << options.file << ": " << e.what()
              << "; raise --max-memory, or try a smaller --max-chunks, --no-chunks or --scalar double\n";
    return exit_bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << "olc_check: " << options.file << ": out of memory while computing " << run_control().stage()
              << "; try a smaller --max-chunks, --no-chunks or "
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
