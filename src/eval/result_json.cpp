#include "eval/result_json.hpp"

namespace quadevo {

nlohmann::ordered_json episode_result_json(const EpisodeResult& r) {
  nlohmann::ordered_json j;
  j["fitness"] = r.fitness;
  j["tilt"] = r.tilt;
  j["remaining"] = r.remaining;
  j["distance"] = r.distance;
  j["fell"] = r.fell;
  j["diverged"] = r.diverged;
  j["samples"] = r.samples;
  j["sim_seconds"] = r.sim_seconds;
  return j;
}

}  // namespace quadevo
