// The sweeps, plots and index, through the olc_sweep program:
// `olc_sweep --all` runs once (every default sweep) and the suites read its
// files; a small grid, the plots, bad options and Ctrl-C are checked on
// their own runs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "reports/sweep.hpp"

extern char** environ;

using namespace olc;
using namespace olc::reports;
namespace fs = std::filesystem;

namespace test_sweep {
namespace {

bool work_dir_made = false;

const fs::path& work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("olc_test_sweep_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    work_dir_made = true;
    return d;
  }();
  return dir;
}

// The work directory goes when the tests end (the executable, and GoogleTest's
// main, are shared with the other reports suites).
struct RemoveWorkDir : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    if (work_dir_made) fs::remove_all(work_dir(), ec);
  }
};
[[maybe_unused]] const auto* const remove_work_dir = ::testing::AddGlobalTestEnvironment(new RemoveWorkDir);

pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  std::vector<std::string> all{OLC_SWEEP_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  int rc = posix_spawn(&pid, OLC_SWEEP_BINARY, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot run " OLC_SWEEP_BINARY);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Ran {
  int status;
  std::string out, err;
};

Ran run(const std::vector<std::string>& args) {
  static int count = 0;
  const fs::path out = work_dir() / ("run" + std::to_string(++count) + ".out"), err = out.string() + ".err";
  int status = wait_for(spawn(args, out, err));
  return {status, slurp(out), slurp(err)};
}

// The output of `olc_sweep --all`: the ctest fixture's (OLC_SWEEP_ALL_DIR)
// when it is newer than the program, else a run of our own.
const fs::path& all_dir() {
  static const fs::path dir = [] {
    const fs::path fixture = OLC_SWEEP_ALL_DIR, index = fixture / "index.md";
    std::error_code ec;
    if (fs::exists(index, ec) && fs::last_write_time(index, ec) >= fs::last_write_time(OLC_SWEEP_BINARY, ec))
      return fixture;
    fs::path d = work_dir() / "all";
    Ran r = run({"--all", "--out", d.string(), "--quiet"});
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    return d;
  }();
  return dir;
}

Rational exact(const CsvTable& t, const std::vector<std::string>& row, const std::string& column) {
  int c = t.column(column);
  EXPECT_GE(c, 0) << "no column " << column;
  auto q = parse_rational(row[static_cast<std::size_t>(c)]);
  EXPECT_TRUE(q.has_value()) << column << " = '" << row[static_cast<std::size_t>(c)] << "' is not exact";
  return q.value_or(Rational(0));
}

std::string cell(const CsvTable& t, const std::vector<std::string>& row, const std::string& column) {
  int c = t.column(column);
  return c < 0 ? std::string("<no column " + column + ">") : row[static_cast<std::size_t>(c)];
}

void expect_valid_svg(const fs::path& p) {
  ASSERT_TRUE(fs::exists(p)) << p;
  boost::property_tree::ptree tree;
  std::ifstream in(p);
  ASSERT_NO_THROW(boost::property_tree::read_xml(in, tree)) << p << " is not well-formed XML";
  EXPECT_EQ(tree.count("svg"), 1u) << p << " has no <svg> root";
}

void expect_valid_png(const fs::path& p) {
  ASSERT_TRUE(fs::exists(p)) << p;
  std::string bytes = slurp(p);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p << " lacks the PNG signature";
}

}  // namespace

// A small grid: 2 h x 1 gamma x 3 delta x 2 signs = 12 rows, with the
// documented columns (p/q beside _decimal).
TEST(Sweep, SmallGridCsvHasTheExpectedRowsAndColumns) {
  const fs::path csv = work_dir() / "small.csv";
  Ran r = run({"thm:bcvbiastight", "--grid", "h=2,3", "gamma=1/2", "delta=0:1/2:1/4", "flip=0,1", "-o", csv.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  CsvTable t = read_csv(csv.string());
  EXPECT_EQ(t.rows.size(), 12u);
  EXPECT_EQ(t.header, csv_header(*find_sweep("thm:bcvbiastight")));
  for (const char* name :
       {"h", "gamma", "gamma_decimal", "delta", "delta_decimal", "flip", "eps", "eps_decimal", "bound", "bound_decimal",
        "actual", "actual_decimal", "ratio", "ratio_decimal", "in_scope", "holds"})
    EXPECT_GE(t.column(name), 0) << name;
  std::set<std::string> deltas;
  for (const auto& row : t.rows) {
    deltas.insert(cell(t, row, "delta"));
    EXPECT_EQ(cell(t, row, "gamma"), "1/2");
    EXPECT_NEAR(std::stod(cell(t, row, "bound_decimal")), to_double(exact(t, row, "bound")), 1e-9);
  }
  EXPECT_EQ(deltas, (std::set<std::string>{"0", "1/4", "1/2"}));
  // Same rows through the library (what the program writes is what run_sweep makes).
  std::string text;
  Plan plan;
  for (const char* g : {"h=2,3", "gamma=1/2", "delta=0:1/2:1/4", "flip=0,1"}) plan.grid.push_back(parse_grid_axis(g));
  run_sweep(*find_sweep("thm:bcvbiastight"), plan, [&](const std::string& line) { text += line; });
  EXPECT_EQ(text, slurp(csv));
}

TEST(Sweep, EveryResultOfTheDefaultSetHasCsvAndPlots) {
  for (const auto& sweep : registry()) {
    const std::string stem = file_stem(sweep.label);
    CsvTable t = read_csv((all_dir() / (stem + ".csv")).string());
    EXPECT_GT(t.rows.size(), 0u) << sweep.label;
    EXPECT_EQ(t.header, csv_header(sweep)) << sweep.label;
    expect_valid_svg(all_dir() / (stem + ".svg"));
    expect_valid_png(all_dir() / (stem + ".png"));
  }
  std::string index = slurp(all_dir() / "index.md");
  for (const auto& sweep : registry()) {
    EXPECT_NE(index.find("## " + sweep.label), std::string::npos) << sweep.label;
    // append, not "(" + std::string&&: a false -Wrestrict in GCC 12 at -O2
    EXPECT_NE(index.find(std::string("(").append(file_stem(sweep.label)).append(".csv)")), std::string::npos)
        << sweep.label;
    EXPECT_NE(index.find(std::string("(").append(file_stem(sweep.label)).append(".svg)")), std::string::npos)
        << sweep.label;
  }
}

// Tightness, exact: actual equals the closed form (or the stated target, a
// sigma below it) on every row, and ratio = actual/bound is exactly 1 (or
// target/bound) wherever bound is non-zero.
TEST(Sweep, TightnessRatiosAreExactlyTheStatedValue) {
  int tight = 0;
  for (const auto& sweep : registry()) {
    if (sweep.kind != Kind::tightness) continue;
    ++tight;
    CsvTable t = read_csv((all_dir() / (file_stem(sweep.label) + ".csv")).string());
    for (const auto& row : t.rows) {
      SCOPED_TRACE(sweep.label + " row " + cell(t, row, "note"));
      EXPECT_EQ(cell(t, row, "in_scope"), "1");
      EXPECT_EQ(cell(t, row, "holds"), "1");
      Rational bound = exact(t, row, "bound"), actual = exact(t, row, "actual");
      Rational target = sweep.has_target ? exact(t, row, "target") : bound;
      EXPECT_EQ(actual, target);
      if (bound != 0) {
        EXPECT_EQ(exact(t, row, "ratio"), target / bound);
        if (!sweep.has_target) {
          EXPECT_EQ(exact(t, row, "ratio"), Rational(1));
        }
      } else {
        EXPECT_EQ(cell(t, row, "ratio"), "");
      }
    }
  }
  EXPECT_GE(tight, 1);
}

// Bounds: every in-scope random instance has ratio <= 1 (upper bounds) and
// actual >= bound (lower bounds); enough instances are in scope.
TEST(Sweep, BoundsHoldOnEveryInScopeInstance) {
  for (const auto& sweep : registry()) {
    if (sweep.kind != Kind::bound) continue;
    CsvTable t = read_csv((all_dir() / (file_stem(sweep.label) + ".csv")).string());
    int in_scope = 0;
    for (const auto& row : t.rows) {
      SCOPED_TRACE(sweep.label + " seed " + cell(t, row, "seed"));
      EXPECT_EQ(cell(t, row, "note").rfind("error", 0), std::string::npos) << cell(t, row, "note");
      if (cell(t, row, "in_scope") != "1") continue;
      ++in_scope;
      EXPECT_EQ(cell(t, row, "holds"), "1");
      Rational bound = exact(t, row, "bound"), actual = exact(t, row, "actual");
      if (sweep.relation == Relation::upper) {
        EXPECT_LE(actual, bound);
        if (bound != 0) {
          EXPECT_LE(exact(t, row, "ratio"), Rational(1));
        }
      } else {
        EXPECT_GE(actual, bound);
      }
    }
    EXPECT_GE(in_scope * 2, static_cast<int>(t.rows.size())) << sweep.label << ": most instances should be in scope";
  }
}

TEST(Sweep, PlotFlagWritesValidSvgAndPng) {
  const fs::path csv = work_dir() / "plotted.csv";
  Ran r = run({"corollary:vb", "--random", "5", "--seed", "3", "-o", csv.string(), "--plot"});
  ASSERT_EQ(r.status, 0) << r.err;
  expect_valid_svg(work_dir() / "plotted.svg");
  expect_valid_png(work_dir() / "plotted.png");
  // --replot redraws an existing CSV, with another x-axis for a tightness sweep.
  const fs::path grid = work_dir() / "grid.csv";
  ASSERT_EQ(run({"thm:bcvbiastight", "--grid", "h=2", "delta=0:1/2:1/4", "-o", grid.string()}).status, 0);
  fs::remove(work_dir() / "grid.svg");
  Ran again = run({"thm:bcvbiastight", "--replot", grid.string(), "--x", "delta"});
  ASSERT_EQ(again.status, 0) << again.err;
  expect_valid_svg(work_dir() / "grid.svg");
  expect_valid_png(work_dir() / "grid.png");
}

TEST(Sweep, BadOptionsExitTwoWithAMessage) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"no:such-result"}, "no sweep for"},
      {{"thm:bcvbiastight", "--grid", "nope=1"}, "has no parameter 'nope'"},
      {{"thm:bcvbiastight", "--grid", "h=1"}, "h > 1"},
      {{"thm:bcvbiastight", "--grid", "h=2.5"}, "integers"},
      {{"thm:bcvbiastight", "--grid", "delta=1:0:1/2"}, "above hi"},
      {{"thm:bcvbiastight", "--grid", "delta=x"}, "not a number"},
      {{"thm:bcvbiastight", "--random", "3"}, "tightness result"},
      {{"thm:bcvbias", "--grid", "h=2"}, "random instances"},
      {{"thm:bcvbias", "--states", "3:2"}, "expected lo:hi"},
      {{"thm:bcvbias", "--plot"}, "--plot needs -o"},
      {{"--frobnicate"}, "--frobnicate"},
      {{}, "give a result's label"},
  };
  for (const auto& [args, message] : cases) {
    Ran r = run(args);
    std::string shown;
    for (const auto& a : args) shown += a + " ";
    EXPECT_EQ(r.status, 2) << shown;
    EXPECT_NE(r.err.find(message), std::string::npos) << shown << ": " << r.err;
    EXPECT_EQ(r.out, "") << shown;
  }
  Ran help = run({"--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* option : {"--grid", "--random", "--seed", "--output", "--plot", "--all", "--out", "--list",
                             "--replot", "--states", "--actions", "--horizons", "--x", "--quiet"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
}

// Ctrl-C mid-run: the program stops, says so, exits 130, and the CSV it
// leaves parses, with every row it holds complete.
TEST(Sweep, InterruptedSweepLeavesAValidCsv) {
  const fs::path csv = work_dir() / "interrupted.csv";
  pid_t pid =
      spawn({"thm:bcvbias", "--random", "1000000", "-o", csv.string()}, work_dir() / "int.out", work_dir() / "int.err");
  for (int i = 0; i < 600; ++i) {  // until a few rows are written (at most a minute)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::string text = slurp(csv);
    if (std::count(text.begin(), text.end(), '\n') >= 4) break;
  }
  kill(pid, SIGINT);
  EXPECT_EQ(wait_for(pid), 130);
  CsvTable t;
  ASSERT_NO_THROW(t = read_csv(csv.string()));
  EXPECT_GE(t.rows.size(), 3u);
  EXPECT_LT(t.rows.size(), 1000000u);
  EXPECT_EQ(t.header, csv_header(*find_sweep("thm:bcvbias")));
  EXPECT_NE(slurp(work_dir() / "int.err").find("interrupted"), std::string::npos);
}

TEST(Sweep, GridAxisParsing) {
  EXPECT_EQ(parse_grid_axis("d=0:1/2:1/4").values, (std::vector<Rational>{0, Rational(1, 4), Rational(1, 2)}));
  EXPECT_EQ(parse_grid_axis("g=1/2,0.9").values, (std::vector<Rational>{Rational(1, 2), Rational(9, 10)}));
  EXPECT_EQ(parse_grid_axis("h=3").values, std::vector<Rational>{3});
  EXPECT_EQ(parse_grid_axis("d=0:1:3/10").values.back(), Rational(9, 10));  // inclusive up to hi
  EXPECT_THROW(parse_grid_axis("d=0:1:0"), SweepError);
  EXPECT_THROW(parse_grid_axis("d"), SweepError);
  EXPECT_THROW(parse_grid_axis("d=1:2"), SweepError);
}

TEST(Sweep, CsvReaderRejectsTruncatedTables) {
  EXPECT_NO_THROW(parse_csv("a,b\n1,\"x,\"\"y\"\n"));
  EXPECT_EQ(parse_csv("a,b\n1,\"x,\"\"y\"\n").rows[0][1], "x,\"y");
  EXPECT_THROW(parse_csv("a,b\n1,2\n3"), std::runtime_error);
  EXPECT_THROW(parse_csv("a,b\n1\n"), std::runtime_error);
}

}  // namespace test_sweep
