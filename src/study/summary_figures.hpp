#pragma once
// The study summary's figures: per-group CSVs under DIR/figures and gnuplot
// scripts for best fitness against episodes and structure per generation.
#include <filesystem>
#include <string>
#include <vector>

#include "study/study.hpp"
#include "study/summary.hpp"

namespace quadevo::summary {

// The gnuplot style of the i-th series of a panel: gnuplot's 8 default colours,
// and past them a new dash type (lines) or point type (points) every 8, so no
// two series of a panel look alike (the slopes study has 20 seeds a group).
// Series 0-7 keep the plain colour, so small figures are unchanged.
std::string series_line_style(std::size_t i);
std::string series_point_style(std::size_t i);

// Returns the figure stems ("fitness", "structure", and "stability" when
// `tilts` has a best: Figs. 10 and 11 of each); an SVG is there when gnuplot
// rendered it.
std::vector<std::string> write_figures(const std::filesystem::path& dir, const Study& study,
                                       const std::vector<BestTilt>& tilts = {});

}  // namespace quadevo::summary
