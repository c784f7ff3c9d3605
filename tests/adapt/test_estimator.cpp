// The condition estimator (adapt/estimator.hpp, docs/adaptive.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "adapt/course_run.hpp"
#include "adapt/estimator.hpp"
#include "sim/robot.hpp"

using namespace quadevo;

namespace {

constexpr double kDt = 0.01;
constexpr double kDeg = M_PI / 180.0;

EstimatorFeatures features(double incline, double roughness) {
  EstimatorFeatures f;
  f.valid = true;
  f.incline_deg = incline;
  f.roughness_deg = roughness;
  return f;
}

const Condition kFlat{GroundClass::kFlat, 0.0};
const Condition kRough{GroundClass::kRough, 0.0};
const Condition kSlope{GroundClass::kSlope, 5.0};

// The committed library (tests/data/library/library.json).
const ControllerLibrary& committed_library() {
  static const ControllerLibrary lib = load_library_file(QUADEVO_SOURCE_DIR "/tests/data/library/library.json");
  return lib;
}

// Run `label` alone on `terrain` for `seconds` and return the fraction of
// samples, from when the windows are full until the end or a fall, whose
// estimated class is `truth`.
double pure_terrain_accuracy(const std::string& label, const std::string& terrain, GroundClass truth, double seconds) {
  const ControllerLibrary& lib = committed_library();
  World w = default_world(parse_terrain(terrain, "test"));
  w.episode.seconds = seconds;
  AdaptOptions o;
  o.fixed_entry = lib.find(label);
  EXPECT_GE(o.fixed_entry, 0) << label;
  AdaptRunner runner(w, lib, o);
  Trace trace;
  const AdaptResult r = runner.run(&trace);
  std::size_t est = 0;
  for (std::size_t c = 0; c < trace.columns.size(); ++c)
    if (trace.columns[c] == "estimate_class") est = c;
  const auto first = static_cast<std::size_t>(std::lround(
      (std::max(o.estimator.incline_window_seconds, o.estimator.rough_window_seconds) + o.estimator.dwell_seconds) / kDt));
  int scored = 0, correct = 0;
  for (std::size_t k = first; k < trace.rows.size(); ++k) {
    ++scored;
    correct += static_cast<int>(trace.rows[k][est]) == static_cast<int>(truth);
  }
  std::printf("%-8s on %-26s: %5.1f %% of %4d samples%s\n", label.c_str(), terrain.c_str(),
              scored ? 100.0 * correct / scored : 0.0, scored, r.episode.fell ? " (fell)" : "");
  return scored ? static_cast<double>(correct) / scored : 0.0;
}

}  // namespace

TEST(Estimator, RuleHasHysteresisOnBothFeatures) {
  const EstimatorParams p;  // slope 3.5 / 2.5 deg; rough 1.4 / 1.1 x the baseline
  const double b = 0.7;     // a baseline: rough above 0.98 deg, not below 0.77 deg
  EXPECT_EQ(classify_features(features(0.0, 0.2), kFlat, p, b).cls, GroundClass::kFlat);
  EXPECT_EQ(classify_features(features(0.0, 1.2), kFlat, p, b).cls, GroundClass::kRough);
  EXPECT_EQ(classify_features(features(0.0, 0.9), kFlat, p, b).cls, GroundClass::kFlat);   // below enter
  EXPECT_EQ(classify_features(features(0.0, 0.9), kRough, p, b).cls, GroundClass::kRough); // above exit
  EXPECT_EQ(classify_features(features(0.0, 0.7), kRough, p, b).cls, GroundClass::kFlat);
  // The thresholds scale with the gait's baseline, with no floor (docs/adaptive.md#removed-keys).
  EXPECT_EQ(classify_features(features(0.0, 0.5), kFlat, p, 0.3).cls, GroundClass::kRough);
  EXPECT_EQ(classify_features(features(0.0, 0.08), kFlat, p, 0.05).cls, GroundClass::kRough);
  EXPECT_EQ(classify_features(features(0.0, 0.06), kFlat, p, 0.05).cls, GroundClass::kFlat);
  EXPECT_DOUBLE_EQ(rough_thresholds(p, 0.05)[0], 1.4 * 0.05);
  EXPECT_DOUBLE_EQ(rough_thresholds(p, 0.05)[1], 1.1 * 0.05);
  const Condition up = classify_features(features(4.2, 0.3), kFlat, p, b);
  EXPECT_EQ(up.cls, GroundClass::kSlope);
  EXPECT_DOUBLE_EQ(up.slope_deg, 4.2);
  EXPECT_EQ(classify_features(features(-3.6, 0.3), kFlat, p, b).cls, GroundClass::kSlope);  // downhill too
  EXPECT_EQ(classify_features(features(3.0, 0.3), kFlat, p, b).cls, GroundClass::kFlat);
  EXPECT_EQ(classify_features(features(3.0, 0.3), kSlope, p, b).cls, GroundClass::kSlope);
  EXPECT_EQ(classify_features(features(4.0, 2.0), kRough, p, b).cls, GroundClass::kSlope);  // the incline comes first
  EstimatorFeatures invalid = features(9.0, 9.0);
  invalid.valid = false;
  EXPECT_EQ(classify_features(invalid, kRough, p, b).cls, GroundClass::kRough);  // keeps the current estimate
}

TEST(Estimator, FootKinematicsSeeTheGroundPlane) {
  const Robot robot = default_robot();
  const JointAngles stance = stance_angles(robot);
  // In the stance all soles are level and at one height, whatever the body's tilt:
  for (double pitch : {0.0, 10 * kDeg, -6 * kDeg}) {
    const FootPoint f = foot_in_level_frame(robot, kFrontLeft, stance[0], pitch, 0.0);
    const FootPoint h = foot_in_level_frame(robot, kHindRight, stance[3], pitch, 0.0);
    // the line from the hind to the front feet is tilted by the body's pitch.
    EXPECT_NEAR(std::atan2(f.z - h.z, f.x - h.x), pitch, 1e-9) << pitch;
  }
  const FootPoint l = foot_in_level_frame(robot, kFrontLeft, stance[0], 0.0, 4 * kDeg);
  const FootPoint r = foot_in_level_frame(robot, kFrontRight, stance[1], 0.0, 4 * kDeg);
  EXPECT_NEAR(std::atan2(l.z - r.z, l.y - r.y), 4 * kDeg, 1e-9);
  // Abduction (hip_y) lifts the foot and moves it outward.
  auto a = stance[0];
  a[kHipY] = 0.3;
  const FootPoint out = foot_in_level_frame(robot, kFrontLeft, a, 0.0, 0.0);
  const FootPoint in = foot_in_level_frame(robot, kFrontLeft, stance[0], 0.0, 0.0);
  EXPECT_GT(out.z, in.z + 0.01);
  EXPECT_GT(out.y, in.y + 0.1);
}

TEST(Estimator, HysteresisPreventsChatteringOnABoundary) {
  // The body pitch wanders around the slope threshold (3.5 deg) with every
  // foot down: the window mean crosses 3.5 deg again and again.
  const Robot robot = default_robot();
  const JointAngles stance = stance_angles(robot);
  const std::array<bool, kLegs> down{true, true, true, true};
  auto changes = [&](const EstimatorParams& p) {
    ConditionEstimator e(p, robot, kDt);
    int n = 0;
    GroundClass last = e.estimate().cls;
    for (int k = 0; k < 6000; ++k) {  // 60 s
      const double t = k * kDt;
      const double pitch = (3.5 + 0.6 * std::sin(2 * M_PI * t / 3.0) + 0.3 * std::sin(2 * M_PI * t / 0.37)) * kDeg;
      e.update(pitch, 0.0, down, stance);
      n += e.estimate().cls != last;
      last = e.estimate().cls;
    }
    return n;
  };
  EstimatorParams no_hysteresis;
  no_hysteresis.slope_exit_deg = no_hysteresis.slope_enter_deg;
  no_hysteresis.dwell_seconds = 0.0;
  const int chatter = changes(no_hysteresis);
  const int calm = changes(EstimatorParams{});
  std::printf("estimate changes in 60 s on the boundary: %d without hysteresis, %d with\n", chatter, calm);
  EXPECT_GE(chatter, 20);  // the test can tell
  EXPECT_LE(calm, 1);      // at most the one change to "slope"
}

TEST(Estimator, ShortBlipsDoNotChangeTheEstimate) {
  const Robot robot = default_robot();
  const JointAngles stance = stance_angles(robot);
  const std::array<bool, kLegs> down{true, true, true, true};
  EstimatorParams p;
  p.incline_window_seconds = 0.1;
  ConditionEstimator e(p, robot, kDt);
  for (int k = 0; k < 300; ++k) e.update(0.0, 0.0, down, stance);
  EXPECT_EQ(e.estimate().cls, GroundClass::kFlat);
  for (int k = 0; k < 25; ++k) e.update(8 * kDeg, 0.0, down, stance);  // 0.25 s < window + dwell
  EXPECT_EQ(e.estimate().cls, GroundClass::kFlat);
  for (int k = 0; k < 60; ++k) e.update(8 * kDeg, 0.0, down, stance);
  EXPECT_EQ(e.estimate().cls, GroundClass::kSlope);
  EXPECT_NEAR(e.estimate().slope_deg, 8.0, 1e-6);
}

// Leaving rough takes rough_exit_dwell_seconds for flat ground but
// slope_from_rough_dwell_seconds for a slope: samples from the start on an
// 8 deg incline until the estimate that started as rough says slope.
TEST(Estimator, LeavesRoughForASlopeAfterItsOwnDwell) {
  const Robot robot = default_robot();
  const JointAngles stance = stance_angles(robot);
  const std::array<bool, kLegs> down{true, true, true, true};
  auto samples_to_slope = [&](const EstimatorParams& p) {
    ConditionEstimator e(p, robot, kDt);
    e.reset(kRough);
    for (int k = 1; k <= 1000; ++k) {
      if (e.update(8 * kDeg, 0.0, down, stance).cls == GroundClass::kSlope) return k;
    }
    return -1;
  };
  EstimatorParams p;
  p.incline_window_seconds = p.rough_window_seconds = 0.5;  // valid after 50 samples
  EXPECT_EQ(samples_to_slope(p), 50 + 200 - 1);  // the 2 s default: the rough exit's dwell
  p.slope_from_rough_dwell_seconds = 0.3;
  EXPECT_EQ(samples_to_slope(p), 50 + 30 - 1);
  p.rough_exit_dwell_seconds = 5.0;  // flat's dwell does not apply to a slope
  EXPECT_EQ(samples_to_slope(p), 50 + 30 - 1);
}

// Sensor windows recorded from each pure terrain while the library's entry
// for that terrain walks it (20 s; docs/adaptive.md gives the accuracies).
TEST(Estimator, ClassifiesEachPureTerrain) {
  EXPECT_GE(pure_terrain_accuracy("flat", "flat", GroundClass::kFlat, 20.0), 0.95);
  EXPECT_GE(pure_terrain_accuracy("rough", "flat", GroundClass::kFlat, 20.0), 0.80);
  EXPECT_GE(pure_terrain_accuracy("slope:5", "flat", GroundClass::kFlat, 20.0), 0.95);
  // Rough ground as a one-segment course: its bumps cover |y| <= 8 m, where
  // plain `rough` has them only within |y| <= 3 m (a drifting gait leaves them).
  double rough = 0.0;
  for (const char* t : {"course:rough:seed=1(30m)", "course:rough:seed=2(30m)", "course:rough:seed=3(30m)"}) {
    rough += pure_terrain_accuracy("rough", t, GroundClass::kRough, 20.0);
  }
  EXPECT_GE(rough / 3.0, 0.85);
  EXPECT_GE(pure_terrain_accuracy("flat", "course:rough:seed=5(30m)", GroundClass::kRough, 20.0), 0.85);
  // The slow slope:5 gait scatters its feet less over bumps.
  EXPECT_GE(pure_terrain_accuracy("slope:5", "course:rough:seed=4(30m)", GroundClass::kRough, 20.0), 0.75);
  EXPECT_GE(pure_terrain_accuracy("slope:5", "slope:5", GroundClass::kSlope, 20.0), 0.95);
}
