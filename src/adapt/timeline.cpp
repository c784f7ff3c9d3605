#include "adapt/timeline.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace quadevo {

namespace {

using nlohmann::ordered_json;

std::size_t column(const Trace& trace, const std::string& name) {
  const auto it = std::find(trace.columns.begin(), trace.columns.end(), name);
  if (it == trace.columns.end()) throw std::logic_error("adapt timeline: the trace has no column " + name);
  return static_cast<std::size_t>(it - trace.columns.begin());
}

// One row: consecutive samples with the same value of `col` become one span,
// named by `describe(value)` -> (label, kind).
ordered_json spans(const Trace& trace, std::size_t col, double end,
                   const std::function<std::pair<std::string, std::string>(int)>& describe) {
  ordered_json out = ordered_json::array();
  std::size_t k = 0;
  const std::size_t n = trace.rows.size();
  while (k < n) {
    const int value = static_cast<int>(std::lround(trace.rows[k][col]));
    std::size_t e = k + 1;
    while (e < n && static_cast<int>(std::lround(trace.rows[e][col])) == value) ++e;
    const auto [label, kind] = describe(value);
    const double start = out.empty() ? 0.0 : trace.rows[k][0];
    const double stop = e < n ? trace.rows[e][0] : std::max(end, trace.rows[k][0]);
    out.push_back({{"start", start}, {"end", stop}, {"label", label}, {"kind", kind}});
    k = e;
  }
  return out;
}

}  // namespace

ordered_json adapt_timeline(const AdaptResult& result, const Trace& trace, const ControllerLibrary& library,
                            const TerrainSpec& terrain, double blend_seconds, double end) {
  const auto entry = [&](int i) -> const LibraryEntry& { return library.entries.at(static_cast<std::size_t>(i)); };
  ordered_json rows = ordered_json::array();
  rows.push_back({{"name", "controller"},
                  {"spans", spans(trace, column(trace, "active_entry"), end, [&](int i) {
                     return std::make_pair(entry(i).label, std::string(to_string(entry(i).condition.cls)));
                   })}});
  rows.push_back({{"name", "estimate"},
                  {"spans", spans(trace, column(trace, "estimate_class"), end, [](int c) {
                     const std::string s = to_string(static_cast<GroundClass>(c));
                     return std::make_pair(s, s);
                   })}});
  rows.push_back({{"name", "ground (true)"},
                  {"spans", spans(trace, column(trace, "true_segment"), end, [&](int seg) {
                     if (!is_course(terrain)) return std::make_pair(to_string(terrain), std::string(to_string(condition_of(terrain).cls)));
                     const CourseSegment& s = terrain.course.at(static_cast<std::size_t>(seg));
                     return std::make_pair("segment " + std::to_string(seg + 1) + ": " + to_string(segment_terrain(s)),
                                           std::string(to_string(condition_of(s).cls)));
                   })}});
  ordered_json marks = ordered_json::array();
  for (const SwitchEvent& s : result.switches) {
    marks.push_back({{"time", s.time},
                     {"x", s.x},
                     {"from", entry(s.from).label},
                     {"to", entry(s.to).label},
                     {"label", entry(s.from).label + " \u2192 " + entry(s.to).label},
                     {"blend_end", std::min(end, s.time + blend_seconds)}});
  }
  return {{"end", end}, {"blend_seconds", blend_seconds}, {"rows", rows}, {"marks", marks}};
}

}  // namespace quadevo
