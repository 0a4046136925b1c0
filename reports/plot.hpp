// Plots of a sweep's CSV with gnuplot (Debian gnuplot-nox): SVG and PNG.
// Tightness: the bound as a curve against the varied parameter (one curve per
// combination of the other parameters), the actual values as points on it.
// Bounds: a scatter of actual against bound with the diagonal actual = bound.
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
