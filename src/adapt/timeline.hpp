#pragma once
// The replay timeline of an adaptive episode (docs/adaptive.md#replay): which
// library entry drove the robot, what the estimator said and what ground was
// really under the torso, as spans over time, and every switch as a mark.
// viewer/replay.js draws it under the 3D replay's time slider.
#include <nlohmann/json.hpp>

#include "adapt/course_run.hpp"
#include "adapt/library.hpp"
#include "eval/episode.hpp"
#include "sim/terrain.hpp"

namespace quadevo {

// `trace` is the episode's trace (AdaptRunner::run's columns); `end` the time
// of its last state (s). The JSON:
//   {"end": s, "blend_seconds": s,
//    "rows": [{"name", "spans": [{"start", "end", "label", "kind"}]}],   controller, estimate, ground
//    "marks": [{"time", "x", "from", "to", "label", "blend_end"}]}       the switches
// `kind` is the span's ground class ("flat", "rough", "slope"), for colour.
// Spans of a row are contiguous and cover [0, end].
nlohmann::ordered_json adapt_timeline(const AdaptResult& result, const Trace& trace, const ControllerLibrary& library,
                                      const TerrainSpec& terrain, double blend_seconds, double end);

}  // namespace quadevo
