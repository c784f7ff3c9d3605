#pragma once
// The study summary's figures: per-group CSVs under DIR/figures and gnuplot
// scripts for best fitness against episodes and structure per generation.
#include <filesystem>
#include <string>
#include <vector>

#include "study/study.hpp"

namespace quadevo::summary {

// Returns the figure stems ("fitness", "structure"); an SVG is there when gnuplot rendered it.
std::vector<std::string> write_figures(const std::filesystem::path& dir, const Study& study);

}  // namespace quadevo::summary
