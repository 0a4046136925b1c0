// olc_sweep: bound versus actual for a result of the paper, as CSV (and
// plots): over a parameter grid of its construction (tightness results) or
// over seeded random instances meeting its hypotheses (bounds). --all
// regenerates every default sweep, its plot and an index page.
#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>

#include "cli/progress.hpp"
#include "mdp/json_io.hpp"
#include "mdp/out_of_memory.hpp"
#include "mdp/text.hpp"
#include "olc/version.hpp"
#include "reports/algorithm_sweep.hpp"
#include "reports/index.hpp"
#include "reports/plot.hpp"
#include "reports/sweep.hpp"

#ifndef OLC_SOURCE_DIR
#define OLC_SOURCE_DIR "."
#endif

namespace {

using namespace olc;
using namespace olc::reports;
namespace fs = std::filesystem;

constexpr int exit_failure = 1, exit_bad_usage = 2, exit_violated = 3, exit_interrupted = 130;

std::atomic<bool> interrupted{false};

extern "C" void on_sigint(int) {
  if (interrupted.exchange(true)) _exit(exit_interrupted);  // a second Ctrl-C: stop at once (rows are whole lines)
}

struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Writes a whole string with write(2): each row is one call, so the file
// holds whole rows only, whenever the program stops.
void write_all(int fd, const std::string& text, const std::string& name) {
  std::size_t done = 0;
  while (done < text.size()) {
    ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError(name, "cannot write " + name + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

void close_checked(int fd, const std::string& name) {
  if (::close(fd) != 0) throw IoError(name, "cannot write " + name + ": " + std::strerror(errno));
}

// A whole number in [0, max], decimal digits only: no sign, no wrap-around.
std::uint64_t parse_count(const std::string& text, const std::string& option, std::uint64_t max) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || v > max)
    throw Usage(option + " '" + shortened(text) + "': expected a whole number from 0 to " + std::to_string(max));
  return v;
}

// "lo:hi" or "n", each in [1, max].
std::pair<int, int> parse_range(const std::string& text, const std::string& option, std::uint64_t max) {
  auto colon = text.find(':');
  try {
    const std::string lo_text = text.substr(0, colon),
                      hi_text = colon == std::string::npos ? lo_text : text.substr(colon + 1);
    auto lo = parse_count(lo_text, option, max), hi = parse_count(hi_text, option, max);
    if (hi < lo) throw Usage("");
    return {static_cast<int>(lo), static_cast<int>(hi)};
  } catch (const Usage&) {
    throw Usage(option + " '" + shortened(text) + "': expected lo:hi or a single whole number, at most " +
                std::to_string(max));
  }
}

std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

// The number of grid points, computed from the axes' sizes before
// grid_points builds them (the per-axis cap does not bound the product).
std::uint64_t grid_size(const Sweep& sweep, const std::vector<GridAxis>& axes) {
  std::uint64_t product = 1;
  for (const auto& p : sweep.parameters) {
    std::optional<std::size_t> size;
    for (const auto& axis : axes)
      if (axis.name == p.name) size = axis.values.size();
    if (!size) size = parse_grid_axis(p.name + "=" + p.default_values).values.size();
    product = saturating_product(product, *size);
  }
  return product;
}

struct Options {
  std::string label;
  std::vector<std::string> grid;
  std::string random_text, seed_text, max_rows_text = "1000000";
  int random = -1;
  std::optional<std::uint64_t> seed;
  std::uint64_t max_rows = 1000000;
  std::string states, actions, horizons;
  std::string output;
  bool plot = false;
  std::string x_axis;
  std::string replot;
  bool all = false;
  std::string out_dir = "reports/sweeps";
  bool list = false;
  unsigned threads = 0;
  bool quiet = false;
  std::string instance;  // --instance: the algorithms over --vary (reports/algorithm_sweep.hpp)
  std::vector<std::string> vary;
  std::string quantile_tie, uncovered;  // --instance: the readings where the paper is silent
  double timeout = 0;                   // seconds; 0: none
  std::uint64_t max_memory_mib = default_process_memory >> 20;
};

Plan make_plan(const Sweep& sweep, const Options& o) {
  Plan plan;
  for (const auto& g : o.grid) plan.grid.push_back(parse_grid_axis(g));
  plan.count = o.random;
  plan.seed = o.seed;
  if (!o.states.empty() || !o.actions.empty() || !o.horizons.empty()) {
    // The reader's limits bound random instances too.
    const ReadOptions limits;
    auto r = sweep.random_options;
    if (!o.states.empty()) std::tie(r.min_states, r.max_states) = parse_range(o.states, "--states", limits.max_states);
    if (!o.actions.empty())
      std::tie(r.min_actions, r.max_actions) = parse_range(o.actions, "--actions", limits.max_actions);
    if (!o.horizons.empty()) std::tie(r.min_h, r.max_h) = parse_range(o.horizons, "--horizons", limits.max_h);
    if (r.min_states < 1 || r.min_actions < 1 || r.min_h < 2)
      throw Usage("random instances need at least 1 state, 1 action and h >= 2");
    const auto pairs =
        saturating_product(static_cast<std::uint64_t>(r.max_states), static_cast<std::uint64_t>(r.max_actions));
    if (pairs > limits.max_state_actions)
      throw Usage("--states and --actions: up to " + std::to_string(pairs) + " state-action pairs, more than " +
                  std::to_string(limits.max_state_actions));
    plan.random_options = r;
  }
  if (sweep.kind == Kind::tightness && (plan.count >= 0 || plan.seed || plan.random_options))
    throw Usage(sweep.label + " is a tightness result: give --grid, not --random/--seed/--states/--actions/--horizons");
  if (sweep.kind == Kind::bound && !plan.grid.empty())
    throw Usage(sweep.label + " is a bound checked on random instances: give --random N [--seed S], not --grid");
  if (sweep.kind == Kind::bound) {
    const auto count = static_cast<std::uint64_t>(plan.count >= 0 ? plan.count : sweep.default_count);
    if (count > o.max_rows)
      throw Usage("--random " + std::to_string(count) + ": more than --max-rows " + std::to_string(o.max_rows));
    // The CSV's seed column is a signed 64-bit integer: the last seed must fit it.
    const std::uint64_t seed = plan.seed.value_or(sweep.default_seed), top = std::numeric_limits<std::int64_t>::max();
    if (seed > top || (count > 0 && count - 1 > top - seed))
      throw Usage("--seed " + std::to_string(seed) + " with " + std::to_string(count) +
                  " instances: the seeds must stay at most " + std::to_string(top));
  } else {
    const auto points = grid_size(sweep, plan.grid);
    if (points > o.max_rows)
      throw Usage(
          "the grid has " +
          (points == std::numeric_limits<std::uint64_t>::max() ? std::string("over 2^64") : std::to_string(points)) +
          " points (the product of its axes' sizes), more than --max-rows " + std::to_string(o.max_rows));
  }
  grid_points(sweep, plan.grid);  // validates the grid before any output
  return plan;
}

std::string plan_text(const Sweep& sweep, const Plan& plan, const Summary& summary) {
  if (sweep.kind == Kind::bound) {
    int count = plan.count >= 0 ? plan.count : sweep.default_count;
    auto seed = plan.seed.value_or(sweep.default_seed);
    if (count == 0) return "no random instances";
    return std::to_string(summary.rows) + " of " + std::to_string(count) + " random instances, seeds " +
           std::to_string(seed) + ".." + std::to_string(seed + static_cast<std::uint64_t>(count) - 1);
  }
  std::string grid;
  for (const auto& p : sweep.parameters) {
    std::string values = p.default_values;
    for (const auto& g : plan.grid)
      if (g.name == p.name) {
        values.clear();
        for (const auto& v : g.values) {  // not "," + to_text(v): a false -Wrestrict in GCC 12 at -O2
          if (!values.empty()) values += ',';
          values += to_text(v);
        }
      }
    grid += (grid.empty() ? "" : ", ") + p.name + " in {" + values + "}";
  }
  return std::to_string(summary.rows) + " grid points: " + grid;
}

// Rows of the running sweep done so far (for --timeout's message).
int rows_done = 0;

// After each row: the count, the time limit, and the progress line when
// standard error is a terminal.
std::function<void(int, int)> progress_for(const std::string& label, bool quiet) {
  rows_done = 0;
  auto line = quiet || !isatty(STDERR_FILENO) ? nullptr : std::make_shared<cli::ProgressLine>();
  return [label, line](int done, int total) {
    rows_done = done;
    if (line) {
      line->draw(label + ": " + std::to_string(done) + "/" + std::to_string(total) + " rows");
      if (done == total) std::cerr << "\n";
    }
    // Between rows the stage is the next row; within one, the kernel's stages.
    if (done < total) run_control().begin(label + " row " + std::to_string(done + 1) + " of " + std::to_string(total));
  };
}

// Runs one sweep into `fd` (called `name` in messages); returns its summary.
Summary run_into(const Sweep& sweep, const Plan& plan, int fd, const std::string& name, bool quiet) {
  return run_sweep(
      sweep, plan, [fd, &name](const std::string& line) { write_all(fd, line, name); },
      progress_for(sweep.label, quiet), &interrupted);
}

// A CSV to plot again: unreadable is an I/O failure, malformed is bad input.
CsvTable read_csv_input(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IoError(path, path + " is a directory, not a CSV file");
  if (!std::ifstream(path)) throw IoError(path, "cannot read " + path + ": " + std::strerror(errno));
  try {
    return read_csv(path);
  } catch (const std::runtime_error& e) {
    throw Usage(path + ": " + e.what());
  }
}

// Where olc_sweep is, for "out of memory while ...".
const char* stage = "reading the options";

void print_summary(std::ostream& out, const Sweep& sweep, const Summary& s) {
  out << sweep.label << ": " << s.rows << " rows, " << s.in_scope << " in scope, " << s.violations << " violations, "
      << s.errors << " errors";
  if (s.limits) out << ", " << s.limits << " stopped at a limit (first: " << shortened(s.first_limit, 300) << ")";
  if (s.max_ratio) out << ", ratio in [" << decimal_text(*s.min_ratio) << ", " << decimal_text(*s.max_ratio) << "]";
  if (s.interrupted) out << " (interrupted)";
  out << "\n";
}

// Only a violation is a counterexample (exit 3). A row that failed to compute
// is a failure of olc (exit 1), and outranks a row stopped at a limit (out of
// memory, the chunk limit), which is a limit like --max-rows: exit 2.
int status_of(const Summary& s) {
  if (s.interrupted) return exit_interrupted;
  if (s.violations) return exit_violated;
  if (s.errors) return exit_failure;
  return s.limits ? exit_bad_usage : 0;
}

std::string erratum_for(const Sweep& sweep, const fs::path& out_dir) {
  const fs::path errata = fs::path(OLC_SOURCE_DIR) / "reports" / "errata";
  for (const auto& name : {file_stem(sweep.label) + ".md", sweep.label + ".md"}) {
    std::error_code ec;
    if (fs::exists(errata / name, ec))
      return fs::relative(fs::absolute(errata / name), fs::absolute(out_dir), ec).string();
  }
  return "";
}

int run_all(const Options& o) {
  const fs::path dir(o.out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  std::vector<IndexEntry> entries;
  int status = 0;
  for (const auto& sweep : registry()) {
    Options local = o;
    if (sweep.kind == Kind::tightness)
      local.random = -1, local.seed.reset(), local.states = local.actions = local.horizons = "";
    Plan plan = make_plan(sweep, local);
    IndexEntry e;
    e.sweep = &sweep;
    e.stem = file_stem(sweep.label);
    const std::string csv = (dir / (e.stem + ".csv")).string();
    int fd = ::open(csv.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw IoError(csv, "cannot write " + csv + ": " + std::strerror(errno));
    stage = "running a sweep";
    try {
      e.summary = run_into(sweep, plan, fd, csv, o.quiet);
    } catch (...) {
      ::close(fd);
      throw;
    }
    close_checked(fd, csv);
    print_summary(std::cout, sweep, e.summary);
    if (e.summary.interrupted) return exit_interrupted;
    e.plan = plan_text(sweep, plan, e.summary);
    stage = "plotting";
    try {
      plot_sweep(sweep, read_csv(csv), (dir / e.stem).string());
    } catch (const std::exception& error) {
      e.plot_error = error.what();
      std::cerr << "olc_sweep: " << sweep.label << ": " << shortened(error.what(), 2000) << "\n";
      status = exit_failure;
    }
    e.erratum = erratum_for(sweep, dir);
    if (status_of(e.summary)) status = status ? status : status_of(e.summary);
    entries.push_back(std::move(e));
  }
  const std::string index = (dir / "index.md").string();
  stage = "writing the index";
  std::ofstream out(index);
  out << index_markdown(entries);
  out.close();
  if (!out) throw IoError(index, "cannot write " + index);
  std::cout << "index: " << index << "\n";
  return status;
}

void list_sweeps() {
  for (const auto& s : registry()) {
    std::cout << s.label << "  (" << (s.kind == Kind::tightness ? "tightness" : "bound") << ") " << s.title << "\n";
    if (s.kind == Kind::tightness)
      for (const auto& p : s.parameters)
        std::cout << "    --grid " << p.name << "=...   " << p.description << " (default " << p.default_values << ")\n";
    else
      std::cout << "    --random N (default " << s.default_count << ") --seed S (default " << s.default_seed << ")\n";
  }
}

int run(const Options& given) {
  Options o = given;
  if (!o.random_text.empty())
    o.random = static_cast<int>(parse_count(o.random_text, "--random", std::numeric_limits<int>::max()));
  o.max_rows = parse_count(o.max_rows_text, "--max-rows", std::numeric_limits<std::uint64_t>::max());
  if (!o.seed_text.empty())
    o.seed = parse_count(o.seed_text, "--seed", static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()));
  if (!o.instance.empty()) {
    if (!o.label.empty() || !o.grid.empty() || o.all || !o.replot.empty() || !o.random_text.empty())
      throw Usage("--instance sweeps the algorithms over --vary: give no label, --grid, --random, --all or --replot");
    try {
      auto result = run_algorithm_sweep(o.instance, o.vary, o.output, o.plot, o.max_rows,
                                        parse_quantile_tie(o.quantile_tie).value_or(QuantileTie::lower),
                                        parse_completion(o.uncovered).value_or(Completion::chunk));
      std::cerr << "algorithms on " << o.instance << ": " << result.rows << " rows (" << result.skipped
                << " points with h_a > h skipped)\n";
    } catch (const AlgorithmSweepUsage& e) {
      throw Usage(e.what());
    }
    return 0;
  }
  if (!o.vary.empty()) throw Usage("--vary needs --instance FILE");
  if (!o.quantile_tie.empty() || !o.uncovered.empty())
    throw Usage("--quantile-tie and --uncovered need --instance FILE");
  if (o.list) {
    list_sweeps();
    return 0;
  }
  if (o.all) {
    if (!o.label.empty() || !o.grid.empty() || !o.output.empty() || !o.replot.empty())
      throw Usage("--all runs every default sweep: give no label, --grid, -o or --replot with it");
    return run_all(o);
  }
  if (o.label.empty()) throw Usage("give a result's label (see --list), or --all");
  const Sweep* sweep = find_sweep(o.label);
  if (!sweep) throw Usage("no sweep for '" + o.label + "' (see --list)");
  if (!o.replot.empty()) {
    std::string base = o.replot.size() > 4 && o.replot.substr(o.replot.size() - 4) == ".csv"
                           ? o.replot.substr(0, o.replot.size() - 4)
                           : o.replot;
    auto table = read_csv_input(o.replot);
    stage = "plotting";
    auto files = plot_sweep(*sweep, table, base, o.x_axis);
    std::cerr << "plot: " << files.svg << ", " << files.png << "\n";
    return 0;
  }
  if (o.plot && o.output.empty()) throw Usage("--plot needs -o FILE.csv (the plot goes beside it)");
  if (!o.x_axis.empty() && !o.plot) throw Usage("--x needs --plot");
  Plan plan = make_plan(*sweep, o);
  int fd = STDOUT_FILENO;
  const std::string name = o.output.empty() ? "standard output" : o.output;
  if (!o.output.empty()) {
    fd = ::open(o.output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw IoError(name, "cannot write " + name + ": " + std::strerror(errno));
  }
  stage = "running the sweep";
  Summary summary;
  try {
    summary = run_into(*sweep, plan, fd, name, o.quiet);
  } catch (...) {
    if (fd != STDOUT_FILENO) ::close(fd);
    throw;
  }
  if (fd != STDOUT_FILENO) close_checked(fd, name);
  print_summary(std::cerr, *sweep, summary);
  if (summary.interrupted) {
    std::cerr << "olc_sweep: interrupted; " << (o.output.empty() ? "the output" : o.output) << " holds the "
              << summary.rows << " rows done\n";
    return exit_interrupted;
  }
  if (o.plot) {
    std::string base = o.output.size() > 4 && o.output.substr(o.output.size() - 4) == ".csv"
                           ? o.output.substr(0, o.output.size() - 4)
                           : o.output;
    stage = "plotting";
    auto files = plot_sweep(*sweep, read_csv(o.output), base, o.x_axis);
    std::cerr << "plot: " << files.svg << ", " << files.png << "\n";
  }
  return status_of(summary);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "olc_sweep: bound versus actual for a result of the paper, as CSV (and SVG/PNG plots with gnuplot).\n"
      "Tightness results: the construction over a parameter grid (--grid). Bounds: seeded random instances\n"
      "meeting the hypotheses, each hypothesis constant computed on the instance (--random, --seed).\n"
      "Exact arithmetic; CSV columns: the parameters (or seed and instance size), the hypothesis constants,\n"
      "bound, actual, ratio (p/q, each with a _decimal column), in_scope, holds, note.\n"
      "Exit status: 0 every row agrees with the statement; 1 a file, a write or gnuplot failed, or a row failed\n"
      "to compute (its note says \"error: ...\"; it is out of scope); 2 bad options,\n"
      "a limit exceeded (--max-rows, --timeout), out of memory, or a row stopped at a limit (its note says\n"
      "\"limit: ...\");\n"
      "3 some row violates the statement (a counterexample); 130 interrupted (the CSV holds the rows done).\n"
      "Examples:\n"
      "  olc_sweep --list\n"
      "  olc_sweep thm:bcvbiastight --grid h=2,3 gamma=9/10 delta=0:1/2:1/20 -o bias.csv --plot\n"
      "  olc_sweep thm:suboptact --random 200 --seed 7 --states 2:6 -o subopt.csv --plot\n"
      "  olc_sweep --all --out reports/sweeps\n"
      "  olc_sweep --instance examples/algorithms_dqc_wins.json --vary h=1:4 h_a=1,2 -o algorithms.csv --plot",
      "olc_sweep"};
  app.set_version_flag("--version", std::string("olc_sweep ") + version_string());
  app.add_option("label", o.label, "the result's label in the paper, e.g. thm:bcvbias (see --list)");
  app.add_option("--grid", o.grid,
                 "tightness: a parameter's values, name=lo:hi:step (inclusive, exact: 0:1/2:1/10), name=v1,v2,... "
                 "or name=v; repeat or list several; unset parameters take their defaults (see --list)");
  app.add_option("--random", o.random_text, "bounds: the number of random instances (default per result)");
  app.add_option("--seed", o.seed_text, "bounds: the first seed (instances use seed, seed+1, ...; at most 2^63 - 1)");
  app.add_option("--max-rows", o.max_rows_text,
                 "most rows a sweep may have: grid points (the product of the axes' sizes) or random instances")
      ->capture_default_str();
  app.add_option("--states", o.states, "bounds: number of states of the random instances, lo:hi (default 2:5)");
  app.add_option("--actions", o.actions, "bounds: number of actions, lo:hi (default 2:3)");
  app.add_option("--horizons", o.horizons, "bounds: critic chunk length h, lo:hi (default 2:4)");
  app.add_option("-o,--output", o.output, "write the CSV to FILE (default: standard output)");
  app.add_flag("--plot", o.plot, "also write FILE's plot: FILE without .csv + .svg, .png and the gnuplot script .gp");
  app.add_option("--x", o.x_axis, "tightness plots: the column on the x-axis (default per result, e.g. eps)");
  app.add_option("--replot", o.replot, "plot an existing CSV of LABEL (e.g. an interrupted run) instead of sweeping");
  app.add_flag("--all", o.all, "run every default sweep, plot each, and write DIR/index.md");
  app.add_option("--out", o.out_dir, "--all: the output directory (default: reports/sweeps)");
  app.add_option("--instance", o.instance,
                 "sweep the paper's algorithms (QC, DQC, DQC-naive, NS, OS, QC-NS) on this olc-mdp/1 instance over "
                 "--vary: per point each algorithm's nominal and true value (expected under P_D(s_t)), V* and the "
                 "theory's constants (docs/algorithms.md)");
  app.add_option("--vary", o.vary,
                 "with --instance: NAME=lo:hi or NAME=v1,v2,... for NAME in h, h_a, n (whole numbers), kappa_d, "
                 "kappa_b (exact, in (0, 1]) and N (1 to 100000 or inf); unset: the instance's h and n, h_a = 1, "
                 "kappas 1, N = inf");
  app.add_option("--quantile-tie", o.quantile_tie,
                 "with --instance: which end of the kappa_b-quantile's minimisers where F(v) = kappa_b exactly: "
                 "lower (default) or upper; the note names the other end's values where they differ "
                 "(docs/algorithms.md)")
      ->check(CLI::IsMember({"lower", "upper"}));
  app.add_option("--uncovered", o.uncovered,
                 "with --instance: how a chunk policy goes on where execution leaves the data's start states: chunk "
                 "(default: a whole chunk of the executed length) or action (a single action); the note names the "
                 "other reading's values where they differ (docs/values.md)")
      ->check(CLI::IsMember({"chunk", "action"}));
  app.add_flag("--list", o.list, "list the results with a sweep, their parameters and defaults");
  app.add_flag("-q,--quiet", o.quiet, "no progress on standard error (shown only when it is a terminal)");
  app.add_option("--threads", o.threads, "worker threads for the per-start-state stages (0: one per core)")
      ->check(CLI::Range(0u, 1024u));
  app.add_option("--max-memory", o.max_memory_mib,
                 "most resident memory, in MiB, the process may use (checked every 10 ms of work); past it the "
                 "sweep stops (exit 2, one line naming the stage; the CSV holds the rows done); 0: no limit")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1} << 40))
      ->capture_default_str();
  app.add_option("--timeout", o.timeout,
                 "stop after SECONDS (exit 2, one line naming the stage that was running; the CSV holds the rows done)")
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
    set_worker_threads(o.threads);
    run_control().set_memory_limit(o.max_memory_mib << 20);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "olc_sweep: " << shortened(e.what(), 2000) << " (see --help)\n";
    return exit_bad_usage;
  }
  throw_bad_alloc_from_gmp();
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  if (o.timeout > 0)
    run_control().set_deadline(RunControl::Clock::now() + std::chrono::duration_cast<RunControl::Clock::duration>(
                                                              std::chrono::duration<double>(o.timeout)));
  // Every failure ends here as one line: 2 bad options or a limit, 1 I/O.
  auto fail = [](int code, const std::string& message) {
    std::cerr << "olc_sweep: " << shortened(message, 2000) << "\n";
    return code;
  };
  try {
    const int status = run(o);
    std::cout.flush();
    if (!std::cout)
      throw IoError("standard output", std::string("cannot write standard output: ") + std::strerror(errno));
    return status;
  } catch (const TimeoutError& e) {
    std::ostringstream seconds;
    seconds << o.timeout;
    return fail(exit_bad_usage, std::string(e.what()) + " (--timeout " + seconds.str() + " s), after " +
                                    std::to_string(rows_done) + " rows of the sweep");
  } catch (const MemoryLimitError& e) {
    return fail(exit_bad_usage, std::string(e.what()) + ", after " + std::to_string(rows_done) +
                                    " rows of the sweep; raise --max-memory");
  } catch (const IoError& e) {
    return fail(exit_failure, e.what());
  } catch (const Usage& e) {
    return fail(exit_bad_usage, e.what());
  } catch (const SweepError& e) {
    return fail(exit_bad_usage, e.what());
  } catch (const InputError& e) {
    return fail(exit_bad_usage, e.path + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return fail(exit_bad_usage, std::string("out of memory while ") + stage + "; try a smaller --grid or --random");
  } catch (const std::exception& e) {
    return fail(exit_failure, e.what());  // gnuplot and other external failures
  } catch (...) {
    return fail(exit_failure, "unexpected failure while " + std::string(stage));
  }
}
