// Sweeps: bound versus actual, one row per point, for every result of the
// paper by label. A tightness sweep evaluates a construction over a
// parameter grid; a bound sweep evaluates N seeded random instances that meet
// the result's hypotheses, each hypothesis constant computed by the kernel on
// the instance. Everything is exact (Rational): "bound", "actual" and "ratio"
// are written as "p/q" with a decimal column beside each.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "mdp/random_instances.hpp"
#include "mdp/scalar.hpp"

namespace olc::reports {

enum class Kind { tightness, bound };

// What the statement claims of each row: actual == target (tightness; target
// is the closed form the construction attains, "bound" unless a sigma term is
// subtracted), actual <= bound, or actual >= bound.
enum class Relation { equal, upper, lower };

enum class ColumnType { integer, rational, text, flag };

struct ColumnSpec {
  std::string name;
  ColumnType type = ColumnType::rational;
  std::string description;
  bool must_hold = false;  // flag columns only: part of the statement, ANDed into "holds"
};

// One cell. Rationals are written as "p/q" plus a "<name>_decimal" column.
using Cell = std::variant<std::monostate, long long, Rational, std::string, bool>;
using Cells = std::map<std::string, Cell>;

// A parameter of a tightness sweep (integers are Rationals with denominator 1).
struct Parameter {
  std::string name;
  bool integer = false;
  std::string description;
  std::string default_values;  // grid text, e.g. "2,3,5" or "0:1/2:1/10"
};

using Point = std::map<std::string, Rational>;

// Thrown by a sweep for a point outside the result's range (exit status 2 in olc_sweep).
struct SweepError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Sweep {
  std::string label;      // the paper's label, e.g. "thm:bcvbiastight"
  std::string title;      // a few words
  std::string statement;  // Markdown: what each row checks
  Kind kind = Kind::tightness;
  Relation relation = Relation::equal;
  std::string actual_text;            // the quantity "actual" is, for axis labels
  std::string bound_text;             // the closed form "bound" is
  std::string target_text;            // tightness with a target column: what it is
  std::vector<Parameter> parameters;  // tightness sweeps
  std::vector<ColumnSpec> columns;    // hypothesis constants and other columns, after the parameters
  bool has_target = false;
  std::string x_axis;       // tightness: the column plotted on the x-axis
  std::string x_parameter;  // the parameter x_axis stands for when it is a computed column (eps <- delta)
  std::string notes;        // Markdown shown in the index (errata, scope)
  // tightness: "" if the point is in the result's range, else why not.
  std::function<std::string(const Point&)> check_point;
  std::function<Cells(const Point&)> evaluate;
  // bound: one random instance per seed.
  std::function<Cells(std::uint64_t seed, const random::RandomInstanceOptions&)> evaluate_random;
  random::RandomInstanceOptions random_options;
  int default_count = 20;
  std::uint64_t default_seed = 1;
};

// Every sweep, in the order of the paper (all of them make up the default set
// that `olc_sweep --all` runs; a result joins once its pieces have landed).
const std::vector<Sweep>& registry();
const Sweep* find_sweep(const std::string& label);

// "name=lo:hi:step" (inclusive, exact rationals), "name=v1,v2,..." or "name=v".
struct GridAxis {
  std::string name;
  std::vector<Rational> values;
};
GridAxis parse_grid_axis(const std::string& text);  // throws SweepError
// The cartesian product (in the sweep's parameter order) of the given axes,
// the defaults filling the parameters not given. Throws SweepError for an
// unknown parameter, a non-integer value of an integer one, or a point outside
// the result's range.
std::vector<Point> grid_points(const Sweep& sweep, const std::vector<GridAxis>& axes);

// The full column list of a sweep's CSV (rational columns expand to two).
std::vector<ColumnSpec> row_columns(const Sweep& sweep);
std::vector<std::string> csv_header(const Sweep& sweep);

// Fills ratio, holds and the standard columns, and renders one CSV line.
struct RowResult {
  Cells cells;
  bool in_scope = true;
  std::optional<bool> holds;      // empty when out of scope
  std::optional<Rational> ratio;  // empty when bound is 0
};
RowResult finish_row(const Sweep& sweep, Cells cells);
std::string csv_line(const Sweep& sweep, const RowResult& row);

struct Summary {
  int rows = 0, in_scope = 0, violations = 0, errors = 0;
  // Rows stopped by a limit (out of memory, the chunk limit): neither failed
  // nor in scope, their note "limit: ..."; first_limit: the first such row
  // ("seed 7: out of memory", "h=3, gamma=1/2: ...").
  int limits = 0;
  std::string first_limit;
  std::optional<Rational> max_ratio, min_ratio;
  bool interrupted = false;
};

// The plan for one run: a grid (tightness) or seeds (bound).
struct Plan {
  std::vector<GridAxis> grid;
  int count = -1;  // bound sweeps: number of instances (-1: the default)
  std::optional<std::uint64_t> seed;
  std::optional<random::RandomInstanceOptions> random_options;
};

// Runs the sweep: `emit` receives each CSV line (header first) as soon as the
// row is computed; `progress(done, total)` after each row; stops early (and
// marks the summary interrupted) when *cancel becomes true. A row whose
// evaluation throws is written with its note: "limit: ..." for
// std::bad_alloc and ChunkLimitError (in_scope and holds left empty, counted
// in Summary::limits), "error: ..." for any other exception (a failed row,
// counted in Summary::errors). Throws SweepError if a seed would pass 2^63 - 1.
Summary run_sweep(const Sweep& sweep, const Plan& plan, const std::function<void(const std::string&)>& emit,
                  const std::function<void(int, int)>& progress = {}, const std::atomic<bool>* cancel = nullptr);

// Text helpers shared with plots and tests.
std::string decimal_text(const Rational& x);
std::string file_stem(const std::string& label);  // "thm:bcvbias" -> "thm_bcvbias"

// CSV reading (RFC 4180 quoting), for plots and tests.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  // -1 if absent
};
CsvTable parse_csv(const std::string& text);  // throws std::runtime_error on a malformed table
CsvTable read_csv(const std::string& path);

// Registration (one function per group of results, in reports/sweeps_*.cpp).
namespace detail {
void add_bias_sweeps(std::vector<Sweep>& out);
void add_suboptimality_sweeps(std::vector<Sweep>& out);
void add_closed_loop_sweeps(std::vector<Sweep>& out);
void add_lemma_sweeps(std::vector<Sweep>& out);
}  // namespace detail

}  // namespace olc::reports
