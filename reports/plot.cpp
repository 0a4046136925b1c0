#include "reports/plot.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

extern char** environ;

namespace olc::reports {

namespace {

std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  double x = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(x)) return std::nullopt;
  return x;
}

// A gnuplot string literal (double quotes; backslash and quote escaped, line breaks as \n).
std::string literal(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";  // a line break in a title
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string fmt(double x) {
  std::ostringstream out;
  out.precision(12);
  out << x;
  return out.str();
}

// The column holding a number for `name`: <name>_decimal for rationals.
int numeric_column(const CsvTable& table, const std::string& name) {
  int decimal = table.column(name + "_decimal");
  return decimal >= 0 ? decimal : table.column(name);
}

std::string description(const Sweep& sweep, const std::string& name) {
  for (const auto& c : row_columns(sweep))
    if (c.name == name) return c.description.empty() ? name : name + ": " + c.description;
  return name;
}

std::string terminals(const std::string& base, const std::string& body) {
  std::string out;
  out += "set terminal svg size 960,640 dynamic noenhanced font 'Sans,12' background rgb 'white'\n";
  out += "set output " + literal(base + ".svg") + "\n" + body;
  out += "set terminal pngcairo size 960,640 noenhanced font 'Sans,10' background rgb 'white'\n";
  out += "set output " + literal(base + ".png") + "\nreplot\nunset output\n";
  return out;
}

// One series' values of the other varied parameters, in column order.
using Settings = std::vector<std::pair<std::string, std::string>>;

// The key entry of a group of series with identical data: "h=2 or 3,
// gamma=1/2 (2 coinciding curves)" when the group is every combination of
// the values it shows, else each member's settings in turn.
std::string group_name(const std::vector<Settings>& members) {
  auto join = [](const Settings& settings) {
    std::string out;
    for (const auto& [name, value] : settings) out += (out.empty() ? "" : ", ") + name + "=" + value;
    return out;
  };
  if (members.size() == 1) return join(members.front());
  std::size_t combinations = 1;
  std::string compact;
  for (std::size_t k = 0; k < members.front().size(); ++k) {
    std::vector<std::string> values;
    for (const auto& m : members)
      if (std::find(values.begin(), values.end(), m[k].second) == values.end()) values.push_back(m[k].second);
    combinations *= values.size();
    compact += (compact.empty() ? "" : ", ") + members.front()[k].first + "=";
    for (std::size_t v = 0; v < values.size(); ++v) compact += (v == 0 ? "" : " or ") + values[v];
  }
  const std::string count = " (" + std::to_string(members.size()) + " coinciding curves)";
  if (combinations == members.size()) return compact + count;
  std::string each;
  for (const auto& m : members) each += (each.empty() ? "" : "; ") + join(m);
  return each + count;
}

// Distinct colours (no black or grey: those are the key's neutral samples) and
// marker types, so that series stay apart where they come close.
std::string series_colour(std::size_t i) {
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                  "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
  return colours[i % std::size(colours)];
}
int series_point_type(std::size_t i) {
  static const int types[] = {7, 5, 9, 11, 13, 15, 6, 4, 8, 10, 12, 14, 1, 2, 3};
  return types[i % std::size(types)];
}

std::string tightness_script(const Sweep& sweep, const CsvTable& table, const std::string& base,
                             const std::string& x_name) {
  const int x = numeric_column(table, x_name), bound = table.column("bound_decimal"),
            actual = table.column("actual_decimal"), target = table.column("target_decimal");
  if (x < 0) throw std::runtime_error("plot: the CSV has no column '" + x_name + "'");
  if (bound < 0 || actual < 0) throw std::runtime_error("plot: the CSV has no bound/actual columns");
  // Series: the other parameters that vary across the table.
  bool x_is_parameter = false;
  for (const auto& p : sweep.parameters) x_is_parameter = x_is_parameter || p.name == x_name;
  std::vector<int> keys;
  for (const auto& p : sweep.parameters) {
    if (p.name == x_name || (!x_is_parameter && p.name == sweep.x_parameter)) continue;
    int col = table.column(p.name);
    if (col < 0) continue;
    std::set<std::string> values;
    for (const auto& row : table.rows) values.insert(row[static_cast<std::size_t>(col)]);
    if (values.size() > 1) keys.push_back(col);
  }
  struct Point3 {
    double x, bound, target, actual;
  };
  std::map<std::string, std::vector<Point3>> series;
  std::map<std::string, Settings> series_settings;
  std::vector<std::string> order;
  for (const auto& row : table.rows) {
    auto xv = number(row[static_cast<std::size_t>(x)]), bv = number(row[static_cast<std::size_t>(bound)]),
         av = number(row[static_cast<std::size_t>(actual)]);
    if (!xv || !bv || !av) continue;
    auto tv = target >= 0 ? number(row[static_cast<std::size_t>(target)]) : bv;
    std::string key;
    Settings settings;
    for (int col : keys) {
      settings.push_back({table.header[static_cast<std::size_t>(col)], row[static_cast<std::size_t>(col)]});
      key += (key.empty() ? "" : ", ") + settings.back().first + "=" + settings.back().second;
    }
    if (!series.count(key)) {
      order.push_back(key);
      series_settings[key] = settings;
    }
    series[key].push_back({*xv, *bv, tv.value_or(*bv), *av});
  }
  if (series.empty()) throw std::runtime_error("plot: no row of " + sweep.label + " has bound and actual");
  std::string body;
  body += "set xlabel " + literal(description(sweep, x_name)) + "\n";
  body += "set ylabel " + literal(sweep.actual_text + "  (" + sweep.label + ")") + "\n";
  body += "set grid\nset offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05\n";
  // Series whose data are identical would hide each other: each group of
  // identical series is drawn once, its key entry naming every member.
  std::vector<std::string> blocks;  // the data rows of each group
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < order.size(); ++i) {
    auto& points = series[order[i]];
    std::sort(points.begin(), points.end(), [](const Point3& a, const Point3& b) { return a.x < b.x; });
    std::string rows;
    for (const auto& p : points)
      rows += fmt(p.x) + " " + fmt(p.bound) + " " + fmt(p.target) + " " + fmt(p.actual) + "\n";
    auto same = std::find(blocks.begin(), blocks.end(), rows);
    if (same != blocks.end()) {
      groups[static_cast<std::size_t>(same - blocks.begin())].push_back(i);
    } else {
      blocks.push_back(rows);
      groups.push_back({i});
    }
  }
  std::string data, plot = "plot ";
  std::vector<std::string> names;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::string block = "$s" + std::to_string(g);
    data += block + " << EOD\n" + blocks[g] + "EOD\n";
    const std::string style = " lc rgb '" + series_colour(g) + "'";
    const std::string marker = " pt " + std::to_string(series_point_type(g)) + " ps 1";
    std::vector<Settings> members;
    for (std::size_t i : groups[g]) members.push_back(series_settings[order[i]]);
    std::string name = order[groups[g].front()].empty() ? std::string("bound and actual") : group_name(members);
    // The key's sample is the bound's line with the actual's marker, both in the series' colour.
    names.push_back(name);
    plot += "NaN with linespoints lw 2" + marker + style + " title " + literal(name) + ", ";
    plot += block + " using 1:2 with lines lw 2" + style + " notitle, ";
    if (sweep.has_target) plot += block + " using 1:3 with lines dt 2 lw 1" + style + " notitle, ";
    plot += block + " using 1:4 with points" + marker + style + " notitle, ";
  }
  if (sweep.has_target) plot += "NaN with lines dt 2 lw 1 lc rgb '#555555' title 'target (dashed, see below)', ";
  plot.resize(plot.size() - 2);
  plot += "\n";
  // The caption, under the graph, says what each style is and, for a target,
  // what the dashed line is; long key entries (coinciding curves) go under the
  // graph too, leaving it its width (the margin keeps the x label clear).
  std::string caption = "line: bound; marker: actual; each in its series' colour";
  if (sweep.has_target) caption += "\ndashed line: target = " + sweep.target_text;
  const int caption_lines = sweep.has_target ? 2 : 1;
  body += "set title " + literal(sweep.label + ": " + sweep.title) + "\n";
  std::size_t longest = 0;
  for (const auto& name : names) longest = std::max(longest, name.size());
  const std::size_t entries = names.size() + (sweep.has_target ? 1 : 0);
  const bool key_below = longest > 55;
  body += key_below ? "set key below box maxcols 1\nset bmargin " + std::to_string(entries + 6 + caption_lines) + "\n"
                    : "set key outside right top box width 1\nset bmargin " + std::to_string(4 + caption_lines) + "\n";
  // Bottom right, clear of a long y label; above a key under the graph (a key row is about 0.03 of the height).
  const double caption_y = 0.02 + 0.025 * (caption_lines - 1) + (key_below ? 0.03 * (entries + 1) : 0.0);
  body += "set label 101 " + literal(caption) + " at screen 0.99, screen " + fmt(caption_y) + " right\n";
  return terminals(base, data + body + plot);
}

std::string bound_script(const Sweep& sweep, const CsvTable& table, const std::string& base) {
  const int bound = table.column("bound_decimal"), actual = table.column("actual_decimal"),
            scope = table.column("in_scope"), holds = table.column("holds");
  if (bound < 0 || actual < 0) throw std::runtime_error("plot: the CSV has no bound/actual columns");
  struct Pair {
    double bound, actual;
  };
  std::vector<Pair> ok, bad, out_of_scope;
  double lo = 0, hi = 0, min_positive = INFINITY;
  int count = 0;
  for (const auto& row : table.rows) {
    auto bv = number(row[static_cast<std::size_t>(bound)]), av = number(row[static_cast<std::size_t>(actual)]);
    if (!bv || !av) continue;
    lo = std::min({lo, *bv, *av});
    hi = std::max({hi, *bv, *av});
    for (double v : {*bv, *av})
      if (v > 0) min_positive = std::min(min_positive, v);
    ++count;
    if (scope >= 0 && row[static_cast<std::size_t>(scope)] == "0")
      out_of_scope.push_back({*bv, *av});
    else if (holds >= 0 && row[static_cast<std::size_t>(holds)] == "0")
      bad.push_back({*bv, *av});
    else
      ok.push_back({*bv, *av});
  }
  if (count == 0) throw std::runtime_error("plot: no row of " + sweep.label + " has bound and actual");
  // A log scale where the values span more than two orders of magnitude and
  // none is negative; zeros cannot be placed on it and are drawn on the axis's
  // lower edge (the axis label says how many).
  const bool log_scale = lo >= 0 && std::isfinite(min_positive) && hi / min_positive > 100;
  double range_lo = 0, range_hi = 0, edge = 0, diagonal_lo = 0;
  if (log_scale) {
    // Zeros go half a decade below the decade under the smallest positive value,
    // on a dotted line with a tick "0", apart from every drawn decade.
    const double floor_decade = std::floor(std::log10(min_positive)), log_hi = std::log10(hi);
    edge = std::pow(10.0, floor_decade - 0.5);
    range_lo = std::pow(10.0, floor_decade - 0.7);
    diagonal_lo = std::pow(10.0, floor_decade - 0.25);
    range_hi = std::pow(10.0, log_hi + (log_hi - floor_decade) * 0.04);
  } else {
    if (hi <= lo) hi = lo + 1;
    const double pad = (hi - lo) * 0.04;
    range_lo = lo - pad;
    range_hi = hi + pad;
  }
  int zero_bounds = 0, zero_actuals = 0;
  auto placed = [&](double v, int& zeros) {
    if (!log_scale || v > 0) return v;
    ++zeros;
    return edge;
  };
  // On log axes the diagonal starts above the zero lines, so that it meets no zero.
  std::string data, body,
      plot = log_scale ? "plot sample [x=" + fmt(diagonal_lo) + ":" + fmt(range_hi) + "] x" : std::string("plot x");
  plot += " with lines dt 2 lc rgb 'black' title 'actual = bound (dashed)'";
  auto block = [&](const std::string& name, const std::vector<Pair>& pairs, const std::string& style,
                   const std::string& title) {
    if (pairs.empty()) return;
    data += name + " << EOD\n";
    for (const auto& p : pairs)
      data += fmt(placed(p.bound, zero_bounds)) + " " + fmt(placed(p.actual, zero_actuals)) + "\n";
    data += "EOD\n";
    plot += ", " + name + " using 1:2 with points " + style + " title " + literal(title);
  };
  const std::string relation = sweep.relation == Relation::lower ? "actual >= bound" : "actual <= bound";
  block("$ok", ok, "pt 7 ps 0.8 lc rgb '#1f77b4'", "instances (" + relation + ")");
  block("$bad", bad, "pt 9 ps 1.2 lc rgb '#d62728'", "violations");
  block("$out", out_of_scope, "pt 2 ps 0.8 lc rgb '#999999'", "out of scope");
  auto scale_note = [&](int zeros) {
    if (!log_scale) return std::string();
    std::string note = "\n[log scale";
    if (zeros > 0)
      note += "; " + std::to_string(zeros) + " zero value" + (zeros > 1 ? "s" : "") + " drawn at the tick 0";
    return note + "]";
  };
  body +=
      "set title " + literal(sweep.label + ": " + sweep.title + " (" + std::to_string(count) + " instances)") + "\n";
  body += "set xlabel " + literal("bound: " + sweep.bound_text + "  (" + sweep.label + ")" + scale_note(zero_bounds)) +
          "\n";
  body += "set ylabel " + literal("actual: " + sweep.actual_text + scale_note(zero_actuals)) + "\n";
  if (log_scale) {
    body += "set logscale xy\nset format xy '%g'\n";
    if (zero_bounds > 0)
      body += "set xtics add (\"0\" " + fmt(edge) + ")\nset arrow from " + fmt(edge) + ", graph 0 to " + fmt(edge) +
              ", graph 1 nohead dt 3 lc rgb '#777777'\n";
    if (zero_actuals > 0)
      body += "set ytics add (\"0\" " + fmt(edge) + ")\nset arrow from graph 0, first " + fmt(edge) +
              " to graph 1, first " + fmt(edge) + " nohead dt 3 lc rgb '#777777'\n";
  }
  // The key goes where no point can be: above the diagonal for upper bounds, below it for lower ones.
  body += std::string("set key ") + (sweep.relation == Relation::lower ? "right bottom" : "left top") +
          " box opaque\nset grid\nset size ratio -1\n";
  body += "set xrange [" + fmt(range_lo) + ":" + fmt(range_hi) + "]\nset yrange [" + fmt(range_lo) + ":" +
          fmt(range_hi) + "]\n";
  return terminals(base, data + body + plot + "\n");
}

}  // namespace

std::string plot_script(const Sweep& sweep, const CsvTable& table, const std::string& base, const std::string& x_axis) {
  if (sweep.kind == Kind::bound) return bound_script(sweep, table, base);
  std::string x = !x_axis.empty() ? x_axis : !sweep.x_axis.empty() ? sweep.x_axis : sweep.parameters.front().name;
  return tightness_script(sweep, table, base, x);
}

PlotFiles plot_sweep(const Sweep& sweep, const CsvTable& table, const std::string& base, const std::string& x_axis) {
  PlotFiles files{base + ".gp", base + ".svg", base + ".png"};
  {
    std::ofstream out(files.script);
    if (!out) throw std::runtime_error("cannot write " + files.script);
    out << "# " << sweep.label << " (generated by olc_sweep --plot; run: gnuplot " << files.script << ")\n"
        << plot_script(sweep, table, base, x_axis);
    if (!out.flush()) throw std::runtime_error("cannot write " + files.script);
  }
  std::string program = "gnuplot";
  std::vector<char*> argv{program.data(), files.script.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot run gnuplot (install the Debian package gnuplot-nox)");
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("gnuplot failed on " + files.script);
  return files;
}

}  // namespace olc::reports
