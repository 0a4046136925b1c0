// Plots of a sweep's CSV with gnuplot (Debian gnuplot-nox): SVG and PNG.
// Tightness: the bound as a curve against the varied parameter (one curve per
// combination of the other parameters), the actual values as points on it, a
// target as a dashed curve; series with identical data are drawn once and
// named together in the key; a caption under the graph says what each style is.
// Bounds: a scatter of actual against bound with the diagonal actual = bound,
// on log axes when no value is negative and the positive ones span more than
// a factor 100 (zeros then sit on a tick "0"; the axis labels say so).
#pragma once

#include <string>

#include "reports/sweep.hpp"

namespace olc::reports {

struct PlotFiles {
  std::string script, svg, png;
};

// The gnuplot script for `table` (inline data; writes <base>.svg and <base>.png).
// x_axis overrides the sweep's default x column for tightness sweeps.
std::string plot_script(const Sweep& sweep, const CsvTable& table, const std::string& base,
                        const std::string& x_axis = "");

// Writes <base>.gp and runs gnuplot on it. Throws std::runtime_error if
// gnuplot is missing or fails, or the table has nothing to plot.
PlotFiles plot_sweep(const Sweep& sweep, const CsvTable& table, const std::string& base,
                     const std::string& x_axis = "");

}  // namespace olc::reports
