#pragma once
// The JSON object `simulate` prints for one episode (keys in docs/model.md).
#include <nlohmann/json.hpp>

#include "eval/episode.hpp"

namespace quadevo {

// fitness, tilt, remaining, distance, fell, diverged, samples, sim_seconds, in that order.
nlohmann::ordered_json episode_result_json(const EpisodeResult& r);

}  // namespace quadevo
