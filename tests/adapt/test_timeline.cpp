// The replay timeline of an adaptive episode (adapt/timeline.hpp): spans of
// the controller, the estimate and the true ground, and one mark per switch.
#include <gtest/gtest.h>

#include "adapt/course_run.hpp"
#include "adapt/timeline.hpp"

using namespace quadevo;

namespace {

// Course B of the adaptive study (quadevo adapt): the committed library switches flat -> rough
// -> slope:5 on it.
const char* kCourse = "course:flat(3m),rough:seed=1(3m),slope:5(3m),flat(3m)";

struct Recorded {
  ControllerLibrary lib;
  World world;
  AdaptResult result;
  Trace trace;
  BodyTrajectory bodies;
  AdaptResult plain;  // the same episode, recording nothing
};

const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded x;
    x.lib = load_library_file(QUADEVO_SOURCE_DIR "/tests/data/library/library.json");
    x.world = default_world(parse_terrain(kCourse, "test"));
    x.world.episode.seconds = 36.0;
    AdaptRunner runner(x.world, x.lib, AdaptOptions{});
    x.result = runner.run(&x.trace, &x.bodies);
    x.plain = runner.run();
    return x;
  }();
  return r;
}

void expect_contiguous(const nlohmann::ordered_json& spans, double end, const std::string& row) {
  ASSERT_FALSE(spans.empty()) << row;
  EXPECT_EQ(spans.front()["start"].get<double>(), 0.0) << row;
  for (std::size_t i = 0; i + 1 < spans.size(); ++i) {
    EXPECT_EQ(spans[i]["end"].get<double>(), spans[i + 1]["start"].get<double>()) << row << " span " << i;
    EXPECT_LT(spans[i]["start"].get<double>(), spans[i]["end"].get<double>()) << row << " span " << i;
    // Neighbours differ: equal ones would have been one span.
    EXPECT_NE(spans[i]["label"], spans[i + 1]["label"]) << row << " span " << i;
  }
  EXPECT_DOUBLE_EQ(spans.back()["end"].get<double>(), end) << row;
}

}  // namespace

TEST(Timeline, RecordingBodiesChangesNothingAndGivesAFramePerSample) {
  const Recorded& r = recorded();
  EXPECT_EQ(r.result.episode.distance, r.plain.episode.distance);
  EXPECT_EQ(r.result.episode.tilt, r.plain.episode.tilt);
  EXPECT_EQ(r.result.switches.size(), r.plain.switches.size());
  ASSERT_EQ(r.bodies.bodies.size(), 13u);
  EXPECT_EQ(r.bodies.times.size(), static_cast<std::size_t>(r.result.episode.samples) + 1);
  EXPECT_EQ(r.trace.rows.size(), static_cast<std::size_t>(r.result.episode.samples));
  // The torso's first frame is where the trace's first row has it.
  EXPECT_DOUBLE_EQ(r.bodies.poses.front().front().position[0], r.trace.rows.front()[1]);
}

TEST(Timeline, MarksEverySwitchAndSpansFollowThem) {
  const Recorded& r = recorded();
  ASSERT_GE(r.result.switches.size(), 2u) << "the course should make the library switch";
  const double end = r.bodies.times.back();
  const auto tl = adapt_timeline(r.result, r.trace, r.lib, r.world.terrain, 0.5, end);
  EXPECT_DOUBLE_EQ(tl["end"].get<double>(), end);

  const auto& marks = tl["marks"];
  ASSERT_EQ(marks.size(), r.result.switches.size());
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const SwitchEvent& s = r.result.switches[i];
    const std::string from = r.lib.entries[static_cast<std::size_t>(s.from)].label;
    const std::string to = r.lib.entries[static_cast<std::size_t>(s.to)].label;
    EXPECT_EQ(marks[i]["time"].get<double>(), s.time);
    EXPECT_EQ(marks[i]["x"].get<double>(), s.x);
    EXPECT_EQ(marks[i]["from"], from);
    EXPECT_EQ(marks[i]["to"], to);
    EXPECT_EQ(marks[i]["label"], from + " \u2192 " + to);
    EXPECT_DOUBLE_EQ(marks[i]["blend_end"].get<double>(), std::min(end, s.time + 0.5));
  }

  const auto& rows = tl["rows"];
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["name"], "controller");
  EXPECT_EQ(rows[1]["name"], "estimate");
  EXPECT_EQ(rows[2]["name"], "ground (true)");
  for (const auto& row : rows) expect_contiguous(row["spans"], end, row["name"]);

  // The controller row changes exactly at the switches, to the entry switched to.
  const auto& ctl = rows[0]["spans"];
  ASSERT_EQ(ctl.size(), marks.size() + 1);
  EXPECT_EQ(ctl[0]["label"], marks[0]["from"]);
  for (std::size_t i = 0; i < marks.size(); ++i) {
    EXPECT_NEAR(ctl[i + 1]["start"].get<double>(), marks[i]["time"].get<double>(), 1e-9);
    EXPECT_EQ(ctl[i + 1]["label"], marks[i]["to"]);
    const auto& e = r.lib.entries[static_cast<std::size_t>(r.lib.find(marks[i]["to"]))];
    EXPECT_EQ(ctl[i + 1]["kind"], to_string(e.condition.cls));
  }

  // The true ground: the course's segments in order, from the first.
  const auto& ground = rows[2]["spans"];
  EXPECT_EQ(ground[0]["label"], "segment 1: flat");
  EXPECT_EQ(ground[0]["kind"], "flat");
  ASSERT_GE(ground.size(), 3u) << "the robot should reach the slope";
  EXPECT_EQ(ground[1]["kind"], "rough");
  EXPECT_EQ(ground[2]["kind"], "slope");
  EXPECT_EQ(ground[2]["label"].get<std::string>().rfind("segment 3: slope:5", 0), 0u) << ground[2]["label"];
}
