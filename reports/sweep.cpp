#include "reports/sweep.hpp"

#include <cstdio>
#include <fstream>
#include <limits>
#include <new>
#include <sstream>

#include "mdp/chunk_limit.hpp"
#include "mdp/chunk_tree.hpp"
#include "mdp/run_control.hpp"

namespace olc::reports {

const std::vector<Sweep>& registry() {
  static const std::vector<Sweep> sweeps = [] {
    std::vector<Sweep> out;
    detail::add_bias_sweeps(out);
    detail::add_suboptimality_sweeps(out);
    detail::add_closed_loop_sweeps(out);
    detail::add_lemma_sweeps(out);
    return out;
  }();
  return sweeps;
}

const Sweep* find_sweep(const std::string& label) {
  for (const auto& s : registry())
    if (s.label == label) return &s;
  return nullptr;
}

std::string file_stem(const std::string& label) {
  std::string out = label;
  for (char& c : out)
    if (c == ':' || c == '-') c = '_';
  return out;
}

std::string decimal_text(const Rational& x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.12g", to_double(x));
  return buffer;
}

namespace {

Rational parse_value(const std::string& text, const std::string& what) {
  auto q = parse_rational(text);
  if (!q) throw SweepError(what + ": '" + text + "' is not a number (write 3, -2/7 or 0.25)");
  return *q;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::string current;
  for (char c : text) {
    if (c == separator) {
      out.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  out.push_back(current);
  return out;
}

std::string quote(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

GridAxis parse_grid_axis(const std::string& text) {
  auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw SweepError("--grid '" + text + "': expected name=lo:hi:step, name=v1,v2,... or name=v");
  GridAxis axis;
  axis.name = text.substr(0, eq);
  const std::string spec = text.substr(eq + 1), what = "--grid " + axis.name;
  auto range = split(spec, ':');
  if (range.size() == 3) {
    Rational lo = parse_value(range[0], what), hi = parse_value(range[1], what), step = parse_value(range[2], what);
    if (step <= 0) throw SweepError(what + ": the step must be positive");
    if (hi < lo) throw SweepError(what + ": lo " + range[0] + " is above hi " + range[1]);
    if ((hi - lo) / step > 100000) throw SweepError(what + ": more than 100000 values");
    for (Rational v = lo; v <= hi; v += step) axis.values.push_back(v);
  } else if (range.size() == 1) {
    for (const auto& v : split(spec, ',')) axis.values.push_back(parse_value(v, what));
  } else {
    throw SweepError(what + ": '" + spec + "' is neither lo:hi:step nor a list v1,v2,...");
  }
  return axis;
}

std::vector<Point> grid_points(const Sweep& sweep, const std::vector<GridAxis>& axes) {
  if (sweep.kind != Kind::tightness) {
    if (!axes.empty())
      throw SweepError(sweep.label + " is a bound checked on random instances: use --random N, not --grid");
    return {};
  }
  std::map<std::string, std::vector<Rational>> given;
  for (const auto& axis : axes) {
    bool known = false;
    for (const auto& p : sweep.parameters) known = known || p.name == axis.name;
    if (!known) {
      std::string names;
      for (const auto& p : sweep.parameters) names += (names.empty() ? "" : ", ") + p.name;
      throw SweepError(sweep.label + " has no parameter '" + axis.name + "' (its parameters: " + names + ")");
    }
    if (given.count(axis.name)) throw SweepError("--grid " + axis.name + " given twice");
    given[axis.name] = axis.values;
  }
  std::vector<std::vector<Rational>> values;
  for (const auto& p : sweep.parameters) {
    auto it = given.find(p.name);
    values.push_back(it != given.end() ? it->second : parse_grid_axis(p.name + "=" + p.default_values).values);
    for (const auto& v : values.back())
      if (p.integer && boost::multiprecision::denominator(v) != 1)
        throw SweepError("--grid " + p.name + ": " + p.name + " takes integers, not " + to_text(v));
  }
  std::vector<Point> points{Point{}};
  for (std::size_t i = 0; i < sweep.parameters.size(); ++i) {
    std::vector<Point> next;
    for (const auto& point : points)
      for (const auto& v : values[i]) {
        Point p = point;
        p[sweep.parameters[i].name] = v;
        next.push_back(std::move(p));
      }
    points = std::move(next);
  }
  if (sweep.check_point)
    for (const auto& point : points) {
      std::string why = sweep.check_point(point);
      if (!why.empty()) {
        std::string at;
        for (const auto& p : sweep.parameters)
          at += (at.empty() ? "" : ", ") + p.name + "=" + to_text(point.at(p.name));
        throw SweepError(sweep.label + " at " + at + ": " + why);
      }
    }
  return points;
}

std::vector<ColumnSpec> row_columns(const Sweep& sweep) {
  std::vector<ColumnSpec> out;
  for (const auto& p : sweep.parameters)
    out.push_back({p.name, p.integer ? ColumnType::integer : ColumnType::rational, p.description});
  for (const auto& c : sweep.columns) out.push_back(c);
  out.push_back({"bound", ColumnType::rational, sweep.bound_text});
  if (sweep.has_target) out.push_back({"target", ColumnType::rational, sweep.target_text});
  out.push_back({"actual", ColumnType::rational, sweep.actual_text});
  out.push_back({"ratio", ColumnType::rational, "actual / bound (empty where bound = 0)"});
  out.push_back({"in_scope", ColumnType::flag, "1 if the instance meets the result's hypotheses"});
  out.push_back({"holds", ColumnType::flag, "1 if the row agrees with the statement (empty out of scope)"});
  out.push_back({"note", ColumnType::text, "errors, intervals, witnesses"});
  return out;
}

std::vector<std::string> csv_header(const Sweep& sweep) {
  std::vector<std::string> out;
  for (const auto& c : row_columns(sweep)) {
    out.push_back(c.name);
    if (c.type == ColumnType::rational) out.push_back(c.name + "_decimal");
  }
  return out;
}

RowResult finish_row(const Sweep& sweep, Cells cells) {
  RowResult row;
  auto rational = [&](const std::string& name) -> const Rational* {
    auto it = cells.find(name);
    return it == cells.end() ? nullptr : std::get_if<Rational>(&it->second);
  };
  if (auto it = cells.find("in_scope"); it != cells.end())
    if (auto b = std::get_if<bool>(&it->second)) row.in_scope = *b;
  const Rational *bound = rational("bound"), *actual = rational("actual");
  const Rational* target = sweep.has_target ? rational("target") : bound;
  if (bound && actual && *bound != 0) row.ratio = *actual / *bound;
  if (row.in_scope) {
    bool holds = bound && actual && target;
    if (holds) {
      switch (sweep.relation) {
        case Relation::equal:
          holds = *actual == *target;
          break;
        case Relation::upper:
          holds = *actual <= *bound;
          break;
        case Relation::lower:
          holds = *actual >= *bound;
          break;
      }
    }
    for (const auto& c : sweep.columns)
      if (c.must_hold) {
        auto it = cells.find(c.name);
        auto b = it == cells.end() ? nullptr : std::get_if<bool>(&it->second);
        holds = holds && b && *b;
      }
    row.holds = holds;
  }
  cells["in_scope"] = row.in_scope;
  if (row.holds) cells["holds"] = *row.holds;
  if (row.ratio) cells["ratio"] = *row.ratio;
  row.cells = std::move(cells);
  return row;
}

std::string csv_line(const Sweep& sweep, const RowResult& row) {
  std::string line;
  bool first = true;
  auto add = [&](const std::string& text) {
    if (!first) line += ',';
    line += quote(text);
    first = false;
  };
  for (const auto& c : row_columns(sweep)) {
    auto it = row.cells.find(c.name);
    const Cell empty;
    const Cell& cell = it == row.cells.end() ? empty : it->second;
    if (c.type == ColumnType::rational) {
      if (auto q = std::get_if<Rational>(&cell)) {
        add(to_text(*q));
        add(decimal_text(*q));
      } else {
        add("");
        add("");
      }
      continue;
    }
    if (auto i = std::get_if<long long>(&cell))
      add(std::to_string(*i));
    else if (auto q = std::get_if<Rational>(&cell))
      add(to_text(*q));
    else if (auto s = std::get_if<std::string>(&cell))
      add(*s);
    else if (auto b = std::get_if<bool>(&cell))
      add(*b ? "1" : "0");
    else
      add("");
  }
  return line + "\n";
}

Summary run_sweep(const Sweep& sweep, const Plan& plan, const std::function<void(const std::string&)>& emit,
                  const std::function<void(int, int)>& progress, const std::atomic<bool>* cancel) {
  Summary summary;
  std::vector<Point> points;
  std::vector<std::uint64_t> seeds;
  if (sweep.kind == Kind::tightness) {
    if (plan.count >= 0 || plan.seed)
      throw SweepError(sweep.label + " is a tightness result: use --grid, not --random/--seed");
    points = grid_points(sweep, plan.grid);
  } else {
    grid_points(sweep, plan.grid);  // rejects a grid
    const int count = plan.count >= 0 ? plan.count : sweep.default_count;
    const std::uint64_t seed = plan.seed.value_or(sweep.default_seed);
    // The CSV's seed column is a signed 64-bit integer: no seed may wrap it.
    const std::uint64_t top = std::numeric_limits<std::int64_t>::max();
    if (seed > top || (count > 0 && static_cast<std::uint64_t>(count - 1) > top - seed))
      throw SweepError("--seed " + std::to_string(seed) + " with " + std::to_string(count) +
                       " instances: the seeds must stay at most " + std::to_string(top));
    for (int i = 0; i < count; ++i) seeds.push_back(seed + static_cast<std::uint64_t>(i));
  }
  const int total = static_cast<int>(sweep.kind == Kind::tightness ? points.size() : seeds.size());
  {
    std::string header;
    for (const auto& name : csv_header(sweep)) header += (header.empty() ? "" : ",") + name;
    emit(header + "\n");
  }
  auto options = plan.random_options.value_or(sweep.random_options);
  for (int i = 0; i < total; ++i) {
    if (cancel && cancel->load()) {
      summary.interrupted = true;
      break;
    }
    Cells cells;
    if (sweep.kind == Kind::tightness)
      for (const auto& [name, value] : points[static_cast<std::size_t>(i)]) {
        bool integer = false;
        for (const auto& p : sweep.parameters) integer = integer || (p.name == name && p.integer);
        if (integer)
          cells[name] = static_cast<long long>(boost::multiprecision::numerator(value));
        else
          cells[name] = value;
      }
    else
      cells["seed"] = static_cast<long long>(seeds[static_cast<std::size_t>(i)]);
    std::optional<std::string> limit;  // why a limit stopped the row
    try {
      Cells computed = sweep.kind == Kind::tightness
                           ? sweep.evaluate(points[static_cast<std::size_t>(i)])
                           : sweep.evaluate_random(seeds[static_cast<std::size_t>(i)], options);
      for (auto& [name, value] : computed) cells[name] = std::move(value);
    } catch (const TimeoutError&) {
      throw;  // --timeout stops the sweep; it is not this row's failure
    } catch (const MemoryLimitError&) {
      throw;  // the process is past --max-memory: the rows after it would be too
    } catch (const std::bad_alloc&) {
      limit = "out of memory";
    } catch (const ChunkLimitError& e) {
      limit = e.what() + chunk_limit_advice(e, "");  // olc_sweep has no chunk-limit option
    } catch (const std::exception& e) {
      // A row that failed to compute decides nothing: out of scope, no verdict.
      cells["note"] = std::string("error: ") + e.what();
      cells.erase("bound");
      cells.erase("actual");
      cells["in_scope"] = false;
      ++summary.errors;
    }
    RowResult row;
    if (limit) {
      // Not a failed row and not a verdict: the instance was never decided.
      cells["note"] = "limit: " + *limit;
      row.cells = std::move(cells);
      row.in_scope = false;
      if (summary.limits++ == 0) {
        std::string at;
        if (sweep.kind == Kind::tightness)
          for (const auto& [name, value] : points[static_cast<std::size_t>(i)])
            at += (at.empty() ? "" : ", ") + name + "=" + to_text(value);
        else
          at = "seed " + std::to_string(seeds[static_cast<std::size_t>(i)]);
        summary.first_limit = at + ": " + *limit;
      }
    } else {
      row = finish_row(sweep, std::move(cells));
    }
    ++summary.rows;
    if (row.in_scope) ++summary.in_scope;
    if (row.holds && !*row.holds) ++summary.violations;
    if (row.in_scope && row.ratio) {
      if (!summary.max_ratio || *row.ratio > *summary.max_ratio) summary.max_ratio = *row.ratio;
      if (!summary.min_ratio || *row.ratio < *summary.min_ratio) summary.min_ratio = *row.ratio;
    }
    emit(csv_line(sweep, row));
    if (progress) progress(i + 1, total);
  }
  return summary;
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, in_field = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"')
          field += '"', ++i;
        else
          quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      if (!field.empty()) throw std::runtime_error("CSV: a quote inside an unquoted field");
      quoted = in_field = true;
    } else if (c == ',') {
      record.push_back(field), field.clear(), in_field = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(field), field.clear();
      records.push_back(std::move(record)), record.clear();
      in_field = false;
    } else {
      field += c, in_field = true;
    }
  }
  if (quoted) throw std::runtime_error("CSV: unterminated quoted field");
  if (in_field || !field.empty()) throw std::runtime_error("CSV: the last record has no line end (truncated?)");
  if (records.empty()) throw std::runtime_error("CSV: no header");
  CsvTable table;
  table.header = std::move(records.front());
  for (std::size_t i = 1; i < records.size(); ++i) {
    if (records[i].size() != table.header.size())
      throw std::runtime_error("CSV: record " + std::to_string(i) + " has " + std::to_string(records[i].size()) +
                               " fields, the header " + std::to_string(table.header.size()));
    table.rows.push_back(std::move(records[i]));
  }
  return table;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_csv(buffer.str());
}

}  // namespace olc::reports
