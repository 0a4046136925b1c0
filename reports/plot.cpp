#include "reports/plot.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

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

// A gnuplot string literal (double quotes; backslash and quote escaped).
std::string literal(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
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
  std::vector<std::string> order;
  for (const auto& row : table.rows) {
    auto xv = number(row[static_cast<std::size_t>(x)]), bv = number(row[static_cast<std::size_t>(bound)]),
         av = number(row[static_cast<std::size_t>(actual)]);
    if (!xv || !bv || !av) continue;
    auto tv = target >= 0 ? number(row[static_cast<std::size_t>(target)]) : bv;
    std::string key;
    for (int col : keys)
      key += (key.empty() ? "" : ", ") + table.header[static_cast<std::size_t>(col)] + "=" +
             row[static_cast<std::size_t>(col)];
    if (!series.count(key)) order.push_back(key);
    series[key].push_back({*xv, *bv, tv.value_or(*bv), *av});
  }
  if (series.empty()) throw std::runtime_error("plot: no row of " + sweep.label + " has bound and actual");
  std::string body;
  body += "set title " + literal(sweep.label + ": " + sweep.title) + "\n";
  body += "set xlabel " + literal(description(sweep, x_name)) + "\n";
  body += "set ylabel " + literal(sweep.actual_text + "  (" + sweep.label + ")") + "\n";
  body += "set key outside right top box\nset grid\nset offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05\n";
  std::string data, plot = "plot ";
  for (std::size_t i = 0; i < order.size(); ++i) {
    auto& points = series[order[i]];
    std::sort(points.begin(), points.end(), [](const Point3& a, const Point3& b) { return a.x < b.x; });
    const std::string block = "$s" + std::to_string(i);
    data += block + " << EOD\n";
    for (const auto& p : points)
      data += fmt(p.x) + " " + fmt(p.bound) + " " + fmt(p.target) + " " + fmt(p.actual) + "\n";
    data += "EOD\n";
    const std::string colour = " lc " + std::to_string(i % 8 + 1);
    const std::string name = order[i].empty() ? std::string("bound") : "bound, " + order[i];
    plot += block + " using 1:2 with lines lw 2" + colour + " title " + literal(name) + ", ";
    if (sweep.has_target) plot += block + " using 1:3 with lines dt 2" + colour + " notitle, ";
    plot += block + " using 1:4 with points pt 7 ps 0.9" + colour + " notitle, ";
  }
  if (sweep.has_target) plot += "NaN with lines dt 2 lc rgb 'black' title 'target (dashed)', ";
  plot += "NaN with points pt 7 lc rgb 'black' title 'actual (points)'\n";
  return terminals(base, data + body + plot);
}

std::string bound_script(const Sweep& sweep, const CsvTable& table, const std::string& base) {
  const int bound = table.column("bound_decimal"), actual = table.column("actual_decimal"),
            scope = table.column("in_scope"), holds = table.column("holds");
  if (bound < 0 || actual < 0) throw std::runtime_error("plot: the CSV has no bound/actual columns");
  std::string ok, bad, out_of_scope;
  double lo = 0, hi = 0;
  int count = 0;
  for (const auto& row : table.rows) {
    auto bv = number(row[static_cast<std::size_t>(bound)]), av = number(row[static_cast<std::size_t>(actual)]);
    if (!bv || !av) continue;
    lo = std::min({lo, *bv, *av});
    hi = std::max({hi, *bv, *av});
    ++count;
    std::string line = fmt(*bv) + " " + fmt(*av) + "\n";
    if (scope >= 0 && row[static_cast<std::size_t>(scope)] == "0")
      out_of_scope += line;
    else if (holds >= 0 && row[static_cast<std::size_t>(holds)] == "0")
      bad += line;
    else
      ok += line;
  }
  if (count == 0) throw std::runtime_error("plot: no row of " + sweep.label + " has bound and actual");
  if (hi <= lo) hi = lo + 1;
  const double pad = (hi - lo) * 0.04;
  std::string data, body, plot = "plot x with lines dt 2 lc rgb 'black' title 'actual = bound'";
  auto block = [&](const std::string& name, const std::string& rows, const std::string& style,
                   const std::string& title) {
    if (rows.empty()) return;
    data += name + " << EOD\n" + rows + "EOD\n";
    plot += ", " + name + " using 1:2 with points " + style + " title " + literal(title);
  };
  const std::string relation = sweep.relation == Relation::lower ? "actual >= bound" : "actual <= bound";
  block("$ok", ok, "pt 7 ps 0.8 lc rgb '#1f77b4'", "instances (" + relation + ")");
  block("$bad", bad, "pt 9 ps 1.2 lc rgb '#d62728'", "violations");
  block("$out", out_of_scope, "pt 2 ps 0.8 lc rgb '#999999'", "out of scope");
  body +=
      "set title " + literal(sweep.label + ": " + sweep.title + " (" + std::to_string(count) + " instances)") + "\n";
  body += "set xlabel " + literal("bound: " + sweep.bound_text + "  (" + sweep.label + ")") + "\n";
  body += "set ylabel " + literal("actual: " + sweep.actual_text) + "\n";
  // The key goes where no point can be: above the diagonal for upper bounds, below it for lower ones.
  body += std::string("set key ") + (sweep.relation == Relation::lower ? "right bottom" : "left top") +
          " box opaque\nset grid\nset size ratio -1\n";
  body += "set xrange [" + fmt(lo - pad) + ":" + fmt(hi + pad) + "]\nset yrange [" + fmt(lo - pad) + ":" +
          fmt(hi + pad) + "]\n";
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
