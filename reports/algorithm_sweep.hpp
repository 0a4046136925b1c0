// olc_sweep --instance FILE --vary ...: the paper's algorithms on the user's
// own instance over a grid of (h, h_a, n, kappa_d, kappa_b, N): per point
// each algorithm's nominal and true value (expected under P_D(s_t)), V*, and
// the theory's constants at that h and n (weak and strong eps_h, theta_L,
// theta_G, delta_n), as CSV, with a plot of the true values against the
// first varied parameter (docs/algorithms.md).
#pragma once

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mdp/json_io.hpp"
#include "properties/facts.hpp"
#include "properties/olc.hpp"
#include "properties/variability.hpp"
#include "reports/plot.hpp"
#include "solvers/algorithms.hpp"

namespace olc::reports {

struct AlgorithmSweepAxis {
  std::string name;                 // h, h_a, n, kappa_d, kappa_b, N
  std::vector<std::string> values;  // as given (exact numbers, "inf" for N)
};

struct AlgorithmSweepUsage : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// "name=lo:hi" (whole numbers, inclusive) or "name=v1,v2,...".
inline AlgorithmSweepAxis parse_algorithm_axis(const std::string& text) {
  const auto eq = text.find('=');
  const std::string name = text.substr(0, eq);
  if (eq == std::string::npos ||
      (name != "h" && name != "h_a" && name != "n" && name != "kappa_d" && name != "kappa_b" && name != "N"))
    throw AlgorithmSweepUsage("--vary '" + shortened(text) +
                              "': expected NAME=VALUES with NAME one of h, h_a, n, kappa_d, kappa_b, N");
  AlgorithmSweepAxis axis{name, {}};
  const std::string values = text.substr(eq + 1);
  const bool whole = name == "h" || name == "h_a" || name == "n";
  auto bad = [&](const std::string& why) { return AlgorithmSweepUsage("--vary '" + shortened(text) + "': " + why); };
  if (const auto colon = values.find(':'); colon != std::string::npos) {
    if (!whole) throw bad("a range lo:hi is for h, h_a and n; list kappas and N as v1,v2,...");
    const std::string lo = values.substr(0, colon), hi = values.substr(colon + 1);
    for (const auto& part : {lo, hi})
      if (part.empty() || part.size() > 3 || part.find_first_not_of("0123456789") != std::string::npos)
        throw bad("expected lo:hi with whole numbers from 1 to 999");
    const int a = std::stoi(lo), b = std::stoi(hi);
    if (a < 1 || b < a) throw bad("expected 1 <= lo <= hi");
    for (int v = a; v <= b; ++v) axis.values.push_back(std::to_string(v));
    return axis;
  }
  std::stringstream list(values);
  std::string v;
  while (std::getline(list, v, ',')) {
    if (whole) {
      if (v.empty() || v.size() > 3 || v.find_first_not_of("0123456789") != std::string::npos || std::stoi(v) < 1)
        throw bad("'" + shortened(v) + "' is not a whole number from 1 to 999");
    } else if (name == "N") {
      if (!parse_best_of(v)) throw bad("'" + shortened(v) + "' is not 1 to 100000 or inf");
    } else {
      auto k = parse_rational(v);
      if (!k || *k <= 0 || *k > 1) throw bad("'" + shortened(v) + "' is not an exact number in (0, 1]");
    }
    axis.values.push_back(v);
  }
  if (axis.values.empty()) throw bad("no values");
  return axis;
}

namespace detail {

inline std::string csv_exact(const Rational& x) { return to_text(x); }
inline std::string csv_decimal(const Rational& x) {
  std::ostringstream out;
  out << std::setprecision(12) << to_double(x);
  return out.str();
}

}  // namespace detail

struct AlgorithmSweepResult {
  std::string csv;
  int rows = 0, skipped = 0;
};

// Every point of the grid (the product of the axes; unset parameters take the
// instance's h and n, h_a = 1, kappas 1, N = inf). Points with h_a > h are
// skipped; a quantity that does not exist at a point is left empty and its
// reason put in the note column.
// `tie` and `uncovered` are the readings where the paper is silent; where the
// other reading gives other values, the note says what they are.
inline AlgorithmSweepResult algorithm_sweep(const Instance<Rational>& instance,
                                            const std::vector<AlgorithmSweepAxis>& given, std::uint64_t max_rows,
                                            std::uint64_t max_chunks = Limits{}.max_chunks,
                                            QuantileTie tie = QuantileTie::lower,
                                            Completion uncovered = Completion::chunk) {
  std::vector<AlgorithmSweepAxis> axes{{"h", {std::to_string(instance.h)}},
                                       {"h_a", {"1"}},
                                       {"n", {std::to_string(instance.n)}},
                                       {"kappa_d", {"1"}},
                                       {"kappa_b", {"1"}},
                                       {"N", {"inf"}}};
  for (const auto& g : given)
    for (auto& a : axes)
      if (a.name == g.name) a.values = g.values;
  std::uint64_t points = 1;
  for (const auto& a : axes) points *= a.values.size();
  if (points > max_rows)
    throw AlgorithmSweepUsage("the grid has " + std::to_string(points) + " points, more than --max-rows " +
                              std::to_string(max_rows));
  const auto& mdp = instance.mdp;
  const auto optimal = optimal_values(mdp);
  const auto starts = start_distribution(instance.data);
  auto expected = [&](const std::vector<Rational>& v) {
    Rational e(0);
    for (const auto& [s, p] : starts) e += p * v[static_cast<std::size_t>(s)];
    return e;
  };
  AlgorithmSweepResult out;
  std::ostringstream csv;
  std::vector<std::string> header{"h", "h_a", "n", "kappa_d", "kappa_b", "N"};
  std::vector<std::string> value_columns{"weak_eps", "strong_eps", "theta_L", "theta_G", "delta_n", "V_star"};
  for (Algorithm a : all_algorithms)
    for (const char* what : {"_nominal", "_true_lo", "_true_hi"})
      value_columns.push_back(algorithm_name(a) + std::string(what));
  for (const auto& c : value_columns) header.push_back(c), header.push_back(c + "_decimal");
  header.push_back("note");
  for (std::size_t i = 0; i < header.size(); ++i) csv << (i ? "," : "") << header[i];
  csv << "\n";
  std::vector<std::size_t> index(axes.size(), 0);
  for (std::uint64_t point = 0; point < points; ++point) {
    std::uint64_t rest = point;
    for (std::size_t i = axes.size(); i-- > 0;) index[i] = rest % axes[i].values.size(), rest /= axes[i].values.size();
    auto at = [&](std::size_t i) { return axes[i].values[index[i]]; };
    AlgorithmParameters p;
    p.h = std::stoi(at(0)), p.h_a = std::stoi(at(1)), p.n = std::stoi(at(2));
    p.kappa_d = *parse_rational(at(3)), p.kappa_b = *parse_rational(at(4));
    p.best_of = *parse_best_of(at(5));
    p.max_chunks = max_chunks;
    p.quantile_tie = tie, p.uncovered = uncovered;
    if (p.h_a > p.h) {
      ++out.skipped;
      continue;
    }
    std::vector<std::optional<Rational>> values(value_columns.size());
    std::string note;
    auto attempt = [&](const std::string& what, const std::function<void()>& stage) {
      try {
        stage();
      } catch (const ChunkLimitError& e) {  // olc_sweep has no chunk-limit option
        note += (note.empty() ? "" : "; ") + what + ": " + e.what() + chunk_limit_advice(e, "");
      } catch (const std::exception& e) {  // UndefinedQuantity, InputError (support not closed), limits
        note += (note.empty() ? "" : "; ") + what + ": " + e.what();
      }
    };
    attempt("constants", [&] {
      olc::detail::require_segment_length(instance.data, std::max(p.h, p.n));
      check_support_closed(mdp, instance.data, p.h);
      auto olc_result = open_loop_consistency(mdp, instance.data, p.h, {true, max_chunks});
      values[0] = olc_result.weak_eps, values[1] = olc_result.strong_eps;
      values[2] = local_variability(mdp, instance.data, p.h, optimal.V).theta;
      values[3] = global_variability(mdp, instance.data, p.h, optimal.V, max_chunks).theta;
      values[4] = data_suboptimality(mdp, instance.data, p.n, optimal.V, optimal.Q).delta;
    });
    values[5] = expected(optimal.V);
    attempt("algorithms", [&] {
      Limits limits;
      limits.max_chunks = max_chunks;
      auto results = run_algorithms(mdp, instance.data, p, limits.max_prefix_nodes());
      for (std::size_t k = 0; k < results.size(); ++k) {
        const auto& r = results[k];
        if (r.not_evaluated) {
          note += (note.empty() ? "" : "; ") + std::string(algorithm_name(r.algorithm)) + ": " + *r.not_evaluated;
          continue;
        }
        values[6 + 3 * k] = expected(r.fixed_point.V);
        values[7 + 3 * k] = expected(r.executed.lo);
        values[8 + 3 * k] = expected(r.executed.hi);
        auto other = [&](const std::string& option, const std::vector<Rational>& nominal,
                         const ExecutedValue<Rational>& executed) {
          const Rational lo = expected(executed.lo), hi = expected(executed.hi);
          note += (note.empty() ? "" : "; ") + std::string(algorithm_name(r.algorithm)) + " with " + option +
                  ": nominal " + detail::csv_exact(expected(nominal)) + ", true " +
                  (lo == hi ? detail::csv_exact(lo) : "[" + detail::csv_exact(lo) + ", " + detail::csv_exact(hi) + "]");
        };
        if (r.other_quantile_tie)
          other(std::string("--quantile-tie ") +
                    quantile_tie_name(tie == QuantileTie::lower ? QuantileTie::upper : QuantileTie::lower),
                r.other_quantile_tie->fixed_point.V, r.other_quantile_tie->executed);
        if (r.other_uncovered)
          other(std::string("--uncovered ") + completion_name(r.other_uncovered_completion), r.fixed_point.V,
                *r.other_uncovered);
      }
    });
    for (std::size_t i = 0; i < axes.size(); ++i) csv << (i ? "," : "") << at(i);
    for (const auto& v : values)
      csv << "," << (v ? detail::csv_exact(*v) : "") << "," << (v ? detail::csv_decimal(*v) : "");
    std::string quoted = note;
    for (auto& c : quoted)
      if (c == '"') c = '\'';
    csv << ",\"" << shortened(quoted, 1000) << "\"\n";
    ++out.rows;
  }
  out.csv = csv.str();
  return out;
}

// The plot: each algorithm's expected true value (lower end) and V* against
// the first parameter given more than one value, the others at their first.
inline std::string algorithm_sweep_script(const CsvTable& table, const std::vector<AlgorithmSweepAxis>& axes,
                                          const std::string& base) {
  std::string x = "h";
  for (const auto& a : axes)
    if (a.values.size() > 1) {
      x = a.name;
      break;
    }
  const int x_column = table.column(x);
  std::vector<std::pair<std::string, std::string>> fixed;  // the other varied axes at their first value
  for (const auto& a : axes)
    if (a.name != x) fixed.push_back({a.name, a.values.front()});
  std::vector<std::string> curves{"V_star"};
  for (Algorithm a : all_algorithms) curves.push_back(algorithm_name(a) + std::string("_true_lo"));
  std::string data, plot;
  const char* colours[] = {"#000000", "#1f77b4", "#d62728", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b"};
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const int column = table.column(curves[c] + "_decimal");
    std::string rows;
    for (const auto& row : table.rows) {
      bool keep = true;
      for (const auto& [name, value] : fixed) keep = keep && row[static_cast<std::size_t>(table.column(name))] == value;
      const auto& y = row[static_cast<std::size_t>(column)];
      if (keep && !y.empty()) rows += row[static_cast<std::size_t>(x_column)] + " " + y + "\n";
    }
    if (rows.empty()) continue;
    const std::string block = "$c" + std::to_string(c);
    data += block + " << EOD\n" + rows + "EOD\n";
    const std::string title = c == 0 ? "V* (closed-loop optimum)" : curves[c].substr(0, curves[c].size() - 8);
    // Curves that coincide would hide each other: later ones are drawn thinner and dashed.
    plot += std::string(plot.empty() ? "plot " : ", ") + block + " using 1:2 with linespoints lw " +
            std::to_string(c == 0 ? 3 : 2) + " dt " + std::to_string(c == 0 ? 2 : 1 + (c + 1) % 4) + " pt " +
            std::to_string(c + 4) + " lc rgb '" + colours[c] + "' title '" + title + "'";
  }
  if (plot.empty()) throw std::runtime_error("nothing to plot: no point has a computed true value");
  std::string body = data;
  std::string others;
  for (const auto& [name, value] : fixed) others += (others.empty() ? "" : ", ") + name + " = " + value;
  body += "set title 'true value of each algorithm, expected under P_D(s_t) (" + others + ")'\n";
  body += "set xlabel '" + x + "'\nset ylabel 'value'\nset key outside right top box\nset grid\n";
  return "set terminal svg size 960,640 dynamic noenhanced font 'Sans,12' background rgb 'white'\nset output '" + base +
         ".svg'\n" + body + plot +
         "\nset terminal pngcairo size 960,640 noenhanced font 'Sans,10' background rgb 'white'\nset output '" + base +
         ".png'\nreplot\nunset output\n";
}

// olc_sweep --instance: the CSV to `output` (standard output if empty) and,
// with `plot`, <output without .csv>.svg/.png/.gp. Returns the rows written.
inline AlgorithmSweepResult run_algorithm_sweep(const std::string& file, const std::vector<std::string>& vary,
                                                const std::string& output, bool plot, std::uint64_t max_rows,
                                                QuantileTie tie = QuantileTie::lower,
                                                Completion uncovered = Completion::chunk) {
  std::vector<AlgorithmSweepAxis> axes;
  for (const auto& v : vary) {
    auto axis = parse_algorithm_axis(v);
    for (const auto& a : axes)
      if (a.name == axis.name) throw AlgorithmSweepUsage("--vary names " + axis.name + " twice");
    axes.push_back(std::move(axis));
  }
  if (plot && output.empty()) throw AlgorithmSweepUsage("--plot needs -o FILE.csv (the plot goes beside it)");
  const auto instance = [&] {
    try {
      return read_instance_file(file);
    } catch (const IoError&) {
      throw;  // names its file already
    } catch (const InputError& e) {
      throw InputError(file + ": " + e.path, e.what());
    }
  }();
  auto result = algorithm_sweep(instance, axes, max_rows, Limits{}.max_chunks, tie, uncovered);
  if (output.empty()) {
    std::cout << result.csv;
  } else {
    std::ofstream out(output);
    out << result.csv;
    if (!out.flush()) throw IoError(output, "cannot write " + output);
  }
  if (plot) {
    const std::string base =
        output.size() > 4 && output.substr(output.size() - 4) == ".csv" ? output.substr(0, output.size() - 4) : output;
    const std::string script = base + ".gp";
    {
      std::ofstream out(script);
      out << "# olc_sweep --instance " << file << " (run: gnuplot " << script << ")\n"
          << algorithm_sweep_script(parse_csv(result.csv), axes, base);
      if (!out.flush()) throw IoError(script, "cannot write " + script);
    }
    std::string program = "gnuplot", argument = script;
    std::vector<char*> argv{program.data(), argument.data(), nullptr};
    pid_t pid = 0;
    if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("cannot run gnuplot (install the Debian package gnuplot-nox)");
    int status = 0;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error("gnuplot failed on " + script);
  }
  return result;
}

}  // namespace olc::reports
