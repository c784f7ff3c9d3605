#pragma once
// `quadevo simulate`'s episode: one genome in a resolved world, scored as the
// CLI prints it (docs/model.md#episode-and-fitness). The CLI and the Python
// package (python/, docs/python.md) both call this, so that a score from
// Python is the CLI's, bit for bit.
#include <string>

#include <nlohmann/json.hpp>

#include "config/world_flags.hpp"
#include "eval/episode.hpp"
#include "genome/genome.hpp"

namespace quadevo {

struct SimulateRequest {
  // The --config file the world was resolved from ("" for none): a run's
  // config.toml whose adaptive-loop inputs are the copies in its directory.
  std::string config_file;
  bool diagnose = false;     // add "diagnostics" (per joint limits, slip, tilt margin)
  Trace* trace = nullptr;    // when set, gets the per-sample trace of the (nominal, first) episode
};

// The score object `quadevo simulate` prints: the episode's keys
// (eval/result_json.hpp) and "gait"; a run with [trials] scores by their
// aggregate (with "trials" and "nominal"), one with adapt.library as an entry
// of the adaptive loop (with "adapt_entry" and "switches"). `genome` is read
// with resolved.limits. Throws InputError for a --diagnose the loop cannot give.
nlohmann::ordered_json simulate_genome(const ResolvedWorld& resolved, const Genome& genome,
                                       const SimulateRequest& request);

}  // namespace quadevo
