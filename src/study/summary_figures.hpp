#pragma once
// The study summary's figures: per-group CSVs under DIR/figures and gnuplot
// scripts for best fitness against episodes and structure per generation.
#include <filesystem>
#include <string>
#include <vector>

#include "study/study.hpp"
#include "study/summary.hpp"

namespace quadevo::summary {

// Returns the figure stems ("fitness", "structure", and "stability" when
// `tilts` has a best: Figs. 10 and 11 of each); an SVG is there when gnuplot
// rendered it.
std::vector<std::string> write_figures(const std::filesystem::path& dir, const Study& study,
                                       const std::vector<BestTilt>& tilts = {});

}  // namespace quadevo::summary
