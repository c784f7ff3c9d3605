#pragma once
// The limits a command reads a genome file with. A run's config.toml
// (--config) allows what that run evolved (e.g. 6 neurons per joint, weights
// up to 8), so its own [genome] limits govern; without one, file_limits()
// (genome/json.hpp) does.
#include <string>

#include "genome/genome.hpp"

namespace quadevo::cli {

// config_file empty: file_limits(); else the [genome] limits of that configuration.
GenomeLimits genome_limits_for(const std::string& config_file);

}  // namespace quadevo::cli
