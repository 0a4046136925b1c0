// The gnuplot scripts of reports/plot.cpp, read as text: series with
// identical data are drawn once under one key entry naming every member; a
// key sample has its series' colour; the caption says what a dashed target
// is; a bound scatter is on log axes exactly when no value is negative and
// the positive ones span more than a factor 100.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "reports/plot.hpp"

using namespace olc::reports;

namespace test_plot {
namespace {

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

Sweep tightness_sweep() {
  Sweep s;
  s.label = "test:tight";
  s.title = "a tightness sweep";
  s.kind = Kind::tightness;
  s.actual_text = "actual";
  for (const char* name : {"x", "flip", "g"}) {
    Parameter p;
    p.name = name;
    s.parameters.push_back(p);
  }
  return s;
}

// Rows (x, flip, g, bound, actual) for x = 0, 1; `data` gives each (flip, g) series its bound slope.
CsvTable tightness_table(const std::vector<std::tuple<int, int, int>>& series_slopes) {
  CsvTable t;
  t.header = {"x", "flip", "g", "bound_decimal", "actual_decimal"};
  for (auto [flip, g, slope] : series_slopes)
    for (int x : {0, 1})
      t.rows.push_back({std::to_string(x), std::to_string(flip), std::to_string(g), std::to_string(slope * x),
                        std::to_string(slope * x)});
  return t;
}

Sweep bound_sweep() {
  Sweep s;
  s.label = "test:bound";
  s.title = "a bound sweep";
  s.kind = Kind::bound;
  s.relation = Relation::upper;
  s.actual_text = "actual";
  s.bound_text = "bound";
  return s;
}

CsvTable bound_table(const std::vector<std::pair<std::string, std::string>>& bound_actual) {
  CsvTable t;
  t.header = {"bound_decimal", "actual_decimal", "in_scope", "holds"};
  for (const auto& [b, a] : bound_actual) t.rows.push_back({b, a, "1", "1"});
  return t;
}

}  // namespace

TEST(Plot, IdenticalSeriesAreDrawnOnceAndNamedTogether) {
  // flip=0 and flip=1 at g=1 coincide (slope 2); at g=2 they differ (3 and 4).
  const std::string script =
      plot_script(tightness_sweep(), tightness_table({{0, 1, 2}, {1, 1, 2}, {0, 2, 3}, {1, 2, 4}}), "out");
  EXPECT_EQ(count(script, "<< EOD"), 3u);
  EXPECT_EQ(count(script, "\"flip=0 or 1, g=1 (2 coinciding curves)\""), 1u);
  EXPECT_EQ(count(script, "\"flip=0, g=2\""), 1u);
  EXPECT_EQ(count(script, "\"flip=1, g=2\""), 1u);
  EXPECT_EQ(count(script, "flip=1, g=1"), 0u);
}

TEST(Plot, CoincidingSeriesThatAreNotAProductAreListedOneByOne) {
  // flip=0, g=1 and flip=1, g=2 coincide: "flip=0 or 1, g=1 or 2" would also name two series that do not.
  const std::string script =
      plot_script(tightness_sweep(), tightness_table({{0, 1, 2}, {1, 1, 3}, {0, 2, 4}, {1, 2, 2}}), "out");
  EXPECT_EQ(count(script, "<< EOD"), 3u);
  EXPECT_EQ(count(script, "\"flip=0, g=1; flip=1, g=2 (2 coinciding curves)\""), 1u);
  EXPECT_EQ(count(script, " or "), 0u);
}

TEST(Plot, EachKeySampleHasItsSeriesColourAndMarker) {
  const std::string script = plot_script(tightness_sweep(), tightness_table({{0, 1, 2}, {0, 2, 3}}), "out");
  const std::regex key(
      R"re(NaN with linespoints lw 2 pt (\d+) ps 1 lc rgb '(#[0-9a-f]{6})' title "g=(\d)")re");  // flip does not vary:
                                                                                                 // not in the names
  int checked = 0;
  for (auto it = std::sregex_iterator(script.begin(), script.end(), key); it != std::sregex_iterator(); ++it) {
    const std::string block = "$s" + std::to_string(std::stoi((*it)[3]) - 1);
    const std::string points =
        block + " using 1:4 with points pt " + (*it)[1].str() + " ps 1 lc rgb '" + (*it)[2].str() + "' notitle";
    EXPECT_EQ(count(script, points), 1u) << points;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
  EXPECT_EQ(count(script, "'black'"), 0u);  // no neutral marker sample that matches no plotted marker
}

TEST(Plot, TheCaptionSaysWhatTheDashedTargetIs) {
  Sweep s = tightness_sweep();
  s.has_target = true;
  s.target_text = "bound - sigma";
  CsvTable t = tightness_table({{0, 1, 2}});
  t.header.push_back("target_decimal");
  for (auto& row : t.rows) row.push_back("0.5");
  const std::string script = plot_script(s, t, "out");
  EXPECT_EQ(count(script, "dashed line: target = bound - sigma"), 1u);
  EXPECT_EQ(count(script, "using 1:3 with lines dt 2"), 1u);
  // Without a target there is no dashed curve and the caption does not mention one.
  const std::string plain = plot_script(tightness_sweep(), tightness_table({{0, 1, 2}}), "out");
  EXPECT_EQ(count(plain, "dt 2"), 0u);
  EXPECT_EQ(count(plain, "target"), 0u);
}

TEST(Plot, BoundScatterIsLogarithmicWhenPositiveValuesSpanMoreThanAHundred) {
  // 0.01 .. 5: a factor 500; the zeros (one bound, one actual) go on a tick "0".
  const std::string wide = plot_script(bound_sweep(), bound_table({{"0.01", "0.005"}, {"5", "1"}, {"0", "0"}}), "out");
  EXPECT_EQ(count(wide, "set logscale xy"), 1u);
  EXPECT_EQ(count(wide, "[log scale; 1 zero value drawn at the tick 0]"), 2u);
  EXPECT_EQ(count(wide, "tics add (\"0\""), 2u);
  // 0.1 .. 5: a factor 50.
  const std::string narrow = plot_script(bound_sweep(), bound_table({{"0.1", "0.1"}, {"5", "1"}, {"0", "0"}}), "out");
  EXPECT_EQ(count(narrow, "logscale"), 0u);
  EXPECT_EQ(count(narrow, "log scale"), 0u);
  // A negative value cannot be placed on a log axis: linear, however wide the range.
  const std::string negative = plot_script(bound_sweep(), bound_table({{"0.001", "-1"}, {"5", "1"}}), "out");
  EXPECT_EQ(count(negative, "logscale"), 0u);
  // All positive and wide: log, and no zero tick.
  const std::string positive = plot_script(bound_sweep(), bound_table({{"0.001", "0.001"}, {"5", "1"}}), "out");
  EXPECT_EQ(count(positive, "set logscale xy"), 1u);
  EXPECT_EQ(count(positive, "tics add"), 0u);
}

}  // namespace test_plot
