// The index page of `olc_sweep --all`: every result's statement next to its
// plot, with links to the CSV, the plot files and its erratum.
#pragma once

#include <string>
#include <vector>

#include "reports/sweep.hpp"

namespace olc::reports {

struct IndexEntry {
  const Sweep* sweep = nullptr;
  Summary summary;
  std::string stem;        // file names are <stem>.csv, .svg, .png, .gp in the output directory
  std::string plot_error;  // empty when the plot was made
  std::string erratum;     // path of reports/errata/<stem>.md relative to the output directory, or empty
  std::string plan;        // how the rows were made ("grid ..." or "N instances from seed S")
};

// The results of the paper's theory sections, in the paper's order (the index says which have no sweep yet).
const std::vector<std::string>& design_labels();

std::string index_markdown(const std::vector<IndexEntry>& entries);

}  // namespace olc::reports
