// A sweep row that runs out of memory or meets the chunk limit is a limit,
// not a failed row: its note says "limit: ...", in_scope and holds stay
// empty, and it counts in Summary::limits (olc_sweep: exit 2), not in errors.
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

#include "mdp/chunk_tree.hpp"
#include "reports/sweep.hpp"

using namespace olc;
using namespace olc::reports;

namespace test_sweep_limits {
namespace {

// A bound sweep whose row for seed s: 2 runs out of memory, 3 meets the chunk
// limit, 4 fails, any other holds (actual 1/2 <= bound 1).
Sweep throwing_bound_sweep() {
  Sweep s;
  s.label = "test:limits";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.columns = {{"seed", ColumnType::integer, "seed"}};
  s.evaluate_random = [](std::uint64_t seed, const random::RandomInstanceOptions&) -> Cells {
    if (seed == 2) throw std::bad_alloc();
    if (seed == 3) throw ChunkLimitError("the data supports 9 (s_t, chunk) pairs, more than the limit of 4");
    if (seed == 4) throw std::runtime_error("broken");
    return {{"bound", Rational(1)}, {"actual", Rational(1, 2)}};
  };
  return s;
}

struct Run {
  Summary summary;
  CsvTable table;
};

Run run(const Sweep& sweep, const Plan& plan) {
  std::string csv;
  Run r;
  r.summary = run_sweep(sweep, plan, [&](const std::string& line) { csv += line; });
  r.table = parse_csv(csv);
  return r;
}

std::string cell(const CsvTable& t, std::size_t row, const std::string& column) {
  const int c = t.column(column);
  EXPECT_GE(c, 0) << column;
  return c < 0 ? "" : t.rows[row][static_cast<std::size_t>(c)];
}

}  // namespace

TEST(SweepLimits, OutOfMemoryAndChunkLimitAreLimitsNotFailures) {
  Plan plan;
  plan.count = 5;
  plan.seed = 1;
  auto r = run(throwing_bound_sweep(), plan);
  EXPECT_EQ(r.summary.rows, 5);
  EXPECT_EQ(r.summary.limits, 2);
  EXPECT_EQ(r.summary.errors, 1);
  EXPECT_EQ(r.summary.first_limit, "seed 2: out of memory");
  // Seeds 1 and 5 hold; the failed row (seed 4) is out of scope and no
  // violation (it decides nothing); the two limit rows count nowhere.
  EXPECT_EQ(r.summary.in_scope, 2);
  EXPECT_EQ(r.summary.violations, 0);
  ASSERT_EQ(r.table.rows.size(), 5u);
  EXPECT_EQ(cell(r.table, 1, "note"), "limit: out of memory");
  // The sweeps have no chunk-limit option: the advice is to lower h.
  EXPECT_EQ(cell(r.table, 2, "note"),
            "limit: the data supports 9 (s_t, chunk) pairs, more than the limit of 4; lower h");
  EXPECT_EQ(cell(r.table, 3, "note"), "error: broken");
  EXPECT_EQ(cell(r.table, 3, "in_scope"), "0");
  EXPECT_EQ(cell(r.table, 3, "holds"), "");
  for (std::size_t row : {1u, 2u}) {
    EXPECT_EQ(cell(r.table, row, "seed"), std::to_string(row + 1));
    EXPECT_EQ(cell(r.table, row, "in_scope"), "") << row;
    EXPECT_EQ(cell(r.table, row, "holds"), "") << row;
    EXPECT_EQ(cell(r.table, row, "bound"), "") << row;
  }
  for (std::size_t row : {0u, 4u}) {
    EXPECT_EQ(cell(r.table, row, "in_scope"), "1") << row;
    EXPECT_EQ(cell(r.table, row, "holds"), "1") << row;
  }
}

TEST(SweepLimits, OnlyLimitsLeaveNoFailure) {
  Plan plan;
  plan.count = 2;
  plan.seed = 2;  // out of memory, then the chunk limit
  auto r = run(throwing_bound_sweep(), plan);
  EXPECT_EQ(r.summary.limits, 2);
  EXPECT_EQ(r.summary.errors, 0);
  EXPECT_EQ(r.summary.violations, 0);
  EXPECT_EQ(r.summary.in_scope, 0);
}

TEST(SweepLimits, TightnessRowNamesItsPoint) {
  Sweep s;
  s.label = "test:tight";
  s.kind = Kind::tightness;
  s.parameters = {{"x", true, "x", "1,2,3"}};
  s.evaluate = [](const Point& p) -> Cells {
    if (p.at("x") == 2) throw std::bad_alloc();
    return {{"bound", Rational(1)}, {"actual", Rational(1)}};
  };
  auto r = run(s, Plan{});
  EXPECT_EQ(r.summary.rows, 3);
  EXPECT_EQ(r.summary.limits, 1);
  EXPECT_EQ(r.summary.violations, 0);
  EXPECT_EQ(r.summary.first_limit, "x=2: out of memory");
  EXPECT_EQ(cell(r.table, 1, "x"), "2");
  EXPECT_EQ(cell(r.table, 1, "note"), "limit: out of memory");
}

TEST(SweepLimits, SeedsThatWouldWrapAreRejected) {
  Plan plan;
  plan.count = 3;
  plan.seed = std::numeric_limits<std::uint64_t>::max();  // would wrap to -1, 0, 1
  EXPECT_THROW(run(throwing_bound_sweep(), plan), SweepError);
  plan.seed = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) - 1;  // the third passes 2^63 - 1
  EXPECT_THROW(run(throwing_bound_sweep(), plan), SweepError);
  plan.count = 2;  // the last seed is 2^63 - 1 exactly
  auto r = run(throwing_bound_sweep(), plan);
  EXPECT_EQ(cell(r.table, 1, "seed"), std::to_string(std::numeric_limits<std::int64_t>::max()));
}

}  // namespace test_sweep_limits
