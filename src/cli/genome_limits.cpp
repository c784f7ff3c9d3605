#include "cli/genome_limits.hpp"

#include "bp/config.hpp"
#include "genome/json.hpp"

namespace quadevo::cli {

GenomeLimits genome_limits_for(const std::string& config_file) {
  return config_file.empty() ? file_limits() : load_config_file(config_file).limits;
}

}  // namespace quadevo::cli
